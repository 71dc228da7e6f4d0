"""Closed-loop runs in process, as ``nhms-run --transport inproc`` runs them."""

from __future__ import annotations

import json
import os
import tempfile
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _files, _nhms
from ._controllers import Sample
from ._errors import InputError

#: A controller written in Python: a callable ``(sample) -> u`` or an object with
#: ``update(sample)`` (and optionally ``reset()``, called before the run). It returns u (V) or a
#: dict with "u" and optionally "p_l_desired" (Pa) and its estimates by the trace's names (z1,
#: z2, theta_hat, rho_hat, beta0_hat, beta1_hat, zf0_hat, zf1_hat), which land in the trace.
PythonController = Union[Callable[[Sample], Any], Any]

Windows = Union[str, Sequence[tuple[float, float]]]


class ControllerRun:
    """One controller's run: its trace and its part of the summary."""

    def __init__(self, output: Any, index: int, summary: dict[str, Any]) -> None:
        self._output = output
        self._index = index
        self._trace: Optional[dict[str, np.ndarray]] = None
        self.json: dict[str, Any] = summary
        """Its entry of ``nhms-run --json``'s "runs"."""

    @property
    def controller(self) -> str:
        """The controller's name."""
        return self.json["controller"]

    @property
    def trace(self) -> dict[str, np.ndarray]:
        """One array per column of ``nhms-run --csv`` (t, y_r, dy_r, ddy_r, y, v, p_a, p_b,
        p_l, p_l_desired, u, error, the estimates, setpoints_refused), one element per control
        period, SI. Made on first use and kept."""
        if self._trace is None:
            self._trace = self._output.trace(self._index)
        return self._trace

    @property
    def figures(self) -> dict[str, Optional[dict[str, float]]]:
        """The figures of merit by window label: mpa, apa, rms, max of |e| (m); None for a
        window the run did not reach."""
        return self.json["windows"]

    @property
    def stable(self) -> Optional[bool]:
        """Stable as docs/control.md judges it (the summary's "stable"): None when the run has no
        hold of the reference long enough to judge (stability.reason says so)."""
        return self.json["stable"]

    @property
    def holds(self) -> Any:
        """Every hold of the reference judged for `stable`, with its figures (the summary's
        stability.holds, docs/control.md "Stability, as judged")."""
        return self.json["stability"]["holds"]

    @property
    def saturation(self) -> dict[str, float]:
        """u_max_abs (V, the largest |u| commanded) and saturated_share (of the samples)."""
        return {"u_max_abs": self.json["u_max_abs"],
                "saturated_share": self.json["saturated_share"]}

    def to_pandas(self) -> Any:
        """The trace as a pandas DataFrame (needs pandas)."""
        import pandas
        return pandas.DataFrame(self.trace)

    def __repr__(self) -> str:
        return f"ControllerRun({self.controller!r}, stable={self.stable})"


class RunResult:
    """What :func:`run` returns: every controller's run, the summary table and its JSON.

    With one controller the run's own attributes (trace, figures, stable, holds, saturation)
    are also the result's.
    """

    def __init__(self, output: Any) -> None:
        self._output = output
        self.json: dict[str, Any] = json.loads(output.json())
        """The summary exactly as ``nhms-run --json`` prints it (the same C++ function)."""
        self.runs = [ControllerRun(output, i, r) for i, r in enumerate(self.json["runs"])]
        """One :class:`ControllerRun` per controller, in the order run."""

    @property
    def summary(self) -> str:
        """The table nhms-run prints without --json."""
        return self._output.table()

    def to_csv(self, path: _files.PathLike) -> None:
        """Writes the traces as ``nhms-run --csv`` does, byte for byte."""
        self._output.write_csv(os.fspath(path))

    def to_pandas(self) -> Any:
        """All traces in one DataFrame with a "controller" column (needs pandas)."""
        import pandas
        frames = []
        for r in self.runs:
            frame = r.to_pandas()
            frame.insert(0, "controller", r.controller)
            frames.append(frame)
        return pandas.concat(frames, ignore_index=True)

    def _only(self) -> ControllerRun:
        if len(self.runs) != 1:
            raise AttributeError(f"{len(self.runs)} controllers ran: use result.runs[i]")
        return self.runs[0]

    trace = property(lambda self: self._only().trace, doc=ControllerRun.trace.__doc__)
    figures = property(lambda self: self._only().figures, doc=ControllerRun.figures.__doc__)
    stable = property(lambda self: self._only().stable, doc=ControllerRun.stable.__doc__)
    holds = property(lambda self: self._only().holds, doc=ControllerRun.holds.__doc__)
    saturation = property(lambda self: self._only().saturation,
                          doc=ControllerRun.saturation.__doc__)

    def __repr__(self) -> str:
        return f"RunResult({[r.controller for r in self.runs]})"


