#!/usr/bin/python3
"""Calibration of what no source gives (issue "The lab's ALPHA").

The robot is its makers' 1:1 model and its controller their real-robot
code; what no public source gives, and so may be calibrated, is named here
with its range and nothing else:
  robot.missing_mass.pos_m   where the 1.54 kg the lab's model lacks sits
                             (x forward, z up, in the rear body's frame; y 0
                             by symmetry)
  trial.initial_pitch_deg    how far head down the robot is put against the
                             ball before it settles (the placement)
  world.feet.tarsus_stiffness_nm_per_rad   the fin-ray tarsus' hinge
  world.ball_params.contact_timeconst_s    the soft ball's softness
  world.friction.rubber.pvc_ball           rubber feet on the PVC ball
  world.friction.fin_ray.laminate          the fin-ray tarsi on the floor
  world.friction.pvc_ball.rolling_laminate the soft ball's rolling resistance
Only on the default condition (soft ball, flat floor, FL legs, LCPG+ROC) and
only on development seeds (1-500); every other condition is a prediction.

Objective, written down before the search: over the seeds, (1) the number
of trials that roll the ball 3 m; (2) among equals, the mean speed of the
successes closest to 15 cm/s (the middle of the paper's band); (3) among
candidates with no success, the mean distance the ball had rolled 2 s
before the failure (while the robot was still with it).
Random search from a fixed seed (the search replays), uniform over the
ranges, or around a centre (--centre FILE: one line of --set arguments)
with a normal spread of --spread times each range.

Usage: scripts/calibrate.py SCARAB CANDIDATES SEEDS [--jobs J] [--search-seed S]
                            [--centre FILE] [--spread F] [--time-limit S]
Prints one line per candidate, then the best as --set arguments.
"""
import argparse
import csv
import json
import os
import random
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scarab_report import records  # noqa: E402  (the record's keys, named once)

# Ranges: the missing mass anywhere over the body (x from the hind hips
# to the thorax, z from the hips' plane to the top plates); the placement's
# head-down pitch over the angles at which the rolling pose rests against
# the ball; the tarsus hinge from floppy to stiff; the soft ball from a
# tight (T = 0.03 s, 1 mm sag) to a slack fitness ball (0.15 s, 20 mm);
# frictions over the handbook ranges of the material pairs; the ball's
# rolling resistance from a hard ball's to a slack soft one's.
RANGES = {
    "robot.missing_mass.pos_m.x": (-0.24, 0.26),
    "robot.missing_mass.pos_m.z": (0.28, 0.44),
    "trial.initial_pitch_deg": (44.0, 58.0),
    "world.feet.tarsus_stiffness_nm_per_rad": (0.5, 12.0),
    "world.ball_params.contact_timeconst_s": (0.03, 0.15),
    "world.friction.rubber.pvc_ball": (0.5, 1.2),
    "world.friction.fin_ray.laminate": (0.7, 1.3),
    "world.friction.pvc_ball.rolling_laminate": (0.005, 0.06),
}
TARGET_SPEED_MPS = 0.15
FALL_MARGIN_S = 2.0
# A candidate goes on to the later seeds only if its first trial rolled this far.
PROMISING_M = 0.5


def set_arguments(setting):
    """The --set arguments of a candidate (the missing mass as one vector)."""
    args = []
    for key, value in setting.items():
        if key.startswith("robot.missing_mass.pos_m."):
            continue
        args.append(f"{key}={value:.5g}")
    x, z = setting["robot.missing_mass.pos_m.x"], setting["robot.missing_mass.pos_m.z"]
    args.append(f"robot.missing_mass.pos_m=[{x:.4f}, 0, {z:.4f}]")
    return args


def trial(binary, setting, seed, time_limit_s):
    with tempfile.TemporaryDirectory() as out:
        args = [binary, "run", "--seed", str(seed), "--out", out, "--set", f"trial.time_limit_s={time_limit_s}"]
        for a in set_arguments(setting):
            args += ["--set", a]
        subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            with open(f"{out}/result.json") as f:
                result = json.load(f)
            with open(f"{out}/timeseries.csv") as f:
                rows = list(csv.DictReader(f))
        except (OSError, ValueError):
            return {"success": False, "speed": 0.0, "credited_m": 0.0, "failure": "error"}
    records.check_schema(result, f"{out}/result.json")
    success = records.get(result, "success")
    credited = 0.0
    if rows:
        until = float(rows[-1]["time_s"]) - (0.0 if success else FALL_MARGIN_S)
        for row in rows:
            if float(row["time_s"]) <= until:
                credited = float(row["ball_distance_m"])
    return {"success": success, "speed": records.get(result, "mean_speed_mps"), "credited_m": credited,
            "failure": records.get(result, "failure")}


