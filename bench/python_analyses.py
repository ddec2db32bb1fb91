"""One analysis through the Python module (in-process, compiler/cli/analyses.h) against the same
analysis by the program run as a subprocess: `m.equilibrium()` of the quail leg and
`sinew equilibrium SPEC --json`, the kernels JIT-compiled and cached beforehand.
    PYTHONPATH=build/python python3 bench/python_analyses.py [--spec SPEC] [--runs N]
prints the first call (it loads the model's kernels from the cache, as a first m.eval does),
the median of N further calls, and the median of N runs of the program."""
import argparse
import statistics
import subprocess
import time

import sinew

ap = argparse.ArgumentParser()
ap.add_argument("--spec", default="specs/quail_leg.yaml")
ap.add_argument("--runs", type=int, default=10)
args = ap.parse_args()


def seconds(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


command = [sinew.program(), "equilibrium", args.spec, "--json"]
subprocess.run(command, capture_output=True, check=True)  # compiles the kernels into the cache
m = sinew.open_model(args.spec)
first = seconds(m.equilibrium)
inproc = statistics.median(seconds(m.equilibrium) for _ in range(args.runs))
program = statistics.median(
    seconds(lambda: subprocess.run(command, capture_output=True, check=True))
    for _ in range(args.runs))
print(f"in-process m.equilibrium(): first call {first * 1e3:.1f} ms, then {inproc * 1e6:.1f} us")
print(f"program as a subprocess:   {program * 1e3:.1f} ms  ({program / inproc:.0f}x the call)")
