#!/usr/bin/python3
"""A gain sweep from Python: ROC's roll gain k_CF (Eq. 5-6) over a few
values, a few seeds each, the ball's distance plotted against it.

    PYTHONPATH=build/python /usr/bin/python3 examples/gain_sweep.py [--out gain_sweep.png] [--seeds 3]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import scarab  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="gain_sweep.png")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--first-seed", type=int, default=1001)
    parser.add_argument("--seconds", type=float, default=4.0)
    args = parser.parse_args()
    gains = [0.0, 0.05, 0.1, 0.2]
    distances = []
    for gain in gains:
        s = scarab.Scenario()
        s["trial.time_limit_s"] = args.seconds
        s["controller.roc.k_cf_rad_per_deg"] = gain
        runs = [scarab.run(s, seed=args.first_seed + k).record["ball_distance_m"] for k in range(args.seeds)]
        distances.append(runs)
        print(f"k_CF {gain:g} rad/deg: ball distance " + " ".join(f"{d:.2f}" for d in runs) + " m")
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for gain, runs in zip(gains, distances):
        ax.plot([gain] * len(runs), runs, "o", color="#d33b2c")
    ax.plot(gains, [sum(r) / len(r) for r in distances], "-", color="#333333", label="mean")
    ax.set_xlabel("k_CF, rad per degree of roll")
    ax.set_ylabel("ball distance, m")
    ax.set_title(f"ROC's roll gain, seeds {args.first_seed}-{args.first_seed + args.seeds - 1}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
