"""The project's controllers (docs/control.md) and their registry, one usable alone."""

from __future__ import annotations

from typing import NamedTuple, Optional

from . import _files, _nhms

#: What a controller gets once per control period: the sensor sample (t, y, v, p_a, p_b, p_l)
#: and the filtered reference with its derivatives (y_r, dy_r, ddy_r, d3y_r, d4y_r, d5y_r), SI;
#: ``e`` is y - y_r. A controller written in Python receives one per call; build one with
#: ``Sample(t=..., y=..., y_r=...)`` to drive a :class:`Controller` alone.
Sample = _nhms.Sample


class ControllerInfo(NamedTuple):
    """One controller of the registry."""

    name: str                     #: as ``--controller`` takes it, e.g. "casc-lugre"
    period: float                 #: its control period, s
    period_key: str               #: the config key the period is read from
    config_section: str           #: its section in the controller config ("" if none)
    sends_desired_pressure: bool  #: has a pressure loop an ideal inner loop can stand in for


class ControlOutput(NamedTuple):
    """A controller's command: u (V) for the valve, p_l_desired (Pa) for an ideal inner loop."""

    u: float
    p_l_desired: float


def controllers(config: Optional[_files.PathLike] = None) -> list[ControllerInfo]:
    """The controllers nhms-run can run, built-in ones first, with their periods under `config`
    (None: the shipped config/controllers.yaml)."""
    return [ControllerInfo(**c) for c in _nhms.controllers(_files.config_path(config))]


class Controller:
    """One of the project's controllers by name, built from a config, updated by hand: e.g. to
    test a controller of one's own against it on the same samples.

    Args:
        name: one of :func:`controllers`' names.
        config: the controller config; None: the shipped config/controllers.yaml.

    Raises:
        InputError: an unknown name, a config that is missing, malformed or lacks its section.
    """

    def __init__(self, name: str, config: Optional[_files.PathLike] = None) -> None:
        self._core = _nhms.Controller(name, _files.config_path(config))

    @property
    def name(self) -> str:
        """Its name."""
        return self._core.name

    @property
    def period(self) -> float:
        """The control period it is designed for, s."""
        return self._core.period

    def reset(self) -> None:
        """Back to its initial state (estimates to their priors, integrators to zero)."""
        self._core.reset()

    def update(self, sample: Sample) -> ControlOutput:
        """One control period: the command for the sample, to hold until the next."""
        return ControlOutput(*self._core.update(sample))

    def bypass_inner_loop(self) -> None:
        """The plant takes p_l_desired itself (an ideal inner loop): a controller that learns
        its inner loop stops learning."""
        self._core.bypass_inner_loop()

    @property
    def state(self) -> dict[str, float]:
        """Its telemetry after the last update: t, the reference, its errors and estimates
        (z1, z2, theta_hat, rho_hat, ...), p_l_desired, u."""
        return self._core.state()

    def __repr__(self) -> str:
        return f"Controller({self.name!r})"
