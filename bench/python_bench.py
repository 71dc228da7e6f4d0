#!/usr/bin/env python3
"""The Python package's speed (docs/python.md "Speed"), beside nhms-run in one go:

  1. nhms.run with a C++ controller against nhms-run --transport inproc on the same run: the
     loop's wall time (both JSONs' wall_time_s, measured by the same code) and the whole call
     (nhms.run, model and config read included, against the nhms-run process);
  2. a run with a PI in plain Python (examples/python/python_controller.py) as the controller:
     its realtime factor (12 s of simulated time over the loop's wall time);
  3. nhms.sweep on 2 threads against 1 on the same spec.

Medians of --repetitions. Run it on an otherwise idle machine with two cores or more:

    .venv/bin/python3 bench/python_bench.py [--build build] [--repetitions 5]
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

SOURCE = pathlib.Path(__file__).resolve().parents[1]


def median_time(call, repetitions):
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(SOURCE / "build"))
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--controller", default="casc-lugre")
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    sys.path.insert(0, str(SOURCE / "examples" / "python"))
    import nhms
    from python_controller import PlainPi

    nhms_run = os.path.join(args.build, "bin", "nhms-run")
    command = [nhms_run, "--json", "--controller", args.controller]
    program_loop, package_loop = [], []

    def program():
        out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
        program_loop.append(json.loads(out)["runs"][0]["wall_time_s"])

    def package():
        package_loop.append(nhms.run(controller=args.controller).json["runs"][0]["wall_time_s"])

    # Interleaved, so that a change of the machine's load falls on both alike.
    program_call, package_call = [], []
    for _ in range(args.repetitions):
        program_call.append(median_time(program, 1))
        package_call.append(median_time(package, 1))
    loop_ratio = statistics.median(package_loop) / statistics.median(program_loop)
    call_ratio = statistics.median(package_call) / statistics.median(program_call)
    print(f"1. {args.controller}, paper scenario: loop nhms.run "
          f"{statistics.median(package_loop) * 1e3:.1f} ms, nhms-run "
          f"{statistics.median(program_loop) * 1e3:.1f} ms: {loop_ratio:.3f}x; whole call "
          f"{statistics.median(package_call) * 1e3:.1f} ms against the process's "
          f"{statistics.median(program_call) * 1e3:.1f} ms: {call_ratio:.3f}x (bar: <= 1.1x)")

    period = nhms.Controller("pi").period
    factors = []
    for _ in range(args.repetitions):
        run = nhms.run(controller=PlainPi(kp=400.0, ki=3000.0, u_max=10.0, period=period))
        factors.append(run.json["runs"][0]["realtime_factor"])
    print(f"2. PI in plain Python, paper scenario: {statistics.median(factors):.0f}x real time "
          f"(bar: >= 50x)")

    spec = {"controllers": ["casc-lugre", "casc", "pi", "casc-ff"],
            "grid": {"mass": {"factor": [0.5, 2]}}, "duration": 6.0}
    one = median_time(lambda: nhms.sweep(spec, jobs=1), args.repetitions)
    two = median_time(lambda: nhms.sweep(spec, jobs=2), args.repetitions)
    print(f"3. nhms.sweep, 8 runs of 6 s: jobs=1 {one:.2f} s, jobs=2 {two:.2f} s: "
          f"{one / two:.2f}x (bar: >= 1.8x; {os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
