#!/usr/bin/env python3
"""nhms.gym.ServoEnv with the project's PI as the policy: an episode of the paper scenario and
its return (reward -(e / 1 mm)^2 - 0.01 (u / u_max)^2 per control period). Nothing is trained:
this is the loop a learning agent would run, and the return a learned policy has to beat.

    PYTHONPATH=build/python .venv/bin/python3 examples/python/gym_pi_policy.py
"""

import numpy as np

import nhms
import nhms.gym


def main():
    env = nhms.gym.ServoEnv(scenario="paper")
    policy = nhms.Controller("pi")
    observation, info = env.reset(seed=0)
    policy.reset()
    episode_return, steps, done = 0.0, 0, False
    while not done:
        y, v, p_a, p_b, y_r, dy_r, ddy_r = observation
        u, _ = policy.update(nhms.Sample(t=info["t"], y=y, v=v, p_a=p_a, p_b=p_b, y_r=y_r,
                                         dy_r=dy_r, ddy_r=ddy_r))
        observation, reward, terminated, truncated, info = env.step(np.array([u]))
        episode_return += reward
        steps += 1
        done = terminated or truncated
    env.close()
    print(f"return of the PI policy over {steps} steps ({steps * env.plant.control_period:g} s "
          f"of the paper scenario): {episode_return:.1f}")


if __name__ == "__main__":
    main()
