"""1000 runs leave neither references nor memory behind."""

import gc
import sys

import nhms


def rss_kib():
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


def test_a_thousand_runs_leak_nothing():
    def hold(sample):
        return 0.1

    refs_before = sys.getrefcount(hold)
    for _ in range(100):  # warm up: allocators and caches reach their steady size
        nhms.run(controller=hold, duration=0.02).trace
    rss = []
    for batch in range(2):  # 1000 runs, a Python controller's and a C++ one's in turn
        gc.collect()
        rss.append(rss_kib())
        for k in range(500):
            nhms.run(controller=hold if k % 2 else "pi", duration=0.02).trace
    gc.collect()
    rss.append(rss_kib())
    assert sys.getrefcount(hold) == refs_before
    # A leaked plant (mjModel + mjData) is ~100 kB: 500 of them would be ~50 MB. The second
    # batch is judged, the first may still grow the heap to its working size.
    grown = rss[2] - rss[1]
    assert grown < 4 * 1024, f"RSS grew {grown} KiB over 500 runs (all: {rss})"
