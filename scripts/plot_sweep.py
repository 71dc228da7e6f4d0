#!/usr/bin/python3
"""Heatmaps of an nhms-sweep CSV: one PNG per pair of grid parameters.

Usage: plot_sweep.py SWEEP.csv OUT_DIR PARAM PARAM [PARAM...]

Writes heatmap_<A>_<B>.png for each pair (A, B) of the PARAMs (the grid's axes): A across, B up,
one panel per controller and scenario, colour the MPA (mm, logarithmic) over the first window that
any row computed, named in every title, the value written in each cell, an unstable run framed in
red. A run that did not cover the window (an empty field: it stopped early) is a blank cell saying
"not computed" ("fault" when it diverged). Prints one line per PNG: its window and blank cells.
With more than two axes a cell shows the worst (largest) MPA over the others, and is stable only if
all of them are.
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



def read_rows(path, params):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_sweep.py: {path}: no rows")
    for p in params:
        if p not in rows[0]:
            sys.exit(f"plot_sweep.py: {path}: no column {p!r}")
    return rows


def drawn_window(path, rows):
    """The column and label of the first window any row computed (a non-empty MPA)."""
    for column in rows[0]:
        if column.startswith("mpa_") and any(r[column] != "" for r in rows):
            return column, column[len("mpa_"):]
    sys.exit(f"plot_sweep.py: {path}: no row computed any window (every run stopped early)")


def cells(rows, a, b, mpa_column):
    """(a value, b value) -> (worst MPA in mm, all stable, what a blank cell is)."""
    out = {}
    for r in rows:
        key = (float(r[a]), float(r[b]))
        text = r[mpa_column]
        mpa = float(text) * 1e3 if text not in ("", "nan") else math.inf
        # "1" stable, "0" not, "" not judged (too short to judge): only "1" counts as stable.
        stable = r["stable"] == "1"
        blank = "fault" if r["fault"] else "not computed" if text == "" else "diverged"
        worst, all_stable, why = out.get(key, (-math.inf, True, None))
        if mpa == math.inf:
            why = why or blank
        out[key] = (max(worst, mpa), all_stable and stable, why)
    return out


def panel(ax, rows, a, b, norm, mpa_column):
    grid = cells(rows, a, b, mpa_column)
    xs = sorted({k[0] for k in grid})
    ys = sorted({k[1] for k in grid})
    z = [[grid.get((x, y), (math.nan, False, None))[0] for x in xs] for y in ys]
    finite = [[v if math.isfinite(v) else math.nan for v in row] for row in z]
    image = ax.imshow(finite, origin="lower", cmap="viridis", norm=norm, aspect="auto")
    blanks = {}
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            mpa, stable, blank = grid.get((x, y), (math.nan, False, "not run"))
            text = f"{mpa:.3g}" if math.isfinite(mpa) else blank
            if not math.isfinite(mpa):
                blanks[blank] = blanks.get(blank, 0) + 1
            if not stable:
                text += "\nunstable"
                ax.add_patch(patches.Rectangle((i - 0.5, j - 0.5), 1, 1, fill=False,
                                               edgecolor="red", linewidth=2.5))
            ax.text(i, j, text, ha="center", va="center", fontsize=7, color="white")
    ax.set_xticks(range(len(xs)), [f"{x:.4g}" for x in xs])
    ax.set_yticks(range(len(ys)), [f"{y:.4g}" for y in ys])
    ax.set(xlabel=a, ylabel=b)
    return image, blanks


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    path, out_dir, params = sys.argv[1], sys.argv[2], sys.argv[3:]
    rows = read_rows(path, params)
    os.makedirs(out_dir, exist_ok=True)
    mpa_column, window = drawn_window(path, rows)
    runs = sorted({(r["controller"], r["scenario"]) for r in rows})
    mpas = [float(r[mpa_column]) * 1e3 for r in rows
            if r[mpa_column] not in ("", "nan") and float(r[mpa_column]) > 0]
    norm = colors.LogNorm(vmin=min(mpas), vmax=max(mpas)) if mpas else None
    for a, b in itertools.combinations(params, 2):
        fig, axes = plt.subplots(1, len(runs), figsize=(5.5 * len(runs), 4.5), squeeze=False)
        blanks = {}
        for ax, (controller, scenario) in zip(axes[0], runs):
            chosen = [r for r in rows if (r["controller"], r["scenario"]) == (controller, scenario)]
            image, panel_blanks = panel(ax, chosen, a, b, norm, mpa_column)
            for why, count in panel_blanks.items():
                blanks[why] = blanks.get(why, 0) + count
            ax.set_title(f"{controller}, {scenario}: MPA {window} s [mm]\n(red frame: not stable)",
                         fontsize=9)
        fig.colorbar(image, ax=axes[0].tolist(), label=f"MPA {window} s [mm]")
        png = os.path.join(out_dir, f"heatmap_{a}_{b}.png")
        temporary = os.path.join(out_dir, f".heatmap_{a}_{b}.png.tmp")  # renamed when complete
        fig.savefig(temporary, format="png", dpi=120, bbox_inches="tight")
        os.replace(temporary, png)
        plt.close(fig)
        blank = ", ".join(f"{count} {why}" for why, count in sorted(blanks.items()))
        print(f"{png}: MPA {window} s; blank cells: {blank or 'none'}")


if __name__ == "__main__":
    main()
