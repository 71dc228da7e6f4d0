#!/usr/bin/python3
"""The loop-rate study (issue 13 item 4): every controller on the paper scenario at 200, 500,
1000 and 2000 Hz, nominal plant, shipped gains (no retuning per rate), in process.

Stable is the run's own `stable` (docs/control.md "Stability, honestly"); the table also shows,
over the last 0.5 s, max |e| and the peak-to-peak u it judges from. Prints a Markdown
table (MPA/APA over 0-9 s and 9-11 s, metres) and, with --plot PATH, draws MPA 0-9 s against
the rate.

Usage: scripts/loop_rate_study.py [--build build] [--plot docs/figures/loop_rate.png]
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
RATES_HZ = [200, 500, 1000, 2000]
CONTROLLERS = ["casc-lugre", "casc", "pi", "bs2", "casc-ff"]


def config_at(text, controller, rate_hz):
  """The shipped config with the controller's own period set to 1 / rate."""
  period = "%g" % (1.0 / rate_hz)
  if controller == "bs2":
    return re.sub(r"\n  control_period: [^ ]+", "\n  control_period: " + period, text, count=1)
  return re.sub(r"\ncontrol_period: [^ ]+", "\ncontrol_period: " + period, text, count=1)


def run(build, config_path, controller, csv_path):
  out = subprocess.run([os.path.join(build, "bin", "nhms-run"), "--controller", controller,
                        "--config", config_path, "--json", "--csv", csv_path],
                       capture_output=True, text=True)
  if out.returncode != 0:
    return None, False, out.stderr.strip().splitlines()[-1:]
  summary = json.loads(out.stdout)["runs"][0]
  rows = list(csv.DictReader(open(csv_path)))
  end = float(rows[-1]["t"])
  tail = [r for r in rows if float(r["t"]) >= end - 0.5 + 1e-9]
  e = max(abs(float(r["error"])) for r in tail)
  u = [float(r["u"]) for r in tail]
  return summary, summary["stable"], (e, max(u) - min(u))


def main():
  ap = argparse.ArgumentParser()
  ap.add_argument("--build", default=os.path.join(ROOT, "build"))
  ap.add_argument("--plot")
  args = ap.parse_args()
  shipped = open(os.path.join(ROOT, "config", "controllers.yaml")).read()
  results = {}
  with tempfile.TemporaryDirectory() as tmp:
    for c in CONTROLLERS:
      for rate in RATES_HZ:
        cfg = os.path.join(tmp, "c.yaml")
        open(cfg, "w").write(config_at(shipped, c, rate))
        results[(c, rate)] = run(args.build, cfg, c, os.path.join(tmp, "t.csv"))
        print("%s at %d Hz done" % (c, rate), file=sys.stderr, flush=True)
  print("| controller | rate [Hz] | stable | MPA 0-9 s | APA 0-9 s | MPA 9-11 s | APA 9-11 s |"
        " max\\|u\\| [V] | tail max\\|e\\| [m] | tail u p-p [V] |")
  print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
  for c in CONTROLLERS:
    for rate in RATES_HZ:
      s, stable, tail = results[(c, rate)]
      if s is None:
        print("| %s | %d | fault | | | | | | | |" % (c, rate))
        continue
      w = s["windows"]
      print("| %s | %d | %s | %.2e | %.2e | %.2e | %.2e | %.2f | %.1e | %.1e |" % (
          c, rate, "yes" if stable else "no", w["0-9"]["mpa"], w["0-9"]["apa"], w["9-11"]["mpa"],
          w["9-11"]["apa"], s["u_max_abs"], tail[0], tail[1]))
  if args.plot:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for c in CONTROLLERS:
      pts = [(r, results[(c, r)]) for r in RATES_HZ if results[(c, r)][0] is not None]
      ax.plot([r for r, _ in pts], [x[0]["windows"]["0-9"]["mpa"] for _, x in pts], "-o",
              label=c)
      for r, x in pts:
        if not x[1]:
          ax.plot(r, x[0]["windows"]["0-9"]["mpa"], "kx", markersize=10)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("control rate [Hz]")
    ax.set_ylabel("MPA 0-9 s [m]")
    ax.set_title("paper scenario, nominal plant (x: not stable)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.plot, dpi=120)


if __name__ == "__main__":
  main()
