#!/usr/bin/env python3
"""The figures of nhms-identify --report: measured against simulated position and chamber
pressures, start and fitted model, and the fitted model's residuals, for the fitting record and
the validation record (docs/identification.md). Usage: plot_identification.py SIGNALS.csv DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = {}
    with open(sys.argv[1], newline="") as f:
        for row in csv.DictReader(f):
            rows.setdefault(row["record"], []).append(row)
    for record, data in rows.items():
        t = [float(r["t"]) for r in data]
        fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
        signals = [("y", 1e3, "y, mm"), ("p_a", 1e-5, "p_A, bar"), ("p_b", 1e-5, "p_B, bar")]
        for ax, (name, scale, label) in zip(axes, signals):
            ax.plot(t, [float(r[name]) * scale for r in data], "k", lw=0.8, label="measured")
            ax.plot(t, [float(r[name + "_start"]) * scale for r in data], color="0.6", lw=0.8,
                    ls="--", label="start model")
            ax.plot(t, [float(r[name + "_fit"]) * scale for r in data], "C0", lw=0.8,
                    label="fitted model")
            ax.set_ylabel(label)
            ax.grid(True, lw=0.3)
        axes[0].legend(loc="upper right", fontsize=8)
        res = axes[3]
        res.plot(t, [(float(r["y"]) - float(r["y_fit"])) * 1e6 for r in data], "C0", lw=0.6,
                 label="y - y_fit, um")
        res2 = res.twinx()
        res2.plot(t, [(float(r["p_a"]) - float(r["p_a_fit"])) * 1e-5 for r in data], "C1",
                  lw=0.6, label="p_A - fit, bar")
        res2.plot(t, [(float(r["p_b"]) - float(r["p_b_fit"])) * 1e-5 for r in data], "C2",
                  lw=0.6, label="p_B - fit, bar")
        res.set_ylabel("y residual, um")
        res2.set_ylabel("pressure residuals, bar")
        res.set_xlabel("t, s")
        res.grid(True, lw=0.3)
        lines = res.get_legend_handles_labels()[0] + res2.get_legend_handles_labels()[0]
        res.legend(lines, [ln.get_label() for ln in lines], loc="upper right", fontsize=8)
        fig.suptitle(f"{record} record: measured and simulated")
        fig.tight_layout()
        fig.savefig(os.path.join(sys.argv[2], f"identification_{record}.png"), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main()
