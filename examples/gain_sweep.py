#!/usr/bin/python3
"""A gain sweep from Python: ROC's roll gain k_CF (Eq. 5-6) over a few
values, a few seeds each, run by scarab.sweep on threads into a directory
(run it again and it resumes: finished trials are not run twice), the
ball's distance plotted against the gain from the records' columns.

    PYTHONPATH=build/python /usr/bin/python3 examples/gain_sweep.py [--out gain_sweep] [--seeds 3] [--jobs 2]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import scarab  # noqa: E402

GAINS_RAD_PER_DEG = [0.0, 0.05, 0.1, 0.2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="gain_sweep", help="the sweep's directory (the plot goes in it)")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--first-seed", type=int, default=1001)
    parser.add_argument("--seconds", type=float, default=4.0)
    parser.add_argument("--jobs", type=int, default=0, help="threads (0: every core)")
    args = parser.parse_args()
    scenarios = []
    for gain in GAINS_RAD_PER_DEG:
        s = scarab.Scenario()
        s.trial.time_limit_s = args.seconds
        s.controller.roc.k_cf_rad_per_deg = gain
        scenarios.append(s)
    experiment = scarab.Experiment.of(scenarios, names=[f"k_CF={g:g}" for g in GAINS_RAD_PER_DEG],
                                      trials=args.seeds, first_seed=args.first_seed, name="gain_sweep")
    result = scarab.sweep(experiment, out=args.out, jobs=args.jobs)
    print(f"{result.ran} trials ran, {result.skipped} were already in {args.out}")
    table = result.table
    distances = []
    for name, gain in zip(experiment.conditions, GAINS_RAD_PER_DEG):
        runs = table["ball_distance_m"][table["condition_name"] == name]
        distances.append(runs)
        print(f"k_CF {gain:g} rad/deg: ball distance " + " ".join(f"{d:.2f}" for d in runs) + " m")
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for gain, runs in zip(GAINS_RAD_PER_DEG, distances):
        ax.plot([gain] * len(runs), runs, "o", color="#d33b2c")
    ax.plot(GAINS_RAD_PER_DEG, [np.mean(r) for r in distances], "-", color="#333333", label="mean")
    ax.set_xlabel("k_CF, rad per degree of roll")
    ax.set_ylabel("ball distance, m")
    ax.set_title(f"ROC's roll gain, seeds {args.first_seed}-{args.first_seed + args.seeds - 1}")
    ax.legend()
    fig.tight_layout()
    plot = os.path.join(args.out, "gain_sweep.png")
    fig.savefig(plot, dpi=110)
    print(f"wrote {plot}")


if __name__ == "__main__":
    main()
