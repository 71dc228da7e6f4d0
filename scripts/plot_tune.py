#!/usr/bin/python3
"""The objective's history of an nhms-tune run: history.csv as a PNG.

Usage: plot_tune.py HISTORY.csv OUT.png --start OBJECTIVE [--title TEXT]

One dot per evaluation in the order CMA-ES asked for them, the objective on a logarithmic axis;
an infeasible evaluation (its objective is the penalty, 1 + cases failing) is a red cross at the
top of the axis rather than on the penalty's scale, the best feasible so far a line, the start's
objective a dashed line. Run by nhms-tune with Debian's python3 (python3-matplotlib).
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("history")
    parser.add_argument("png")
    parser.add_argument("--start", type=float, required=True)
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    with open(args.history, newline="") as f:
        rows = list(csv.DictReader(f))
    feasible = [(int(r["evaluation"]), float(r["objective"])) for r in rows if r["feasible"] == "1"]
    infeasible = [int(r["evaluation"]) for r in rows if r["feasible"] != "1"]

    fig, ax = plt.subplots(figsize=(8, 4.5))
    values = [v for _, v in feasible] + ([args.start] if args.start < 1 else [])
    top = max(values) * 1.5 if values else 1.0
    if feasible:
        ax.semilogy([e for e, _ in feasible], [v for _, v in feasible], "o", ms=4,
                    color="tab:blue", label="evaluation (feasible)")
        best, line = float("inf"), []
        for e, v in feasible:
            best = min(best, v)
            line.append((e, best))
        ax.step([e for e, _ in line], [b for _, b in line], where="post", color="tab:green",
                label=f"best so far ({line[-1][1]:.4g})")
    if infeasible:
        ax.semilogy(infeasible, [top] * len(infeasible), "x", color="tab:red",
                    label=f"infeasible ({len(infeasible)})")
    if args.start < 1:  # a feasible start
        ax.axhline(args.start, ls="--", color="gray", label=f"start ({args.start:.4g})")
    ax.set_yscale("log")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective [m]")
    ax.set_title(args.title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)


if __name__ == "__main__":
    try:
        main()
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"plot_tune.py: {type(e).__name__}: {e}")
