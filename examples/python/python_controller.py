#!/usr/bin/env python3
"""A controller written in Python in nhms's loop, in process (docs/python.md).

PlainPi is the project's `pi` (control/pi_position_controller.cc) in plain Python: the same
law, the same anti-windup, so its run matches the C++ one to rounding. nhms.run calls its
update once per control period with the sample and the reference.

    PYTHONPATH=build/python .venv/bin/python3 examples/python/python_controller.py
"""

import argparse

import nhms


class PlainPi:
    """u = kp e + ki integral(e), e = y_r - y, clamped to +-u_max, the integral held where it
    would push u further into the limit."""

    name = "python-pi"

    def __init__(self, kp, ki, u_max, period):
        self.kp, self.ki, self.u_max, self.period = kp, ki, u_max, period
        self.integral = 0.0

    def reset(self):
        self.integral = 0.0

    def update(self, sample):
        e = sample.y_r - sample.y
        increment = self.ki * self.period * e
        fixed = self.kp * e
        following = self.integral + increment
        if increment > 0.0 and fixed + following > self.u_max:
            self.integral = max(self.integral, self.u_max - fixed)
        elif increment < 0.0 and fixed + following < -self.u_max:
            self.integral = min(self.integral, -self.u_max - fixed)
        else:
            self.integral = following
        u = min(max(fixed + self.integral, -self.u_max), self.u_max)
        return {"u": u, "z1": -e}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=None, help="s (default: the paper's)")
    args = parser.parse_args()
    period = nhms.Controller("pi").period
    ours = nhms.run(controller=PlainPi(kp=400.0, ki=3000.0, u_max=10.0, period=period),
                    duration=args.duration)
    theirs = nhms.run(controller="pi", duration=args.duration)
    print(ours.summary, end="")
    print(theirs.summary, end="")
    gap = abs(ours.trace["y"] - theirs.trace["y"]).max()
    print(f"largest |y_python - y_cpp| = {gap:.3g} m")


if __name__ == "__main__":
    main()
