#!/usr/bin/python3
"""scripts/calibrate.py's search with every candidate on every seed, the
trials run through scarab.sweep (threads, resumable in --out) instead of
one `scarab run` each: what may be calibrated, its ranges and the
candidates' draws are calibrate.py's (RANGES, candidates(), the same
search seed gives the same candidates), on the default condition only.

    PYTHONPATH=build/python /usr/bin/python3 scripts/calibrate_sweep.py \
        CANDIDATES --seeds A-B --out DIR [--search-seed S] [--centre FILE] \
        [--spread F] [--time-limit S] [--jobs J]

The objective is calibrate.py's over the seeds, (1) the successes, (2)
among equals the successes' mean speed closest to 15 cm/s, with one
change: (3) among candidates with none, the mean ball distance at the end
(calibrate.py credits the distance 2 s before the failure, which needs the
time series that a sweep does not keep). Each trial runs to the
scenario's time limit (60 s) unless --time-limit says otherwise
(calibrate.py's default is 40 s). Prints the 15 best candidates, how many
candidates had each number of successes, and the best as --set arguments
(the "best:" line, which --centre reads). Development seeds only (1-500).
"""
import argparse
import collections
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import calibrate  # noqa: E402  (the ranges, draws and target, named once)
from one_line_parser import OneLineParser, seed_range  # noqa: E402

import scarab  # noqa: E402

DEVELOPMENT_SEEDS = range(1, 501)
SHOWN = 15


def development_seeds(text):
    """--seeds A-B within the development seeds."""
    seeds = seed_range(text)
    if seeds[0] < DEVELOPMENT_SEEDS[0] or seeds[-1] > DEVELOPMENT_SEEDS[-1]:
        raise argparse.ArgumentTypeError(f"{text}: development seeds only, within 1-500")
    return seeds


def parse(argv=None):
    p = OneLineParser("calibrate_sweep", description=__doc__.split("\n\n")[0])
    p.add_argument("candidates", type=int)
    p.add_argument("--seeds", type=development_seeds, required=True, help="development seeds A-B (within 1-500)")
    p.add_argument("--out", required=True, help="the sweep's directory (resumable)")
    p.add_argument("--search-seed", type=int, default=20261218)
    p.add_argument("--centre", help="a file: one line of --set arguments (a 'best:' line) to draw around")
    p.add_argument("--spread", type=float, default=0.1, help="with --centre: the normal spread, times each range")
    p.add_argument("--time-limit", type=float, help="trial.time_limit_s, s (default: the scenario's)")
    p.add_argument("--jobs", type=int, default=0, help="threads (0: every core)")
    args = p.parse_args(argv)
    if args.candidates < 1:
        p.error(f"candidates {args.candidates}: at least 1")
    if args.spread <= 0:
        p.error(f"--spread {args.spread}: above 0")
    return args


def scenario_of(setting, time_limit_s):
    s = scarab.Scenario()
    for argument in calibrate.set_arguments(setting):
        key, value = argument.split("=", 1)
        s.set(key, value)
    if time_limit_s is not None:
        s.set("trial.time_limit_s", repr(time_limit_s))
    return s


def score(records):
    """calibrate.py's objective over the seeds, its third term the ball's distance at the end."""
    if not records:
        raise ValueError("a candidate has no trial of these seeds in --out")
    wins = [r for r in records if r["success"]]
    if wins:
        speed = sum(r["mean_speed_mps"] for r in wins) / len(wins)
        return (len(wins), -abs(speed - calibrate.TARGET_SPEED_MPS), 0.0)
    return (0, -1.0, sum(r["ball_distance_m"] for r in records) / len(records))


def search(args):
    """(score, index, setting) of every candidate, best first."""
    settings = calibrate.candidates(args, random.Random(args.search_seed))
    names = [f"c{k:04d}" for k in range(len(settings))]
    experiment = scarab.Experiment.of([scenario_of(c, args.time_limit) for c in settings], names=names,
                                      trials=len(args.seeds), first_seed=args.seeds[0], name="calibrate_sweep")
    os.makedirs(args.out, exist_ok=True)  # an unusable --out is an OSError here, before anything runs
    done = scarab.sweep(experiment, out=args.out, jobs=args.jobs)
    by_name = collections.defaultdict(list)
    for record in done.records:
        if record["seed"] in args.seeds:
            by_name[record["condition_name"]].append(record)
    ranked = [(score(by_name[name]), k, c) for k, (name, c) in enumerate(zip(names, settings))]
    return sorted(ranked, key=lambda t: (t[0], -t[1]), reverse=True)


def main(argv=None):
    args = parse(argv)
    try:
        ranked = search(args)
    except (ValueError, OSError) as error:  # scarab.ConfigError is a ValueError; an unusable --out an OSError
        print(f"calibrate_sweep: {error}", file=sys.stderr)
        return 2
    trials = len(args.seeds)
    for (wins, speed, distance), k, c in ranked[:SHOWN]:
        print(f"{k:4d} wins {wins}/{trials} score {speed:.3f} {distance:.2f}m  {' '.join(calibrate.set_arguments(c))}")
    counts = collections.Counter(wins for (wins, _, _), _, _ in ranked)
    print("candidates by successes:", ", ".join(f"{wins}: {n}" for wins, n in sorted(counts.items())))
    print("best:", " ".join(calibrate.set_arguments(ranked[0][2])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
