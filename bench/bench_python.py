#!/usr/bin/python3
"""Python against the command line, in one run (medians of 3, interleaved):
a whole walking trial through `scarab.run` and through `scarab run` as a
process (which also starts, compiles the model and writes its files), and
the environment's step rate against run()'s (which also builds and
settles the trial; the Env's timing leaves reset() out).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py
"""
import statistics
import subprocess
import tempfile
import time

import numpy as np

import scarab

SCARAB = "build/bin/scarab"


def env_seconds(scenario, kind):
    env = scarab.Env(scenario, action=kind)
    env.reset(seed=1001)
    action = np.zeros(env.action_size)
    start = time.perf_counter()
    while True:
        _, _, terminated, truncated, _ = env.step(None if kind == "none" else action)
        if terminated or truncated:
            return time.perf_counter() - start


def main():
    walking = scarab.Scenario(task="walking")
    short = scarab.Scenario(task="walking")
    short["trial.time_limit_s"] = 10.0
    times = {"cli": [], "python": [], "run": [], "none": [], "offsets": []}
    for _ in range(3):
        with tempfile.TemporaryDirectory() as out:
            start = time.perf_counter()
            subprocess.run([SCARAB, "run", "--task", "walking", "--seed", "1001", "--out", out], check=True,
                           capture_output=True)
            times["cli"].append(time.perf_counter() - start)
        start = time.perf_counter()
        trial = scarab.run(walking, seed=1001)
        times["python"].append(time.perf_counter() - start)
        start = time.perf_counter()
        steps = len(scarab.run(short, seed=1001).series("time_s"))
        times["run"].append(time.perf_counter() - start)
        for kind in ("none", "offsets"):
            times[kind].append(env_seconds(short, kind))
    m = {k: statistics.median(v) for k, v in times.items()}
    print(f"whole trial ({trial.record['duration_s']:.1f} s simulated): scarab run {m['cli']:.3f} s, "
          f"scarab.run {m['python']:.3f} s: Python's speed / the command line's = {m['cli'] / m['python']:.2f}")
    print(f"{steps} control steps at 60 Hz (2 ms physics sub-steps): run() {steps / m['run']:.0f} steps/s; "
          f"Env none {steps / m['none']:.0f} steps/s ({m['run'] / m['none']:.2f} of run()'s rate); "
          f"Env offsets {steps / m['offsets']:.0f} steps/s ({m['run'] / m['offsets']:.2f})")


if __name__ == "__main__":
    main()
