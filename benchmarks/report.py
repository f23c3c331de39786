#!/usr/bin/python3
"""Print benchmark targets as ratios from Google Benchmark JSON files written in one run.

Usage: report.py RESULT.json [RESULT.json ...]
Targets are written as (numerator, denominator, bound, kind): kind "ratio>=" means
numerator/denominator >= bound; "<=ns" means the named benchmark's time <= bound nanoseconds.
With repetitions, the median aggregate is used.
"""
import json
import sys

TARGETS = [
    ("BM_FclCollideBox", "BM_SatContact", 20.0, "ratio>="),
    ("BM_FclObbOverlap", "BM_SatOverlap", 1.0, "ratio>="),
    ("BM_FclCollideBox", "BM_BoneModelForce", 1.0, "ratio>="),
    ("BM_RobossisIK", None, 200.0, "<=ns"),
    ("BM_RobossisFKWarm", None, 1000.0, "<=ns"),
    ("BM_DeltaFK", None, 150.0, "<=ns"),
    ("BM_DeltaIK", None, 150.0, "<=ns"),
    ("BM_DeltaJacobian", None, 150.0, "<=ns"),
    ("BM_WristFK", None, 150.0, "<=ns"),
]

# Not targets: ratios worth seeing next to them. Batch benchmarks run many pairs per iteration, so they
# are compared per item (1 / items_per_second).
INFO = [
    ("BM_FclCollideBox", "BM_SatContactBatch/0", "SAT batch, depth + normal, per pair"),
    ("BM_FclCollideBox", "BM_SatContactBatch/1", "SAT batch, with contact point, per pair"),
]

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def load(paths):
    """(time per iteration [ns], time per item [ns]) by benchmark name; the median aggregate is preferred
    when repetitions were run."""
    times, per_item = {}, {}
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        for b in data.get("benchmarks", []):
            name = b.get("run_name", b["name"])
            aggregate = b.get("run_type") == "aggregate"
            if aggregate and b.get("aggregate_name") != "median":
                continue
            if aggregate or name not in times:
                times[name] = b["real_time"] * UNIT_NS[b.get("time_unit", "ns")]
                if "items_per_second" in b:
                    per_item[name] = 1e9 / b["items_per_second"]
    return times, per_item


def main(paths):
    times, per_item = load(paths)
    for name in sorted(times):
        print(f"  {name:32s} {times[name]:12.1f} ns")
    print("targets (measured in this run):")
    failed = 0
    for num, den, bound, kind in TARGETS:
        if num not in times or (den and den not in times):
            continue
        if kind == "ratio>=":
            value = times[num] / times[den]
            ok = value >= bound
            print(f"  {'PASS' if ok else 'MISS'}  {num} / {den} = {value:.2f} (target >= {bound:g})")
        else:
            value = times[num]
            ok = value <= bound
            print(f"  {'PASS' if ok else 'MISS'}  {num} = {value:.1f} ns (target <= {bound:g} ns)")
        failed += not ok
    for num, den, what in INFO:
        if num in times and den in per_item:
            print(f"  info  {num} / {den} per item = {times[num] / per_item[den]:.2f} ({what}: {per_item[den]:.1f} ns)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
