#!/usr/bin/env python3
"""Instructions per haptic tick of two bench_teleop binaries, counted by callgrind.

Wall-clock ratios on a shared machine move by several per cent from run to run; the instruction count of a
tick does not (every steady-state tick of these benchmarks executes the same instructions). This runs each
binary twice under valgrind --tool=callgrind with a different --benchmark_min_time, collecting only inside
the benchmark function and outside its Session setup, and divides the difference of the instructions spent
in HapticLoop::step by the difference of its calls, which removes the warm-up ticks of
BM_HapticTickLoopOnly. Needs valgrind; takes about a minute per binary.

    benchmarks/teleop/tick_instructions.py OLD_BINARY NEW_BINARY
"""
import os
import re
import subprocess
import sys
import tempfile

BENCHMARKS = [("BM_HapticTick", "BM_HapticTick/"), ("BM_HapticTickLoopOnly", "BM_HapticTickLoopOnly")]
MIN_TIMES = ("0.02", "0.12")
STEP = "robossis::HapticLoop::step(double)"


def step_cost(profile):
    """(instructions inclusive, calls) of every collected call to HapticLoop::step in a callgrind file."""
    names = {}
    cost = calls = 0
    target = None
    pending = None
    with open(profile) as f:
        for line in f:
            if line.startswith("cfn="):
                m = re.match(r"cfn=\((\d+)\)(?: (.*))?", line.rstrip("\n"))
                if m.group(2):
                    names[m.group(1)] = m.group(2)
                target = names.get(m.group(1))
            elif line.startswith("fn="):
                m = re.match(r"fn=\((\d+)\)(?: (.*))?", line.rstrip("\n"))
                if m and m.group(2):
                    names[m.group(1)] = m.group(2)
            elif line.startswith("calls="):
                pending = int(line[6:].split()[0])
            elif pending is not None and (line[:1].isdigit() or line[:1] in "+-*"):
                if target == STEP:
                    cost += int(line.split()[1])
                    calls += pending
                pending = None
    return cost, calls


def per_tick(binary, function, regex, workdir):
    samples = []
    for min_time in MIN_TIMES:
        out = os.path.join(workdir, f"callgrind.{function}.{min_time}")
        subprocess.run(["valgrind", "--tool=callgrind", "--collect-atstart=no",
                        f"--toggle-collect=(anonymous namespace)::{function}(benchmark::State&)",
                        "--toggle-collect=(anonymous namespace)::Session::Session()", f"--callgrind-out-file={out}",
                        binary, f"--benchmark_filter={regex}", f"--benchmark_min_time={min_time}"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        samples.append(step_cost(out))
    (c1, n1), (c2, n2) = samples
    return (c2 - c1) / (n2 - n1)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    old, new = sys.argv[1:]
    with tempfile.TemporaryDirectory() as workdir:
        for function, regex in BENCHMARKS:
            a = per_tick(old, function, regex, workdir)
            b = per_tick(new, function, regex, workdir)
            print(f"{function:24s} old {a:9.1f}  new {b:9.1f}  instructions per tick, new/old {b / a:.4f}")


if __name__ == "__main__":
    main()
