#!/usr/bin/python3
"""The seed's Table 2 beside ours, from `nhms-run --json` summaries.

Usage: paper_table.py REAL.json [IDEAL.json]

MPA = mean |e|, APA = |mean e| of e = y - y_r over the window (docs/control.md). Our APA is
shown only where it is a bias to speak of, at least a tenth of the RMS error (~0 otherwise), and
an APA ratio only between two such.
"""
import json
import sys

# Seed Table 2 (its plant, not ours), metres. The seed's CASC has friction compensation: our
# casc-lugre.
SEED = {("BS2", "0-9"): (7.88e-4, 1.71e-4), ("BS2", "9-11"): (2.10e-3, 1.59e-4),
        ("CASC", "0-9"): (3.90e-4, 7.10e-5), ("CASC", "9-11"): (8.77e-4, 3.64e-5)}
WINDOWS = ("0-9", "9-11")
# kApaMeaningfulShareOfRms of src/nhms/control/figures_of_merit.h.
APA_MEANINGFUL_SHARE_OF_RMS = 0.1


def apa_meaningful(w):
    return w["apa"] >= APA_MEANINGFUL_SHARE_OF_RMS * w["rms"]


def load(path):
    with open(path) as f:
        return json.load(f)["runs"]


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    rows = []
    for path, loop in zip(sys.argv[1:], ("real", "ideal")):
        for run in load(path):
            rows.append((run["controller"], loop, run))
    print("| controller | inner loop | plant | window | MPA [m] | APA [m] | RMS [m] | max [m] |")
    print("|---|---|---|---|---|---|---|---|")
    for (name, window), (mpa, apa) in SEED.items():
        print(f"| {name} (seed) | perfect | seed's | {window} s | {mpa:.2e} | {apa:.2e} | | |")
    near_zero = False
    for name, loop, run in rows:
        for window in WINDOWS:
            w = run["windows"][window]
            apa = f"{w['apa']:.2e}" if apa_meaningful(w) else "~0"
            near_zero |= not apa_meaningful(w)
            print(f"| {name} | {loop} | nhms | {window} s | {w['mpa']:.2e} | {apa} "
                  f"| {w['rms']:.2e} | {w['max']:.2e} |")
    print()
    if near_zero:
        print("APA ~0: the mean error is below a tenth of its RMS, no bias to speak of.")
        print()
    by = {(name, loop): run for name, loop, run in rows}
    for loop in ("real", "ideal"):
        lugre = by.get(("casc-lugre", loop))
        others = [(by.get((n, loop)), n) for n in ("casc", "pi", "bs2")]
        for window in WINDOWS:
            parts = []
            for other, label in others:
                if lugre and other:
                    ours, theirs = lugre["windows"][window], other["windows"][window]
                    m = theirs["mpa"] / ours["mpa"]
                    if apa_meaningful(ours) and apa_meaningful(theirs):
                        apa = f"APA x{theirs['apa'] / ours['apa']:.2f}"
                    else:
                        apa = "APA not compared (~0)"
                    parts.append(f"{label}/casc-lugre MPA x{m:.2f}, {apa}")
            if parts:
                print(f"- {loop} inner loop, {window} s: " + "; ".join(parts))


if __name__ == "__main__":
    main()
