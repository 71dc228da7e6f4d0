"""nhms.gym: the plant as a Gymnasium environment (needs gymnasium: ``pip install .[gym]``).

:class:`ServoEnv` steps the plant once per control period with the action as the valve voltage;
its observation is the sensor sample and the reference the controllers track, so a policy sees
what nhms's controllers see.
"""

from __future__ import annotations

import json
import os
import tempfile
from typing import Any, Mapping, Optional, Union

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError as error:  # an extra: say which
    raise ImportError("nhms.gym needs gymnasium: pip install 'nhms[gym]' "
                      "(scripts/setup puts it in .venv)") from error

from . import _files, _nhms
from ._errors import InputError, RunFault
from ._plant import Plant

#: The observation's elements, in order (SI): the sensor sample and the filtered reference with
#: its first two derivatives.
OBSERVATION_FIELDS = ("y", "v", "p_a", "p_b", "y_r", "dy_r", "ddy_r")

#: The tracking error the reward is measured in, m: reward = -(e / 1 mm)^2 - penalty.
ERROR_SCALE = 1e-3


def _random_box(randomize: Union[_files.PathLike, Mapping[str, Any]]) -> dict[str, Any]:
    """The box of a sweep spec's `random` (a file or its dict), or a box given as it is."""
    if not isinstance(randomize, Mapping):
        import yaml
        with open(os.fspath(randomize)) as f:
            randomize = yaml.safe_load(f)
    if "random" in randomize:
        randomize = randomize["random"]
    box = randomize.get("box", randomize)
    for name, side in box.items():
        amounts = next(iter(side.values()), None) if isinstance(side, Mapping) else None
        if (not isinstance(side, Mapping) or len(side) != 1
                or next(iter(side)) not in ("factor", "value")
                or not isinstance(amounts, (list, tuple)) or len(amounts) != 2):
            raise InputError(f"randomize: {name}: give {{factor: [lo, hi]}} or "
                             f"{{value: [lo, hi]}} (got {side!r})")
    return dict(box)


