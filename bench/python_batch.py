"""Batched evaluation through the Python module against a Python loop calling it per state:
M(q) of the quail leg (4 coordinates) at N random states.
    PYTHONPATH=build/python python3 bench/python_batch.py [N] [--threads T]
prints the time of each and their ratio (the median of 5 runs of each)."""
import argparse
import statistics
import time

import numpy as np

import sinew

ap = argparse.ArgumentParser()
ap.add_argument("n", type=int, nargs="?", default=100000)
ap.add_argument("--threads", type=int, default=0, help="0: one per hardware thread")
ap.add_argument("--spec", default="specs/quail_leg.yaml")
args = ap.parse_args()

m = sinew.open_model(args.spec)
Q = np.random.default_rng(1).uniform(-0.5, 0.5, size=(args.n, m.nq))


def batched():
    return m.eval("mass_matrix", Q, threads=args.threads)


def loop():
    return np.stack([m.eval("mass_matrix", q) for q in Q])


assert np.array_equal(batched(), loop())
t_batch, t_loop = [], []
for _ in range(5):
    t0 = time.perf_counter(); batched(); t_batch.append(time.perf_counter() - t0)
    t0 = time.perf_counter(); loop(); t_loop.append(time.perf_counter() - t0)
b, l = statistics.median(t_batch), statistics.median(t_loop)
print(f"{m.name}: mass_matrix at {args.n} states ({m.backend})")
print(f"  batched, one call (threads={args.threads or 'all'}): {b * 1e3:.2f} ms "
      f"({b / args.n * 1e9:.0f} ns per state)")
print(f"  Python loop, one call per state:  {l * 1e3:.1f} ms ({l / args.n * 1e9:.0f} ns per state)")
print(f"  loop / batched = {l / b:.0f}x")
