"""The plant: the MJCF model MuJoCo steps with the hydraulic actuator and LuGre friction plugins
(docs/model.md), driven by valve voltages held over whole control periods."""

from __future__ import annotations

import io
import math
import numbers
from typing import Mapping, NamedTuple, Optional, Sequence, Union

import numpy as np

from . import _files, _nhms
from ._errors import InputError

#: The order of :attr:`Plant.state`: load position (m), velocity (m/s), chamber pressures (Pa,
#: gauge), spool position (normalised) and rate (1/s), LuGre bristle deflection (m).
STATE_FIELDS = ("y", "v", "p_a", "p_b", "x_v", "w_v", "z")

Override = Union[float, Mapping[str, float]]


class Quantity(NamedTuple):
    """A parameter's value in its unit (SI unless the unit says otherwise)."""

    value: float
    unit: str


class SensorSample(NamedTuple):
    """What the controller measures: t (s), y (m), v (m/s), p_a and p_b (Pa, gauge)."""

    t: float
    y: float
    v: float
    p_a: float
    p_b: float


def _override_tuples(overrides: Optional[Mapping[str, Override]]) -> list[tuple[str, str, float]]:
    """{"mass": {"factor": 2}, "supply_pressure": 70e5} as the library's overrides."""
    tuples = []
    for name, given in (overrides or {}).items():
        if isinstance(given, numbers.Real):
            tuples.append((name, "value", float(given)))
            continue
        if not isinstance(given, Mapping) or len(given) != 1:
            raise InputError(f"override {name}: give a value, {{'factor': x}} or {{'value': x}} "
                             f"(got {given!r})")
        (kind, amount), = given.items()
        tuples.append((name, str(kind), float(amount)))
    return tuples


class Cylinder:
    """One cylinder of a plant, by its name in the model (models/gantry.xml: "x_axis", ...)."""

    def __init__(self, plant: "Plant", index: int) -> None:
        self._plant = plant
        self.index = index
        """Its index in the model, the order :meth:`Plant.step` takes voltages in."""
        self.name = plant._core.cylinder_name(index)
        """Its name; "" for the unnamed cylinder of a single-cylinder model."""

    @property
    def state(self) -> np.ndarray:
        """A copy of its state, in the order of :data:`STATE_FIELDS`."""
        truth = self._plant._core.truth(self.index)
        return np.array([truth[f] for f in STATE_FIELDS])

    def truth(self) -> dict[str, float]:
        """Its whole state and the two forces on its load: t, y, v, z, x_v, w_v, p_a, p_b,
        f_friction, f_hydraulic (SI)."""
        return self._plant._core.truth(self.index)

    @property
    def parameters(self) -> dict[str, Quantity]:
        """Every parameter of docs/model.md as read from the model (with the overrides)."""
        return {name: Quantity(value, unit)
                for name, value, unit in self._plant._core.parameters(self.index)}

    def __repr__(self) -> str:
        return f"Cylinder({self.name!r}, index={self.index})"


