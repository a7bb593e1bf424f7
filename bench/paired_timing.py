#!/usr/bin/python3
"""Paired whole-command timing: two commands (two builds, or a change and its baseline) run
alternately, A B A B ..., so that both see the same load; prints each run, the medians of wall and
CPU time, their ratio, and the load average before and after. On a shared machine only such a pair,
taken in the same minutes, says which is faster; one timing alone says little.

  bench/paired_timing.py -n 7 --setup 'rm -rf /tmp/o' \
      --a 'before/slidelab batch m.csv --out /tmp/o --no-progress' \
      --b 'build/slidelab batch m.csv --out /tmp/o --no-progress'

Commands run through /bin/sh with their output discarded; a command that exits other than 0 (or
--ok codes) stops the timing, as its time would measure a failure.
"""

import argparse
import os
import statistics
import subprocess
import sys
import time


def run_once(command, ok_codes):
    start = time.perf_counter()
    child = subprocess.Popen(command, shell=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode not in ok_codes:
        sys.exit(f"paired_timing: '{command}' exited {child.returncode}; nothing to time")
    return wall, usage.ru_utime + usage.ru_stime


def load():
    return " ".join(f"{value:.2f}" for value in os.getloadavg())


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--a", required=True, help="the first command (the baseline)")
    parser.add_argument("--b", required=True, help="the second command (the change)")
    parser.add_argument("--label-a", default="A")
    parser.add_argument("--label-b", default="B")
    parser.add_argument("-n", "--runs", type=int, default=5, help="timed runs of each (default 5)")
    parser.add_argument("--warmup", type=int, default=1, help="untimed runs of each first (default 1: page cache)")
    parser.add_argument("--setup", default="", help="an untimed command before every run (e.g. removing an output folder)")
    parser.add_argument("--ok", default="0", help="exit codes that count as success, comma separated (default 0)")
    args = parser.parse_args()
    if args.runs < 1:
        sys.exit("paired_timing: -n must be at least 1")
    ok_codes = {int(code) for code in args.ok.split(",")}

    def timed(command):
        if args.setup:
            subprocess.run(args.setup, shell=True, check=True)
        return run_once(command, ok_codes)

    print(f"cores: {os.cpu_count()}   load average before: {load()}")
    for _ in range(args.warmup):
        timed(args.a)
        timed(args.b)
    results = {args.label_a: [], args.label_b: []}
    for index in range(args.runs):
        # Alternate which goes first, so neither always follows the other.
        order = [(args.label_a, args.a), (args.label_b, args.b)]
        if index % 2:
            order.reverse()
        for label, command in order:
            wall, cpu = timed(command)
            results[label].append((wall, cpu))
            print(f"  run {index + 1} {label}: wall {wall:.4f} s  cpu {cpu:.4f} s")
    print(f"load average after: {load()}")
    medians = {}
    for label, runs in results.items():
        wall = statistics.median(run[0] for run in runs)
        cpu = statistics.median(run[1] for run in runs)
        medians[label] = (wall, cpu)
        print(f"{label}: median wall {wall:.4f} s, median cpu {cpu:.4f} s ({len(runs)} runs; "
              f"wall {min(r[0] for r in runs):.4f}-{max(r[0] for r in runs):.4f} s)")
    (wall_a, cpu_a), (wall_b, cpu_b) = medians[args.label_a], medians[args.label_b]
    print(f"ratio {args.label_a}/{args.label_b}: wall {wall_a / wall_b:.2f}x, cpu {cpu_a / cpu_b:.2f}x")


if __name__ == "__main__":
    main()
