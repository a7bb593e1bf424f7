#!/usr/bin/python3
"""Timings of `import slidelab` against the C++ it calls (a timing script, never a test):

1. the batch benchmark's 2,000 records x 3 yields x 3 engines (batch_bench's BM_Batch/2000/3, reading
   included) against slidelab.batch of the same 18,000 cases from records already in memory as numpy
   arrays: the ratio of the wall times (target: within 10 %);
2. the per-call overhead of slidelab.run on a tiny scenario: the call's wall time minus the engine's
   own run (Result.wall_time_s, timed in C++ by Engine::Run) (target: under 50 us).

Usage, from the repository's root after the build:
  PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py [--repetitions 3] [--build build]
"""
import argparse
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

SUITE = pathlib.Path(tempfile.gettempdir()) / "slidelab_batch_bench"  # bench/batch_bench.cc's BenchDir()
KY = ("0.05", "0.1", "0.2")
ENGINES = ("newmark", "decoupled", "coupled")
RECORDS = 2000

TINY = {"name": "tiny", "body": {"kind": "rigid", "base": {"mass": 1.0, "size": [0.5, 0.5, 0.5]}},
        "interface": {"condition": "free", "sliding": "two-way", "friction": {"static": 0.1, "kinetic": 0.1}},
        "excitation": {"kind": "pulse", "amplitude": 2.0, "length": 0.1, "duration": 0.2},
        "simulation": {"output_dt": 0.01}}


def cxx_batch_seconds(build):
    """One BM_Batch/2000/3 run (it writes the suite on first use): its real time, s."""
    done = subprocess.run([str(build / "bench" / "batch_bench"), "--benchmark_filter=BM_Batch/2000/3"],
                          capture_output=True, text=True, check=True)
    match = re.search(r"BM_Batch/2000/3\S*\s+([0-9.]+) s", done.stdout)
    if not match:
        sys.exit("no BM_Batch/2000/3 line in:\n" + done.stdout)
    return float(match.group(1))


def python_batch_seconds(slidelab, arrays):
    cases = [{"id": f"r{r}-{ky}-{engine}", "record": arrays[r], "dt": 0.01, "ky_g": ky, "engine": engine,
              "set": "simulation.output_dt=0.01", "name": f"suite/r{r}.txt"}
             for r in range(RECORDS) for ky in KY for engine in ENGINES]
    start = time.perf_counter()
    frame = slidelab.batch(cases, scenario=str(SUITE / "slope.yaml"))
    seconds = time.perf_counter() - start
    assert len(frame) == len(cases) and set(frame["status"]) == {"ok"}, frame["status"].value_counts()
    return seconds


def run_overhead_us(slidelab, calls=3000):
    scenario = slidelab.Scenario.from_dict(TINY)
    overheads = []
    for _ in range(calls):
        start = time.perf_counter()
        result = slidelab.run(scenario, ["newmark"])[0]
        overheads.append(time.perf_counter() - start - result.wall_time_s)
    engine = statistics.median(slidelab.run(scenario, ["newmark"])[0].wall_time_s for _ in range(200))
    return 1e6 * statistics.median(overheads), 1e6 * engine


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--build", default="build")
    options = parser.parse_args()
    build = pathlib.Path(options.build)
    sys.path.insert(0, str(build / "python"))
    import slidelab
    import pandas  # noqa: F401  imported once here: its 2 s first import is not the batch's cost

    cxx = [cxx_batch_seconds(build)]  # writes the suite's records, manifest and slope.yaml
    arrays = [np.fromfile(SUITE / "suite" / f"r{r}.txt", sep=" ") for r in range(RECORDS)]  # in memory, not timed
    py = []
    for _ in range(options.repetitions):
        py.append(python_batch_seconds(slidelab, arrays))
        cxx.append(cxx_batch_seconds(build))
    cxx_median, py_median = statistics.median(cxx), statistics.median(py)
    print(f"batch 2000 records x 3 yields x 3 engines ({os.cpu_count()} cores):")
    print(f"  C++ BM_Batch/2000/3 (reading included): {' '.join(f'{t:.2f}' for t in cxx)} s, median {cxx_median:.2f} s")
    print(f"  slidelab.batch from numpy arrays:        {' '.join(f'{t:.2f}' for t in py)} s, median {py_median:.2f} s")
    print(f"  ratio python / C++: {py_median / cxx_median:.3f} (target <= 1.10)")
    overhead, engine = run_overhead_us(slidelab)
    print(f"slidelab.run on a tiny scenario (newmark, 21 rows): engine {engine:.1f} us, "
          f"overhead beyond it {overhead:.1f} us a call, median of 3000 (target < 50 us)")


if __name__ == "__main__":
    main()