class Plant:
    """The plant of one MJCF model, stepped by MuJoCo.

    Args:
        model: the MJCF file; None: the shipped models/nhms.xml (one cylinder).
        overrides: parameters changed from the file, by name (docs/model.md; "mass",
            "stiffness", "damping" or any custom numeric, "N/mass" for cylinder N): a number is
            the value (SI), {"factor": x} multiplies the file's value, {"value": x} replaces it.
        config: the controller config whose control_period :meth:`step` holds u over; None:
            the shipped config/controllers.yaml.

    Raises:
        InputError: a missing or malformed model, an unknown parameter, a value the model
            refuses.
    """

    def __init__(self, model: Optional[_files.PathLike] = None,
                 overrides: Optional[Mapping[str, Override]] = None,
                 config: Optional[_files.PathLike] = None) -> None:
        self._core = _nhms.Plant(_files.model_path(model), _override_tuples(overrides))
        self._control_period = _nhms.control_period(_files.config_path(config))
        self._cylinders = [Cylinder(self, i) for i in range(self._core.cylinders)]

    def reset(self) -> None:
        """Back to the initial state: at rest, p_A = p_B = p_S / 2 in every cylinder, t = 0."""
        self._core.reset()

    def step(self, u: Union[float, Sequence[float], Mapping[str, float]],
             periods: int = 1) -> None:
        """Holds the valve voltage u (V) over `periods` whole control periods.

        u is one voltage for a single cylinder, or one per cylinder: a sequence in the model's
        order or a dict by cylinder name.

        Raises:
            InputError: u not finite, not one voltage per cylinder, periods not a positive
                whole number.
            RunFault: the state stopped being finite (the plant is left in its last finite
                state, which the fault carries).
        """
        if isinstance(periods, bool) or not isinstance(periods, numbers.Integral) or periods < 1:
            raise InputError(f"step: periods must be a whole number >= 1 (got {periods!r})")
        duration = periods * self._control_period
        if isinstance(u, Mapping):
            names = [c.name for c in self._cylinders]
            unknown = sorted(set(u) - set(names))
            if unknown or len(u) != len(names):
                raise InputError(f"step: give a voltage for each cylinder {names} "
                                 f"(got {sorted(u)})")
            self._core.advance_voltages([float(u[n]) for n in names], duration)
        elif isinstance(u, numbers.Real) or (isinstance(u, np.ndarray) and u.ndim == 0):
            self._core.advance_voltage(float(u), duration)
        else:
            voltages = [float(x) for x in np.asarray(u, dtype=float).ravel()]
            if len(voltages) != len(self._cylinders) or np.ndim(u) != 1:
                raise InputError(f"step: {len(self._cylinders)} cylinder(s) take one voltage "
                                 f"each (got shape {np.shape(u)})")
            self._core.advance_voltages(voltages, duration)

    def step_load_pressure(self, p_l: float, periods: int = 1) -> None:
        """The ideal inner loop: holds the load pressure at p_l (Pa) over whole control
        periods, valve and chambers bypassed (docs/control.md)."""
        if isinstance(periods, bool) or not isinstance(periods, numbers.Integral) or periods < 1:
            raise InputError(f"step: periods must be a whole number >= 1 (got {periods!r})")
        self._core.advance_load_pressure(float(p_l), periods * self._control_period)

    def sense(self) -> SensorSample:
        """The sensor sample at the current time, with the model's sensor noise applied."""
        return SensorSample(*self._core.sense())

    def simulate_open_loop(self, t: np.ndarray, u: np.ndarray,
                           duration: Optional[float] = None) -> dict[str, np.ndarray]:
        """The open-loop experiment of ``nhms-sim --open-loop``, from the present state (t = 0
        is now): u[i] (V) holds from t[i] (s) until t[i+1], 0 V before t[0].

        Args:
            t: 1-D, strictly increasing, 0 <= t <= 3600 s.
            u: shape (len(t),) for one cylinder, (len(t), cylinders) for several, |u| <= 1 kV.
            duration: s; None: until t[-1].

        Returns:
            The state once per control period, from t = 0: one array per column of
            nhms-sim --open-loop's output (t, y, v, z, x_v, w_v, p_a, p_b, f_friction,
            f_hydraulic; "N/y", ... per cylinder N of several).

        Raises:
            InputError: arrays of the wrong shape or values the schedule refuses.
            RunFault: the state stopped being finite.
        """
        t = np.asarray(t, dtype=float)
        u = np.asarray(u, dtype=float)
        columns = self._core.voltage_columns()
        if u.ndim == 1 and len(columns) == 1:
            u = u[:, None]
        if t.ndim != 1 or u.ndim != 2 or u.shape != (t.size, len(columns)) or t.size == 0:
            raise InputError(f"simulate_open_loop: t must be 1-D and u of shape (len(t), "
                             f"{len(columns)}) (got {t.shape} and {np.shape(u)})")
        lines = ["t," + ",".join(columns)]
        lines += [",".join(repr(float(x)) for x in (ti, *ui)) for ti, ui in zip(t, u)]
        if duration is not None and not (math.isfinite(duration) and duration > 0):
            raise InputError(f"simulate_open_loop: duration must be > 0 s (got {duration!r})")
        out = self._core.open_loop("\n".join(lines) + "\n", 1.0 / self._control_period,
                                   0.0 if duration is None else float(duration))
        header, _, body = out.partition("\n")
        data = np.loadtxt(io.StringIO(body), delimiter=",", ndmin=2)
        return {name: data[:, i].copy() for i, name in enumerate(header.split(","))}

    @property
    def state(self) -> np.ndarray:
        """A copy (never a view) of the single cylinder's state in the order of
        :data:`STATE_FIELDS`; assigning an array of that order puts the plant in that state."""
        return self._single().state

    @state.setter
    def state(self, values: Sequence[float]) -> None:
        values = np.asarray(values, dtype=float)
        if values.shape != (len(STATE_FIELDS),):
            raise InputError(f"state: give {len(STATE_FIELDS)} values {STATE_FIELDS} "
                             f"(got shape {values.shape})")
        s = _nhms.PlantState()
        for name, value in zip(STATE_FIELDS, values):
            setattr(s, name, float(value))
        self._core.set_state(s)

    def truth(self) -> dict[str, float]:
        """The single cylinder's whole state and forces (see :meth:`Cylinder.truth`)."""
        return self._single().truth()

    @property
    def parameters(self) -> dict[str, Quantity]:
        """The single cylinder's parameters by name, each a :class:`Quantity` (value, unit)."""
        return self._single().parameters

    @property
    def timestep(self) -> float:
        """MuJoCo's timestep, s."""
        return self._core.timestep

    @property
    def control_period(self) -> float:
        """The period :meth:`step` holds u over, s (the config's control_period)."""
        return self._control_period

    @property
    def time(self) -> float:
        """The simulation time since :meth:`reset`, s."""
        return self._core.time

    @property
    def source(self) -> str:
        """The model file."""
        return self._core.source

    @property
    def cylinders(self) -> tuple[str, ...]:
        """The cylinders' names in the model's order ("" for the unnamed one)."""
        return tuple(c.name for c in self._cylinders)

    def cylinder(self, name: str) -> Cylinder:
        """The cylinder called `name`; InputError naming the ones there are if none is."""
        for c in self._cylinders:
            if c.name == name:
                return c
        raise InputError(f"{self.source}: no cylinder {name!r} (it has {list(self.cylinders)})")

    def _single(self) -> Cylinder:
        if len(self._cylinders) != 1:
            raise InputError(f"{self.source} has {len(self._cylinders)} cylinders "
                             f"{list(self.cylinders)}: use plant.cylinder(name)")
        return self._cylinders[0]

    def __repr__(self) -> str:
        return f"Plant({self.source!r}, t={self.time:g} s)"
