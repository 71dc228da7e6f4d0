"""nhms.gym.ServoEnv: Gymnasium's checker, repeatable seeds, the PI as a policy."""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
import nhms  # noqa: E402
import nhms.gym  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402


def test_check_env_passes():
    env = nhms.gym.ServoEnv()
    check_env(env, skip_render_check=True)
    env.close()


def rollout(env, seed, steps):
    observation, _ = env.reset(seed=seed)
    observations, rewards = [observation], []
    for _ in range(steps):
        observation, reward, terminated, truncated, _ = env.step(np.array([0.5]))
        observations.append(observation)
        rewards.append(reward)
    return np.array(observations), np.array(rewards)


def test_seeds_repeat_episodes_with_random_steps_and_randomised_plant():
    env = nhms.gym.ServoEnv(scenario="random", episode_duration=2.0,
                            randomize={"mass": {"factor": [0.5, 2]}})
    a = rollout(env, 7, 50)
    _, info_a = env.reset(seed=7)
    b = rollout(env, 7, 50)
    _, info_b = env.reset(seed=8)
    np.testing.assert_array_equal(a[0], b[0])
    np.testing.assert_array_equal(a[1], b[1])
    assert info_a["overrides"] == env.reset(seed=7)[1]["overrides"]
    assert info_a["overrides"] != info_b["overrides"]
    limit = 0.05 - 0.002
    assert np.all(np.abs(a[0][:, 4]) <= limit)
    env.close()


def test_pi_policy_tracks_the_paper_and_ends_truncated():
    env = nhms.gym.ServoEnv()
    pi = nhms.Controller("pi")
    observation, info = env.reset(seed=0)
    t, rewards, truncated = info["t"], [], False
    while not truncated:
        y, v, p_a, p_b, y_r, dy_r, ddy_r = observation
        u, _ = pi.update(nhms.Sample(t=t, y=y, v=v, p_a=p_a, p_b=p_b, y_r=y_r, dy_r=dy_r,
                                     ddy_r=ddy_r))
        observation, reward, terminated, truncated, info = env.step(np.array([u]))
        assert not terminated
        t = info["t"]
        rewards.append(reward)
    assert len(rewards) == 2400
    # The same run as nhms.run's pi: the rewards from the run's errors and voltages (the last
    # step's error, at t = 12 s, is after the run's last sample).
    run = nhms.run(controller="pi").trace
    e, u = run["error"][1:], run["u"][:-1]
    expected = -np.sum((e / 1e-3) ** 2) - 0.01 * np.sum((u / 10.0) ** 2)
    assert sum(rewards[:-1]) == pytest.approx(expected, rel=1e-9)


def test_bad_actions_and_scenarios():
    env = nhms.gym.ServoEnv()
    env.reset(seed=0)
    with pytest.raises(nhms.InputError, match="finite"):
        env.step(np.array([np.nan]))
    with pytest.raises(nhms.InputError):
        nhms.gym.ServoEnv(scenario="nowhere")
    with pytest.raises(nhms.InputError, match="randomize"):
        nhms.gym.ServoEnv(randomize={"mass": {"factor": 2}})
