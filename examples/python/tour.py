#!/usr/bin/env python3
"""A tour of nhms from Python: the plant stepped by hand, a closed-loop run of the paper
scenario, its figures and trace, and a plot (matplotlib, where installed).

    PYTHONPATH=build/python .venv/bin/python3 examples/python/tour.py --plot tour.png
"""

import argparse

import nhms


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", help="write the tracking figure to this PNG")
    args = parser.parse_args()

    # The plant: the shipped model, 1 V on the valve for half a second.
    plant = nhms.Plant()
    print(f"plant {plant.source}: timestep {plant.timestep} s, control period "
          f"{plant.control_period} s, M = {plant.parameters['mass'].value} "
          f"{plant.parameters['mass'].unit}")
    plant.step(1.0, periods=100)
    state = dict(zip(nhms.STATE_FIELDS, plant.state))
    print(f"after 0.5 s at 1 V: y = {state['y'] * 1e3:.2f} mm, v = {state['v'] * 1e3:.1f} mm/s, "
          f"p_A - p_B = {(state['p_a'] - state['p_b']) / 1e5:.1f} bar")

    # The controllers, and one run of the paper scenario.
    print("controllers:", ", ".join(f"{c.name} ({c.period * 1e3:g} ms)"
                                    for c in nhms.controllers()))
    result = nhms.run(scenario="paper", controller="casc-lugre")
    print(result.summary, end="")
    print(f"stable: {result.stable}; |u|max = {result.saturation['u_max_abs']:.2f} V")

    if args.plot:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("no matplotlib: no plot")
            return
        trace = result.trace
        figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
        top.plot(trace["t"], trace["y_r"] * 1e3, label="y_r")
        top.plot(trace["t"], trace["y"] * 1e3, "--", label="y")
        top.set_ylabel("position [mm]")
        top.legend()
        bottom.plot(trace["t"], trace["error"] * 1e3)
        bottom.set_ylabel("e [mm]")
        bottom.set_xlabel("t [s]")
        figure.savefig(args.plot, dpi=100)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