def score(results):
    wins = [r for r in results if r["success"]]
    if wins:
        speed = sum(r["speed"] for r in wins) / len(wins)
        return (len(wins), -abs(speed - TARGET_SPEED_MPS), 0.0)
    return (0, -1.0, sum(r["credited_m"] for r in results) / len(results))


def evaluate(binary, setting, seeds, time_limit_s):
    first = trial(binary, setting, seeds[0], time_limit_s)
    results = [first]
    if first["success"] or first["credited_m"] >= PROMISING_M:
        results += [trial(binary, setting, s, time_limit_s) for s in seeds[1:]]
    return results


MASS_KEY = "robot.missing_mass.pos_m"
BEST_PREFIX = "best:"


def centre_item(key, value):
    """One --set argument of a centre as {range key: value}; ValueError if it is not one of RANGES'."""
    if key == MASS_KEY:
        x, y, z = (float(v) for v in value.strip("[]").split(","))  # three numbers, y unused (0 by symmetry)
        return {f"{MASS_KEY}.x": x, f"{MASS_KEY}.z": z}
    if key not in RANGES:
        allowed = ", ".join([MASS_KEY] + [k for k in RANGES if not k.startswith(MASS_KEY)])
        raise ValueError(f"{key}: not a calibrated key (allowed: {allowed})")
    return {key: float(value)}


def read_centre(path):
    """The centre of a search: one line of --set arguments, as the "best:" line prints them (with or
    without that prefix). ValueError naming the file for anything else."""
    with open(path) as f:
        text = f.read().strip()
    if text.startswith(BEST_PREFIX):
        text = text[len(BEST_PREFIX):]
    text = re.sub(r"\[([^\]]*)\]", lambda m: "[" + m.group(1).replace(" ", "") + "]", text)
    centre = {}
    for argument in text.split():
        key, equals, value = argument.partition("=")
        try:
            if not equals:
                raise ValueError("expected KEY=VALUE")
            centre.update(centre_item(key, value))
        except ValueError as error:
            raise ValueError(f"--centre {path}: {argument}: {error}") from None
    if not centre:
        raise ValueError(f"--centre {path}: no KEY=VALUE to draw around")
    return centre


def candidates(args, rng):
    centre = read_centre(args.centre) if args.centre else None
    out = []
    for _ in range(args.candidates):
        c = {}
        for key, (lo, hi) in RANGES.items():
            if centre and key in centre:
                v = rng.gauss(centre[key], args.spread * (hi - lo))
            else:
                v = rng.uniform(lo, hi)
            c[key] = min(hi, max(lo, v))
        out.append(c)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("binary")
    p.add_argument("candidates", type=int)
    p.add_argument("seeds")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--search-seed", type=int, default=20261217)
    p.add_argument("--centre")
    p.add_argument("--spread", type=float, default=0.1)
    p.add_argument("--time-limit", type=float, default=40.0)
    args = p.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    if any(s < 1 or s > 500 for s in seeds):
        sys.exit("calibrate.py: development seeds are 1-500")
    rng = random.Random(args.search_seed)
    try:
        cands = candidates(args, rng)
    except (OSError, ValueError) as error:
        print(f"calibrate.py: {error}", file=sys.stderr)
        sys.exit(2)
    best = None
    with ThreadPoolExecutor(args.jobs) as pool:
        for k, (c, results) in enumerate(zip(cands, pool.map(lambda c: evaluate(args.binary, c, seeds, args.time_limit), cands))):
            s = score(results)
            fails = ",".join(r["failure"][:12] for r in results if not r["success"])
            print(f"{k:4d} wins {s[0]}/{len(results)} score {s[1]:.3f} {s[2]:.2f}m  [{fails}]  {' '.join(set_arguments(c))}",
                  flush=True)
            if best is None or s > best[0]:
                best = (s, c)
    print("best:", " ".join(set_arguments(best[1])))


if __name__ == "__main__":
    main()
