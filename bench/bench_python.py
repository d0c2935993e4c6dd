#!/usr/bin/python3
"""Python against the command line, like for like, in one run (medians of
5, interleaved):
  - a whole walking trial as a process that writes result.json,
    config.yaml and timeseries.csv: `scarab run --out DIR` against
    `python3 -c "scarab.run(...).save(DIR)"` (each starts, imports or
    links, compiles the model, runs and writes);
  - the same in one process: scarab.run() + save() against the process
    `scarab run` (what a notebook sees);
  - the environment: reset() and every step() to the end against run() of
    the same trial (both build, settle and step the same C++ loop).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--repeats 5]
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

import scarab

SCARAB = "build/bin/scarab"
PYTHON_TRIAL = "import sys, scarab; scarab.run(scarab.Scenario(task='walking'), seed=1001).save(sys.argv[1])"


def seconds(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def env_to_the_end(scenario, kind):
    env = scarab.Env(scenario, action=kind)
    env.reset(seed=1001)
    action = None if kind == "none" else np.zeros(env.action_size)
    steps = 0
    while True:
        _, _, terminated, truncated, _ = env.step(action)
        steps += 1
        if terminated or truncated:
            return steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    walking = scarab.Scenario(task="walking")
    short = scarab.Scenario(task="walking")
    short.trial.time_limit_s = 10.0
    env = dict(os.environ)
    times = {k: [] for k in ("cli", "python_process", "python", "run", "none", "offsets")}
    for _ in range(args.repeats):
        with tempfile.TemporaryDirectory() as out:
            times["cli"].append(seconds(lambda: subprocess.run(
                [SCARAB, "run", "--task", "walking", "--seed", "1001", "--out", out], check=True, capture_output=True)))
            times["python_process"].append(seconds(lambda: subprocess.run(
                ["/usr/bin/python3", "-c", PYTHON_TRIAL, out], check=True, capture_output=True, env=env)))
            times["python"].append(seconds(lambda: scarab.run(walking, seed=1001).save(out)))
        times["run"].append(seconds(lambda: scarab.run(short, seed=1001)))
        for kind in ("none", "offsets"):
            times[kind].append(seconds(lambda: env_to_the_end(short, kind)))
    m = {k: statistics.median(v) for k, v in times.items()}
    steps = env_to_the_end(short, "none")
    trial = scarab.run(walking, seed=1001)
    print(f"whole trial ({trial.record['duration_s']:.1f} s simulated, its three files written), "
          f"medians of {args.repeats}:")
    print(f"  as processes: scarab run {m['cli']:.3f} s, python3 + scarab.run {m['python_process']:.3f} s: "
          f"Python's speed / the command line's = {m['cli'] / m['python_process']:.2f}")
    print(f"  in one process: scarab.run + save {m['python']:.3f} s: {m['cli'] / m['python']:.2f} of the command's")
    print(f"environment, {steps} control steps at 60 Hz (2 ms physics sub-steps), reset and steps: "
          f"none {steps / m['none']:.0f} steps/s ({m['run'] / m['none']:.2f} of run()'s rate, "
          f"{steps / m['run']:.0f} steps/s), offsets {steps / m['offsets']:.0f} steps/s "
          f"({m['run'] / m['offsets']:.2f})")


if __name__ == "__main__":
    main()
