#!/usr/bin/python3
"""Figures in the manner of the seed's Figs. 3-7 from an nhms trace CSV.

Usage: plot_run.py TRACE.csv OUT_DIR [--colour=NAME=COLOUR ...]

Writes position.png (y against y_r), tracking_error.png, valve_voltage.png (runs on the real
inner loop only) and load_pressure.png (p_L against the desired p_Ld). One line per run; a run is a controller on one inner loop.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Each controller's colour, given by nhms-run and nhms-report from the controller registry
# (ControllerColour, src/nhms/control/controller_registry.h): the same in every plot. The reference
# is black.
COLOURS = {}


def read_runs(path):
    runs = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        for row in reader:
            ideal = row["ideal_inner_loop"] == "1"
            key = (row["controller"], ideal)
            run = runs.setdefault(key, {c: [] for c in ("t", "y_r", "y", "error", "u", "p_l", "p_l_desired")})
            for c in run:
                run[c].append(float(row[c]))
    if not runs:
        sys.exit(f"plot_run.py: {path}: no samples")
    return runs


def label(key):
    controller, ideal = key
    return f"{controller} (ideal inner loop)" if ideal else controller


def style(key):
    controller, ideal = key
    return {"color": COLOURS.get(controller, None), "linestyle": "--" if ideal else "-", "linewidth": 1.0}


def save_complete(fig, path, **options):
    """The figure under a temporary name, renamed onto path when written: never a half PNG."""
    temporary = os.path.join(os.path.dirname(path) or ".", "." + os.path.basename(path) + ".tmp")
    fig.savefig(temporary, format="png", **options)
    os.replace(temporary, path)


def save(fig, out_dir, name):
    fig.tight_layout()
    save_complete(fig, os.path.join(out_dir, name), dpi=120)
    plt.close(fig)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--colour=")]
    for a in sys.argv[1:]:
        if a.startswith("--colour="):
            name, _, colour = a[len("--colour="):].rpartition("=")
            COLOURS[name] = colour
    if len(args) != 2:
        sys.exit(__doc__)
    path, out_dir = args
    os.makedirs(out_dir, exist_ok=True)
    runs = read_runs(path)
    first = next(iter(runs.values()))

    fig, ax = plt.subplots(figsize=(10, 4.5))
    ax.plot(first["t"], [1e3 * v for v in first["y_r"]], color="black", linewidth=1.2, label="reference y_r")
    for key, run in runs.items():
        ax.plot(run["t"], [1e3 * v for v in run["y"]], label=label(key), **style(key))
    ax.set(xlabel="time [s]", ylabel="position y [mm]", title="Position y and filtered reference y_r")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    save(fig, out_dir, "position.png")

    fig, axes = plt.subplots(2, 1, figsize=(10, 6), gridspec_kw={"height_ratios": [2, 1]})
    for key, run in runs.items():
        axes[0].plot(run["t"], [1e3 * v for v in run["error"]], label=label(key), **style(key))
        window = [(t, e) for t, e in zip(run["t"], run["error"]) if 9.0 <= t < 11.0]
        axes[1].plot([t for t, _ in window], [1e3 * e for _, e in window], **style(key))
    axes[0].set(ylabel="tracking error y - y_r [mm]", title="Tracking error")
    axes[1].set(xlabel="time [s]", ylabel="[mm], 9-11 s")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8)
    save(fig, out_dir, "tracking_error.png")

    driven = {key: run for key, run in runs.items() if not key[1]}  # ideal: u drives no valve
    if driven:
        fig, ax = plt.subplots(figsize=(10, 4))
        for key, run in driven.items():
            ax.plot(run["t"], run["u"], label=label(key), **style(key))
        ax.set(xlabel="time [s]", ylabel="valve voltage u [V]", title="Valve input voltage")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
        save(fig, out_dir, "valve_voltage.png")

    fig, axes = plt.subplots(len(runs), 1, figsize=(10, 2.6 * len(runs)), sharex=True, squeeze=False)
    for ax, (key, run) in zip(axes[:, 0], runs.items()):
        if any(run["p_l_desired"]):  # pi has no pressure loop
            ax.plot(run["t"], [1e-5 * p for p in run["p_l_desired"]], color="black", linewidth=0.9, label="desired p_Ld")
        ax.plot(run["t"], [1e-5 * p for p in run["p_l"]], label=f"p_L, {label(key)}", **style(key))
        ax.set(ylabel="load pressure [bar]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[0, 0].set_title("Load pressure p_L = p_A - p_B against desired p_Ld")
    axes[-1, 0].set_xlabel("time [s]")
    save(fig, out_dir, "load_pressure.png")


if __name__ == "__main__":
    main()
