"""Benchmark: one generator step from Python (tdbn.Generator.step, a fresh NumPy frame each step)
against the same step in C++ (bench/bench_generator: GaitGenerator::step on the same model, no
travel and no foot IK, one core). Prints JSON; the ratio should be at most 2.

    PYTHONPATH=build/python python3 python/bench_step.py build/bench/bench_generator [MODEL.tdbn]
"""
import json
import pathlib
import subprocess
import sys
import time

import tdbn


def python_step_microseconds(model, steps):
    g = model.generator(travel="none", foot_ik=False)
    commands = [g.command(name) for name in model.gaits[:2]]
    for s in range(200):  # warm up
        g.step(commands[s % 2])
    t0 = time.perf_counter()
    for s in range(steps):
        g.step(commands[(s // 150) % 2])
    return (time.perf_counter() - t0) / steps * 1e6


def main():
    bench = sys.argv[1]
    path = sys.argv[2] if len(sys.argv) > 2 else str(
        pathlib.Path(__file__).parents[1] / "assets" / "models" / "original.tdbn")
    native = json.loads(subprocess.run([bench, path], capture_output=True, text=True,
                                       check=True).stdout)
    steps = 50000
    py = python_step_microseconds(tdbn.load(path), steps)
    cpp = native["microseconds_per_step"]
    print(json.dumps({
        "benchmark": "python_generator_step",
        "model": path,
        "steps": steps,
        "python_microseconds_per_step": round(py, 3),
        "cpp_microseconds_per_step": cpp,
        "ratio": round(py / cpp, 3),
        "threads": 1,
    }, indent=2))


if __name__ == "__main__":
    main()
