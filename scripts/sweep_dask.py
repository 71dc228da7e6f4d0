#!/usr/bin/python3
"""Runs nhms-sweep's runs on Dask's distributed scheduler: one task per run.

Usage: sweep_dask.py --binary NHMS_SWEEP --runs RUNS.jsonl --rows ROWS.jsonl
                     [--scheduler ADDR] [--workers N]

nhms-sweep decides the runs and orders the rows; this only farms them out (src/nhms/sweep/dask_engine.h
says why Dask). Each task runs `NHMS_SWEEP --run-case JSON` on a worker and returns the JSON row it
printed; ROWS.jsonl gets them in the order of RUNS.jsonl. Without --scheduler: a LocalCluster of N
single-threaded worker processes on loopback. With one, e.g. tcp://host:8786, the cluster's
workers must see the binary, the model and the controller config at the same paths (a shared file
system). A run that fails ends the sweep: one line on stderr naming it, exit 3.
"""
import argparse
import json
import logging
import subprocess
import sys


def run_case(binary, line):
    """One run on a worker: its JSON row, or an error naming the run and what it printed."""
    done = subprocess.run([binary, "--run-case", line], capture_output=True, text=True)
    if done.returncode != 0:
        run = json.loads(line)
        said = (done.stderr.strip().splitlines() or ["(nothing on stderr)"])[-1]
        raise RuntimeError(f"run {run['case']!r} x {run['controller']} x {run['scenario']} "
                           f"exited {done.returncode}: {said}")
    return done.stdout.strip()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", required=True)
    parser.add_argument("--runs", required=True)
    parser.add_argument("--rows", required=True)
    parser.add_argument("--scheduler", default="")
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_args()

    from distributed import Client, LocalCluster

    with open(args.runs) as f:
        lines = [line.strip() for line in f if line.strip()]
    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None,
                               silence_logs=logging.ERROR)
        client = Client(cluster)
    try:
        futures = client.map(run_case, [args.binary] * len(lines), lines, pure=False)
        rows = client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    with open(args.rows, "w") as f:
        for row in rows:
            f.write(row + "\n")


if __name__ == "__main__":
    try:
        main()
    except Exception as e:  # one line for nhms-sweep to report
        print(f"sweep_dask.py: {type(e).__name__}: {e}".replace("\n", " "), file=sys.stderr)
        sys.exit(3)
