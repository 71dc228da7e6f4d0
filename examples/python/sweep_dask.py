#!/usr/bin/env python3
"""A sweep on Dask with two local workers: nhms.sweep(engine="dask") on a distributed.Client
of a LocalCluster, each task one run in a worker process (the GIL released while it runs), the
rows the same as the local engine's.

    PYTHONPATH=build/python .venv/bin/python3 examples/python/sweep_dask.py
"""

import argparse

import distributed

import nhms

SPEC = {"controllers": ["casc-lugre", "pi"],
        "grid": {"mass": {"factor": [0.5, 1, 2]}}}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=4.0, help="s per run")
    args = parser.parse_args()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        workers = len(client.scheduler_info()["workers"])
        rows = nhms.sweep(SPEC, engine="dask", client=client, duration=args.duration)
    print(f"{len(rows)} runs on {workers} workers")
    for row in rows:
        window = next(iter(row["windows"].values()))
        print(f"  {row['case']:<12} {row['controller']:<11} max |e| = {window['max']:.3e} m  "
              f"stable: {row['stable']}")
    local = nhms.sweep(SPEC, jobs=2, duration=args.duration)
    print(f"rows equal the local engine's: {rows == local}")


if __name__ == "__main__":
    main()