class ServoEnv(gymnasium.Env):
    """The servo-valve cylinder at the control period (docs/python.md "Gymnasium").

    Action: the valve voltage u, a Box of shape (1,) within [-u_max, u_max] V (the model's),
    held over one control period. Observation: float64 of :data:`OBSERVATION_FIELDS`.
    Reward per step: ``-(e / 1 mm)^2 - voltage_penalty * (u / u_max)^2`` with e = y - y_r
    after the step's sample. An episode is one scenario: it is truncated at the scenario's end
    and terminated when the plant's state stops being finite (RunFault).

    Args:
        scenario: "paper" (the seed's 12 s), a scenario CSV file (t,r), or "random": steps to
            targets drawn uniformly within the stroke (less the config's setpoint margin), each
            held 0.5 to 2 s, over `episode_duration` s.
        model, config, overrides: as for :class:`nhms.Plant`.
        randomize: domain randomisation: a sweep spec (file or dict) whose ``random: box:``
            (or a box dict itself, {param: {factor: [lo, hi]}}) each episode draws the plant's
            parameters from, uniformly, with the environment's seeded generator.
        voltage_penalty: the weight of (u / u_max)^2 in the reward.
        episode_duration: s, for scenario="random".

    Seeding ``reset(seed=...)`` repeats the episode: scenario draw, parameters and (the model's
    seeded) sensor noise.
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario: str = "paper", model: Optional[_files.PathLike] = None,
                 config: Optional[_files.PathLike] = None,
                 overrides: Optional[Mapping[str, Any]] = None,
                 randomize: Optional[Union[_files.PathLike, Mapping[str, Any]]] = None,
                 voltage_penalty: float = 0.01, episode_duration: float = 12.0) -> None:
        super().__init__()
        self._model = _files.model_path(model)
        self._config = _files.config_path(config)
        self._overrides = dict(overrides or {})
        self._box = _random_box(randomize) if randomize is not None else None
        self._scenario = os.fspath(scenario)
        self.voltage_penalty = float(voltage_penalty)
        self.episode_duration = float(episode_duration)
        self._plant = Plant(self._model, self._overrides, self._config)
        if len(self._plant.cylinders) != 1:
            raise InputError(f"{self._model}: ServoEnv drives one cylinder "
                             f"(it has {len(self._plant.cylinders)})")
        self.u_max = self._plant.parameters["u_max"].value
        self._stroke = self._plant.parameters["stroke"].value
        if self._scenario != "random":
            _nhms.ReferenceSource(self._scenario, self._config)  # refuses a bad one now
        self._directory = tempfile.TemporaryDirectory(prefix="nhms-gym-")
        self.action_space = spaces.Box(-self.u_max, self.u_max, shape=(1,), dtype=np.float64)
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(len(OBSERVATION_FIELDS),),
                                            dtype=np.float64)
        self._reference: Any = None
        self._steps = 0
        self._last_steps = 0

    @property
    def plant(self) -> Plant:
        """The episode's plant."""
        return self._plant

    def _random_scenario(self) -> str:
        limit = _nhms.setpoint_limit(self._config)  # the config's stroke less its margin
        t, rows = 0.0, []
        while t < self.episode_duration:
            rows.append((t, float(self.np_random.uniform(-limit, limit))))
            t += float(self.np_random.uniform(0.5, 2.0))
        rows.append((self.episode_duration, rows[-1][1]))
        path = os.path.join(self._directory.name, "episode.csv")
        with open(path, "w") as f:
            f.write("t,r\n")
            f.writelines(f"{ti!r},{ri!r}\n" for ti, ri in rows)
        return path

    def _drawn_overrides(self) -> dict[str, Any]:
        overrides = dict(self._overrides)
        for name, side in (self._box or {}).items():
            (kind, (lo, hi)), = side.items()
            overrides[name] = {kind: float(self.np_random.uniform(lo, hi))}
        return overrides

    def _observation(self) -> np.ndarray:
        s = self._plant.sense()
        y_r, dy_r, ddy_r = self._reference.current()[:3]
        self._sample_t = s.t
        return np.array([s.y, s.v, s.p_a, s.p_b, y_r, dy_r, ddy_r], dtype=np.float64)

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[dict[str, Any]] = None) -> tuple[np.ndarray, dict[str, Any]]:
        """A new episode: the plant at rest (parameters drawn if randomising), the scenario's
        reference from its start."""
        super().reset(seed=seed)
        overrides = self._drawn_overrides()
        if self._box is not None:
            self._plant = Plant(self._model, overrides, self._config)
        self._plant.reset()
        scenario = self._random_scenario() if self._scenario == "random" else self._scenario
        self._reference = _nhms.ReferenceSource(scenario, self._config)
        duration = self._reference.duration
        if duration <= 0:
            raise InputError(f"scenario {self._scenario}: open-ended; give a file or 'random'")
        self._last_steps = int(round(duration / self._plant.control_period))
        self._steps = 0
        observation = self._observation()
        return observation, {"t": self._sample_t, "overrides": overrides}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Holds u = action[0] (clipped to +-u_max) over one control period."""
        u = float(np.clip(np.asarray(action, dtype=np.float64).reshape(-1)[0],
                          -self.u_max, self.u_max))
        if not np.isfinite(u):
            raise InputError(f"action {action!r}: not a finite voltage")
        self._reference.advance(self._sample_t)
        try:
            self._plant.step(u)
        except RunFault as fault:
            observation = np.nan_to_num(self._observation_after_fault(fault))
            return observation, -1e6, True, False, {"fault": str(fault)}
        self._steps += 1
        observation = self._observation()
        e = observation[0] - observation[4]
        reward = -(e / ERROR_SCALE) ** 2 - self.voltage_penalty * (u / self.u_max) ** 2
        truncated = self._steps >= self._last_steps
        return observation, float(reward), False, truncated, {"t": self._sample_t, "e": e}

    def _observation_after_fault(self, fault: RunFault) -> np.ndarray:
        s = fault.state or {}
        y_r, dy_r, ddy_r = self._reference.current()[:3]
        return np.array([s.get("y", 0.0), s.get("v", 0.0), s.get("p_a", 0.0), s.get("p_b", 0.0),
                         y_r, dy_r, ddy_r], dtype=np.float64)

    def close(self) -> None:
        """Removes the episode files of scenario="random"."""
        self._directory.cleanup()

