#!/usr/bin/env python3
"""Alternated timing of whole commands: ROUNDS rounds, each binary once per round, in the order given.

usage: bench/alternate.py ROUNDS label=BINARY [label=BINARY ...] -- ARGS...
Prints uptime before and after, then per label the medians (and extremes) of the wall time
(time.perf_counter around the process) and of the process CPU time (user + sys from os.wait4, microsecond
resolution). stdout and stderr of the runs are discarded.
"""
import os
import statistics
import subprocess
import sys
import time


def main():
    if len(sys.argv) < 4 or "--" not in sys.argv:
        sys.exit(__doc__)
    rounds = int(sys.argv[1])
    sep = sys.argv.index("--")
    bins = [a.split("=", 1) for a in sys.argv[2:sep]]
    args = sys.argv[sep + 1:]
    print(subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
    res = {label: [] for label, _ in bins}
    for _ in range(rounds):
        for label, binary in bins:
            t0 = time.perf_counter()
            p = subprocess.Popen([binary] + args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            _, status, ru = os.wait4(p.pid, 0)
            wall = time.perf_counter() - t0
            if status != 0:
                sys.exit(f"{label}: exit status {status}")
            res[label].append((wall, ru.ru_utime + ru.ru_stime))
    print(subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
    for label, v in res.items():
        w = sorted(x[0] for x in v)
        c = sorted(x[1] for x in v)
        print(f"{label}: n={len(v)} wall median {statistics.median(w):.4f} s (min {w[0]:.4f}) "
              f"cpu median {statistics.median(c):.4f} s (min {c[0]:.4f}, max {c[-1]:.4f})")


if __name__ == "__main__":
    main()
