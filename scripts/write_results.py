#!/usr/bin/python3
"""Writes docs/results.md from the outputs `scripts/run-paper --results` leaves in OUT_DIR, so that
every figure in it comes from a command and none can go stale (tests/docs: the committed file is
checked against the paper digest it records and against a fresh paper run).

Inputs in OUT_DIR: paper.json, paper-ideal.json (nhms-run --json over LCM, real and ideal inner
loop), robustness.jsonl, between_and_beyond.jsonl, box_corners.jsonl (nhms-sweep --jsonl),
ops.json (nhms-run --count-ops --json), loop_rate.md (scripts/loop_rate_study.py),
inner_loop.md (scripts/inner_loop_analysis.py --retune).

Usage: scripts/write_results.py OUT_DIR DIGESTS OUTPUT.md
  DIGESTS: tests/digest/paper.sha256, whose hash the document records.
"""
import hashlib
import json
import math
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

# The seed's Table 3 (operation counts per update) for its two laws.
SEED_OPS = {"BS2 (seed)": (699, 513, "(222 assignments)"), "CASC (seed)": (16, 15, "(4 assignments)")}


def load_json(path):
    with open(path) as f:
        return json.load(f)


def load_jsonl(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def fmt(value):
    return "-" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.2e}"


def digest_of(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def paper_table(out):
    return subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "paper_table.py"),
                           os.path.join(out, "paper.json"), os.path.join(out, "paper-ideal.json")],
                          check=True, capture_output=True, text=True).stdout.rstrip("\n")


def window(row, label):
    w = row.get("windows", {}).get(label)
    return w.get("mpa") if isinstance(w, dict) else None


def sweep_table(rows):
    """One row per case, one column pair (stable, MPA 0-9) per controller."""
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    cases = list(dict.fromkeys(r["case"] for r in rows))
    by = {(r["case"], r["controller"]): r for r in rows}
    head = "| case | " + " | ".join(f"{c} MPA 0-9 [m] | {c} stable" for c in controllers) + " |"
    sep = "|---|" + "---:|---|" * len(controllers)
    lines = [head, sep]
    for case in cases:
        cells = []
        for c in controllers:
            r = by.get((case, c))
            if r is None:
                cells += ["", ""]
                continue
            stable = r.get("stable")
            cells += [fmt(window(r, "0-9")),
                      "fault" if r.get("fault") else ("yes" if stable else ("-" if stable is None else "NO"))]
        lines.append(f"| {case} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def sweep_summary(rows):
    """Per controller: runs, stable runs, worst and median MPA 0-9 over the stable ones."""
    lines = ["| controller | runs | stable | worst MPA 0-9 [m] | median MPA 0-9 [m] |",
             "|---|---:|---:|---:|---:|"]
    for c in dict.fromkeys(r["controller"] for r in rows):
        mine = [r for r in rows if r["controller"] == c]
        stable = [r for r in mine if r.get("stable") and not r.get("fault")]
        mpas = sorted(m for m in (window(r, "0-9") for r in stable) if m is not None)
        worst = mpas[-1] if mpas else None
        median = mpas[len(mpas) // 2] if mpas else None
        lines.append(f"| {c} | {len(mine)} | {len(stable)} | {fmt(worst)} | {fmt(median)} |")
    return "\n".join(lines)


def ops_table(ops):
    lines = ["| controller | mul/div | add/sub | functions |", "|---|---:|---:|---:|"]
    for name, (mul, add, fun) in SEED_OPS.items():
        lines.append(f"| {name} | {mul} | {add} | {fun} |")
    for run in ops["runs"]:
        o = run["ops_per_update"]
        lines.append(f"| {run['controller']} | {o['mul_div']:.1f} | {o['add_sub']:.1f} | "
                     f"{o['functions']:.1f} |")
    return "\n".join(lines)


def read(path):
    with open(path) as f:
        return f.read().rstrip("\n")


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    out, digests, target = sys.argv[1:]
    parts = {
        "digest": digest_of(digests),
        "paper": paper_table(out),
        "robustness": sweep_table(load_jsonl(os.path.join(out, "robustness.jsonl"))),
        "between": sweep_summary(load_jsonl(os.path.join(out, "between_and_beyond.jsonl"))),
        "corners": sweep_summary(load_jsonl(os.path.join(out, "box_corners.jsonl"))),
        "ops": ops_table(load_json(os.path.join(out, "ops.json"))),
        "loop_rate": read(os.path.join(out, "loop_rate.md")),
        "inner_loop": read(os.path.join(out, "inner_loop.md")),
    }
    with open(os.path.join(ROOT, "docs", "results.template.md")) as f:
        text = f.read().format(**parts)
    tmp = target + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, target)


if __name__ == "__main__":
    main()
