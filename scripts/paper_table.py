#!/usr/bin/python3
"""The seed's Table 2 beside ours, from `nhms-run --json` summaries.

Usage: paper_table.py REAL.json [IDEAL.json]

MPA = mean |e|, APA = |mean e| of e = y - y_r over the window (docs/control.md).
"""
import json
import sys

# Seed Table 2 (its plant, not ours), metres. The seed's CASC has friction compensation: our
# casc-lugre.
SEED = {("BS2", "0-9"): (7.88e-4, 1.71e-4), ("BS2", "9-11"): (2.10e-3, 1.59e-4),
        ("CASC", "0-9"): (3.90e-4, 7.10e-5), ("CASC", "9-11"): (8.77e-4, 3.64e-5)}
WINDOWS = ("0-9", "9-11")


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
    for name, loop, run in rows:
        for window in WINDOWS:
            w = run["windows"][window]
            print(f"| {name} | {loop} | nhms | {window} s | {w['mpa']:.2e} | {w['apa']:.2e} "
                  f"| {w['rms']:.2e} | {w['max']:.2e} |")
    print()
    by = {(name, loop): run for name, loop, run in rows}
    for loop in ("real", "ideal"):
        lugre = by.get(("casc-lugre", loop))
        others = [(by.get((n, loop)), n) for n in ("casc", "pi", "bs2")]
        for window in WINDOWS:
            parts = []
            for other, label in others:
                if lugre and other:
                    m = other["windows"][window]["mpa"] / lugre["windows"][window]["mpa"]
                    a = other["windows"][window]["apa"] / lugre["windows"][window]["apa"]
                    parts.append(f"{label}/casc-lugre MPA x{m:.2f}, APA x{a:.2f}")
            if parts:
                print(f"- {loop} inner loop, {window} s: " + "; ".join(parts))


if __name__ == "__main__":
    main()
