#!/usr/bin/python3
"""Python-side cost of the robossis bindings: per-call overhead of sat_contact and RobossisModel.ik, and batch
throughput of sat_contact_batch (target >= 5 M pairs/s) and ik_batch (target >= 1 M poses/s) on 1e5 items.

Run: PYTHONPATH=<build>/python /usr/bin/python3 benchmarks/python_bench.py [--n 100000] [--repeat 7]
Prints the best of `repeat` runs (the machine is shared; the minimum is the least disturbed sample).
"""
import argparse
import time

import numpy as np

import robossis as rb


def best_time(fn, repeat):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--calls", type=int, default=20_000)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    rng = np.random.default_rng(7)
    n = args.n

    def rotations(m, scale):
        return np.stack([rb.so3_exp(w) for w in rng.normal(scale=scale, size=(m, 3))])

    # Per-call overhead (numpy conversion + validation + result object), single items.
    a = rb.Obb([0, 0, 0], np.eye(3), [0.014, 0.014, 0.1])
    b = rb.Obb([0.004, 0, 0.198], rb.so3_exp([0.01, 0.02, 0.03]), [0.014, 0.014, 0.1])
    calls = args.calls
    t = best_time(lambda: [rb.sat_contact(a, b) for _ in range(calls)], args.repeat)
    print(f"sat_contact(a, b)           {1e9 * t / calls:9.0f} ns/call")
    robot = rb.load_robossis()
    P = robot.home_position + np.array([0.01, 0.0, 0.01])
    R = rb.so3_exp([0.02, 0.01, 0.05])
    t = best_time(lambda: [robot.ik(P, R) for _ in range(calls)], args.repeat)
    print(f"model.ik(position, rotation) {1e9 * t / calls:8.0f} ns/call")

    # Batch throughput on n items.
    ac = rng.uniform(-0.02, 0.02, size=(n, 3))
    bc = ac + rng.uniform(-0.05, 0.05, size=(n, 3))
    ar, br = rotations(n, 1.0), rotations(n, 1.0)
    ae, be = rng.uniform(0.005, 0.03, size=(n, 3)), rng.uniform(0.005, 0.03, size=(n, 3))
    t = best_time(lambda: rb.sat_contact_batch(ac, ar, ae, bc, br, be), args.repeat)
    rate = n / t
    print(f"sat_contact_batch (N={n})  {rate / 1e6:8.2f} M pairs/s ({1e9 * t / n:.1f} ns/pair)   target >= 5 M pairs/s: "
          f"{'met' if rate >= 5e6 else 'NOT met'}")
    positions = robot.home_position + rng.uniform(-0.03, 0.03, size=(n, 3))
    rots = rotations(n, 0.1)
    t = best_time(lambda: robot.ik_batch(positions, rots), args.repeat)
    rate = n / t
    print(f"ik_batch (N={n})           {rate / 1e6:8.2f} M poses/s ({1e9 * t / n:.1f} ns/pose)   target >= 1 M poses/s: "
          f"{'met' if rate >= 1e6 else 'NOT met'}")


if __name__ == "__main__":
    main()