def _python_controller(controller: PythonController) -> tuple[str, Any, Any]:
    update = getattr(controller, "update", None)
    if update is not None and callable(update):
        reset = getattr(controller, "reset", None)
        name = getattr(controller, "name", None) or type(controller).__name__
        return str(name), update, reset if callable(reset) else None
    name = getattr(controller, "__name__", None) or type(controller).__name__
    return str(name), controller, None


def _windows_text(windows: Optional[Windows]) -> Optional[str]:
    if windows is None or isinstance(windows, str):
        return windows
    try:
        return ",".join(f"{float(a):g}-{float(b):g}" for a, b in windows)
    except (TypeError, ValueError):
        raise InputError(f"--windows {windows!r}: give 'A-B,...' or pairs (A, B) in s") from None


def _scenario_csv(arrays: Sequence[Any], directory: str) -> str:
    """(t, r) arrays as the scenario file nhms-run reads (docs/control.md "Scenarios")."""
    if len(arrays) != 2:
        raise InputError("scenario: give 'paper', 'setpoint', a CSV file or arrays (t, r)")
    t, r = (np.asarray(a, dtype=float) for a in arrays)
    if t.ndim != 1 or r.shape != t.shape or t.size < 2:
        raise InputError(f"scenario: t and r must be 1-D of one length >= 2 (got shapes "
                         f"{t.shape} and {r.shape})")
    path = os.path.join(directory, "scenario.csv")
    with open(path, "w") as f:
        f.write("t,r\n")
        f.writelines(f"{ti!r},{ri!r}\n" for ti, ri in zip(t.tolist(), r.tolist()))
    return path


def _overrides(changes: Optional[Mapping[str, Any]]) -> list[str]:
    """nhms-run's --set KEY=VALUE arguments of a mapping; YAML spells the values."""
    if changes is None:
        return []
    if not isinstance(changes, Mapping):
        raise InputError(f"--set {changes!r}: give a mapping of config keys to values")
    def spelled(value: Any) -> str:
        if isinstance(value, bool):
            return "true" if value else "false"
        if isinstance(value, float):
            return repr(value)
        return str(value)
    return [f"{key}={spelled(value)}" for key, value in changes.items()]


def run(scenario: Union[str, _files.PathLike, Sequence[Any]] = "paper",
        controller: Union[str, Sequence[str], PythonController] = "all", *,
        model: Optional[_files.PathLike] = None, config: Optional[_files.PathLike] = None,
        set: Optional[Mapping[str, Any]] = None,  # noqa: A002 (nhms-run's --set)
        duration: Optional[float] = None, windows: Optional[Windows] = None,
        ideal_inner_loop: bool = False) -> RunResult:
    """Runs controllers on a scenario in closed loop, in process: ``nhms-run --json`` from
    Python, the same figures, stable, holds and saturation bit for bit.

    Args:
        scenario: "paper" (the seed's 12 s), "setpoint" (give a duration), a CSV file (t,r), or
            arrays (t, r): the raw reference r (m) held from each t (s), the run ending at t[-1].
        controller: a name of :func:`nhms.controllers`, "all", a list of names, or a controller
            written in Python (see :data:`PythonController`), run at the config's control_period.
        model: the MJCF model; None: the shipped models/nhms.xml.
        config: the controller config; None: the shipped config/controllers.yaml.
        set: config keys to change for this run, as ``nhms-run --set``: ``{"pi.kp": 500}``;
            checked like the file (an unknown key or a wrong type raises InputError naming it),
            and echoed in the summary's "set".
        duration: s; None: the scenario's.
        windows: where the figures are taken: "0-9,9-11" or [(0, 9), (9, 11)]; None: the
            scenario's.
        ideal_inner_loop: the plant takes the desired load pressure (valve and chambers
            bypassed); "all" then means the controllers with a pressure loop.

    Raises:
        InputError: bad input, with nhms-run's one-line message (which names its flags).
        RunFault: the plant or a controller went non-finite, or a Python controller raised
            (then its exception is the fault's ``__cause__``); with the time and the plant's last
            finite state.
    """
    if duration is not None and not isinstance(duration, (int, float)):
        raise InputError(f"--duration {duration!r}: give a number of s")
    with tempfile.TemporaryDirectory(prefix="nhms-scenario-") as directory:
        if isinstance(scenario, (str, os.PathLike)):
            scenario_name = label = os.fspath(scenario)
        else:
            scenario_name, label = _scenario_csv(scenario, directory), "arrays"
        python = None
        names: list[str] = []
        if isinstance(controller, str):
            names = [controller]
        elif isinstance(controller, (list, tuple)) and all(isinstance(c, str) for c in controller):
            names = list(controller)
        elif callable(controller) or callable(getattr(controller, "update", None)):
            python = _python_controller(controller)
        else:
            raise InputError(f"--controller {controller!r}: give a name, a list of names or a "
                             f"controller written in Python")
        output = _nhms.run(scenario_name, label, names, python, _files.model_path(model),
                           os.fspath(config) if config is not None else "", _overrides(set),
                           None if duration is None else float(duration),
                           _windows_text(windows), bool(ideal_inner_loop))
    return RunResult(output)
