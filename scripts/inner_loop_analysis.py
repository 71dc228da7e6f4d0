#!/usr/bin/python3
"""The inner-loop analysis (issue 13 item 6): runs nhms-inner-loop, prints its tables (operating
points of the paper run; margins, step figures and the lag at 5 Hz for the PID and casc-ff on
the nominal plant and the pressure-loop cases of the robustness sweep; with --retune, the PID
gains that keep a margin on all of them) and draws the Bode plots of the open loop L and of
p_L / p_Ld on the nominal plant.

Usage: scripts/inner_loop_analysis.py [--build build] [--retune] [--plot docs/figures/inner_loop.png]
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def unwrap_deg(values):
  out, offset, last = [], 0.0, None
  for v in values:
    if last is not None:
      while v + offset - last > 180:
        offset -= 360
      while v + offset - last < -180:
        offset += 360
    out.append(v + offset)
    last = v + offset
  return out


def plot(bode_csv, path):
  import matplotlib
  matplotlib.use("Agg")
  import matplotlib.pyplot as plt
  curves = {}
  for row in csv.DictReader(open(bode_csv)):
    curves.setdefault((row["point"], row["loop"]), []).append(row)
  fig, axes = plt.subplots(2, 2, figsize=(12, 8), sharex=True)
  points = list(dict.fromkeys(p for p, _ in curves))
  colours = dict(zip(points, ["C0", "C1", "C2", "C3", "C4"]))
  for (point, loop), rows in curves.items():
    w = [float(r["omega"]) for r in rows]
    style = dict(color=colours[point], linestyle="-" if loop == "PID" else "--",
                 label="%s, %s" % (point, loop))
    for col, kind in enumerate(["open", "closed"]):
      z = [complex(float(r[kind + "_re"]), float(r[kind + "_im"])) for r in rows]
      axes[0][col].semilogx(w, [20 * math.log10(abs(x)) for x in z], **style)
      axes[1][col].semilogx(w, unwrap_deg([math.degrees(math.atan2(x.imag, x.real)) for x in z]),
                            **style)
  axes[0][0].set_title("open loop L = P (C - dff/dp_L), broken at the valve input")
  axes[0][1].set_title("closed loop p_L / p_Ld")
  for col in range(2):
    axes[0][col].set_ylabel("magnitude [dB]")
    axes[1][col].set_ylabel("phase [deg]")
    axes[1][col].set_xlabel("omega [rad/s] (Nyquist %.0f)" % float(rows[-1]["omega"]))
    for row in range(2):
      axes[row][col].grid(True, which="both", alpha=0.3)
  axes[0][0].axhline(0, color="k", lw=0.8)
  axes[1][0].axhline(-180, color="k", lw=0.8)
  axes[0][1].set_ylim(-30, 15)
  axes[1][1].set_ylim(-400, 90)
  axes[0][1].legend(fontsize=7, loc="lower left")
  fig.suptitle("Pressure loop at 200 Hz, nominal plant, load held: PID (solid), casc-ff (dashed)")
  fig.tight_layout()
  os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
  fig.savefig(path, dpi=110)


def main():
  ap = argparse.ArgumentParser()
  ap.add_argument("--build", default=os.path.join(ROOT, "build"))
  ap.add_argument("--retune", action="store_true")
  ap.add_argument("--plot")
  args = ap.parse_args()
  with tempfile.TemporaryDirectory() as tmp:
    bode = os.path.join(tmp, "bode.csv")
    command = [os.path.join(args.build, "bin", "nhms-inner-loop"), "--bode-csv", bode]
    if args.retune:
      command.append("--retune")
    out = subprocess.run(command, capture_output=True, text=True)
    if out.returncode != 0:
      sys.stderr.write(out.stderr)
      return out.returncode
    sys.stdout.write(out.stdout)
    if args.plot:
      plot(bode, args.plot)
  return 0


if __name__ == "__main__":
  sys.exit(main())
