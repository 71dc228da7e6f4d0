#!/usr/bin/python3
"""Heatmaps of an nhms-sweep CSV: one PNG per pair of grid parameters.

Usage: plot_sweep.py SWEEP.csv OUT_DIR PARAM PARAM [PARAM...]

Writes heatmap_<A>_<B>.png for each pair (A, B) of the PARAMs (the grid's axes): A across, B up,
one panel per controller and scenario, colour the MPA over 0-9 s (mm, logarithmic), the value
written in each cell, an unstable run framed in red. With more than two axes a cell shows the worst
(largest) MPA over the others, and is stable only if all of them are.
"""
import csv
import itertools
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as colors  # noqa: E402
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

MPA = "mpa_0-9"


def read_rows(path, params):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_sweep.py: {path}: no rows")
    for p in params + [MPA]:
        if p not in rows[0]:
            sys.exit(f"plot_sweep.py: {path}: no column {p!r}")
    return rows


def cells(rows, a, b):
    """(a value, b value) -> (worst MPA in mm, all stable)."""
    out = {}
    for r in rows:
        key = (float(r[a]), float(r[b]))
        mpa = float(r[MPA]) * 1e3 if r[MPA] != "nan" else math.inf
        stable = r["stable"] == "1"
        worst, all_stable = out.get(key, (-math.inf, True))
        out[key] = (max(worst, mpa), all_stable and stable)
    return out


def panel(ax, rows, a, b, norm):
    grid = cells(rows, a, b)
    xs = sorted({k[0] for k in grid})
    ys = sorted({k[1] for k in grid})
    z = [[grid.get((x, y), (math.nan, False))[0] for x in xs] for y in ys]
    finite = [[v if math.isfinite(v) else math.nan for v in row] for row in z]
    image = ax.imshow(finite, origin="lower", cmap="viridis", norm=norm, aspect="auto")
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            mpa, stable = grid.get((x, y), (math.nan, False))
            text = f"{mpa:.3g}" if math.isfinite(mpa) else "diverged"
            if not stable:
                text += "\nunstable"
                ax.add_patch(patches.Rectangle((i - 0.5, j - 0.5), 1, 1, fill=False,
                                               edgecolor="red", linewidth=2.5))
            ax.text(i, j, text, ha="center", va="center", fontsize=7, color="white")
    ax.set_xticks(range(len(xs)), [f"{x:.4g}" for x in xs])
    ax.set_yticks(range(len(ys)), [f"{y:.4g}" for y in ys])
    ax.set(xlabel=a, ylabel=b)
    return image


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    path, out_dir, params = sys.argv[1], sys.argv[2], sys.argv[3:]
    rows = read_rows(path, params)
    os.makedirs(out_dir, exist_ok=True)
    runs = sorted({(r["controller"], r["scenario"]) for r in rows})
    mpas = [float(r[MPA]) * 1e3 for r in rows if r[MPA] != "nan" and float(r[MPA]) > 0]
    norm = colors.LogNorm(vmin=min(mpas), vmax=max(mpas)) if mpas else None
    for a, b in itertools.combinations(params, 2):
        fig, axes = plt.subplots(1, len(runs), figsize=(5.5 * len(runs), 4.5), squeeze=False)
        for ax, (controller, scenario) in zip(axes[0], runs):
            chosen = [r for r in rows if (r["controller"], r["scenario"]) == (controller, scenario)]
            image = panel(ax, chosen, a, b, norm)
            ax.set_title(f"{controller}, {scenario}: MPA 0-9 s [mm]\n(red frame: not stable)",
                         fontsize=9)
        fig.colorbar(image, ax=axes[0].tolist(), label="MPA 0-9 s [mm]")
        fig.savefig(os.path.join(out_dir, f"heatmap_{a}_{b}.png"), dpi=120, bbox_inches="tight")
        plt.close(fig)


if __name__ == "__main__":
    main()
