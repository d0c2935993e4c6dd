#!/usr/bin/python3
"""What happens in the trials of one condition that end `fell_sideways`,
beside its other trials: each one rerun through the Python package (the
same trial, bit for bit, as `scarab run --seed N` and `scarab paper`),
measured from its time series.

    PYTHONPATH=build/python /usr/bin/python3 scripts/sideways_falls.py \
        --ball rigid --legs FL+SM --terrain flat --controller lcpg+roc \
        --seeds 1001-1020 [--robot FILE] [--set KEY=VALUE ...] [--swap-start]

Per trial it prints:
- how it ended: for a sideways fall "tipped" (the end roll beyond
  trial.sideways_roll_deg, the first rule of classify_failure,
  src/trial/failure.cpp) or "ball aside" (the ball left the robot
  sideways with the roll within it), else its failure;
- for a tip, its low side (roll > 0: the right side down), and when the
  trial ended, from the gait's start;
- the roll's peak-to-peak swing over the gait's first second;
- the share of the robot's weight the front legs carry on the ground, and
  the middle and hind legs' load on the ball (means over the trial);
- on the side the robot leans to at the end: how much of the last 0.3 s
  that side's front CF goal sits at its upper limit (ROC's stretch of that
  leg, Eq. 5-6, used up), and the share of control steps with the middle
  and hind legs held (the roll inhibition); for a trial that ends level
  that side is arbitrary;
- how far the body and the ball moved across the rolling direction (the
  direction from the body to the ball at the gait's start, as failure.cpp
  measures it; positive to the robot's right);
- the height (world z) of the other front foot's centre at the end.

--swap-start swaps every leg's phase group (0 <-> 1), so the other tripod
starts first: a diagnostic of which side the robot falls to, not a
condition of the paper.
The figures and their reading: docs/results/figure2-fresh-seeds.md.
"""
import math
import sys

import numpy as np

import scarab
from one_line_parser import OneLineParser, seed_range
from scenario_args import add_condition_arguments, add_scenario_arguments, condition_scenario, refuse

STRETCH_TAIL_S = 0.3  # s: the end of the trial over which the stretch's saturation is measured
FIRST_GAIT_S = 1.0  # s: the start of the gait over which the roll's swing is measured
AT_LIMIT_RAD = 1e-3  # rad: a goal this close to the limit counts as at the limit


def scenario_of(args):
    s = condition_scenario(args)
    if args.swap_start:
        for leg in s.leg_specs:
            group = getattr(s.robot.legs, leg["name"])
            group.phase_group = 1 - group.phase_group
    return s


def front_legs(record):
    return {leg["side"]: leg["name"] for leg in record["legs"] if leg["role"] == "front"}


def across_travel(series):
    """Body and ball travel across the rolling direction (m): the direction
    from the body to the ball at the gait's start, as failure.cpp takes it."""
    dx = series("ball_x")[0] - series("body_x")[0]
    dy = series("ball_y")[0] - series("body_y")[0]
    length = math.hypot(dx, dy)
    # failure.cpp's direction where the two coincide: the robot faces +x and rolls towards -x.
    ux, uy = (dx / length, dy / length) if length > 0 else (-1.0, 0.0)
    nx, ny = -uy, ux

    def travel(prefix):
        return float((series(prefix + "_x")[-1] - series(prefix + "_x")[0]) * nx
                     + (series(prefix + "_y")[-1] - series(prefix + "_y")[0]) * ny)

    return travel("body"), travel("ball")


def how_it_ended(record, scenario):
    """A sideways fall's kind by the classifier's first rule (failure.cpp:
    the end roll beyond trial.sideways_roll_deg; the record's failure_detail
    states the rule that fired, and the test checks the two agree)."""
    if record["failure"] != "fell_sideways":
        return record["failure"] or "success"
    tipped = abs(record["failure_signals"]["end_roll_deg"]) > scenario.trial.sideways_roll_deg
    return "tipped" if tipped else "ball aside"


def measure(trial, scenario):
    """The figures of one trial (a dict); "how" is its failure where that is not sideways."""
    record = trial.record
    series = trial.series
    signals = record["failure_signals"]
    time_s = series("time_s")
    roll = series("roll_deg")
    leaning = "right" if signals["end_roll_deg"] > 0 else "left"
    fronts = front_legs(record)
    low_front = fronts[leaning]
    high_front = fronts["left" if leaning == "right" else "right"]
    how = how_it_ended(record, scenario)
    first = time_s < time_s[0] + FIRST_GAIT_S
    tail = time_s > time_s[-1] - STRETCH_TAIL_S
    stretch_limit = getattr(scenario.robot.joints, low_front).CF.max_rad
    weight_n = record["robot_mass_kg"] * scenario.world.gravity_mps2
    front_ground = sum(series(f"ground_load_n.{name}") for name in fronts.values())
    on_ball = [leg["name"] for leg in record["legs"] if leg["role"] != "front"]
    body_across, ball_across = across_travel(series)
    return {
        "seed": record["seed"],
        "how": how,
        "low": leaning if how == "tipped" else "-",
        "end_s": record["duration_s"],
        "roll_swing_deg": float(roll[first].max() - roll[first].min()),
        "front_weight_share": float(front_ground.mean() / weight_n),
        "on_ball_n": float(sum(series(f"ball_load_n.{name}") for name in on_ball).mean()),
        "stretch_at_limit": float(np.mean(np.abs(series(f"target.{low_front}.CF")[tail] - stretch_limit) < AT_LIMIT_RAD)),
        "held": float(series("roll_inhibition").mean()),
        "body_across_m": body_across,
        "ball_across_m": ball_across,
        "high_foot_centre_z_m": float(series(f"foot_z.{high_front}")[-1]),
    }


COLUMNS = [("seed", "{:d}"), ("how", "{}"), ("low", "{}"), ("end_s", "{:.2f}"), ("roll_swing_deg", "{:.1f}"),
           ("front_weight_share", "{:.2f}"), ("on_ball_n", "{:.1f}"), ("stretch_at_limit", "{:.2f}"),
           ("held", "{:.2f}"), ("body_across_m", "{:+.2f}"), ("ball_across_m", "{:+.2f}"),
           ("high_foot_centre_z_m", "{:.3f}")]
MEASURED = COLUMNS[3:]  # the columns of numbers, whose medians the summary gives
# Travels whose size the summary's median takes: a group's sides differ.
BY_SIZE = ("body_across_m", "ball_across_m")


def print_table(rows, out):
    print(" ".join(name for name, _ in COLUMNS), file=out)
    for row in rows:
        print(" ".join(fmt.format(row[name]) for name, fmt in COLUMNS), file=out)


SIDEWAYS = ("tipped", "ball aside")


def median_text(group, name):
    if name in BY_SIZE:
        return f"|{name}| {np.median([abs(r[name]) for r in group]):.2f}"
    return f"{name} {np.median([r[name] for r in group]):.2f}"


def print_summary(rows, out):
    sideways = [r for r in rows if r["how"] in SIDEWAYS]
    tipped = [r for r in sideways if r["how"] == "tipped"]
    sides = {side: sum(r["low"] == side for r in tipped) for side in ("left", "right")}
    print(f"{len(sideways)} of {len(rows)} trials fell sideways: {len(tipped)} tipped"
          f" (low side left {sides['left']}, right {sides['right']}), {len(sideways) - len(tipped)} ball aside", file=out)
    groups = (("tipped", tipped), ("ball aside", [r for r in sideways if r["how"] == "ball aside"]),
              ("the others", [r for r in rows if r["how"] not in SIDEWAYS]))
    for label, group in groups:
        if group:
            medians = ", ".join(median_text(group, name) for name, _ in MEASURED)
            print(f"medians, {label} ({len(group)}): {medians}", file=out)


def parse(argv=None):
    parser = OneLineParser("sideways_falls", description=__doc__.split("\n\n")[0])
    add_condition_arguments(parser, ball="rigid", legs="FL+SM")
    parser.add_argument("--seeds", type=seed_range, default=seed_range("1001-1020"))
    add_scenario_arguments(parser)
    parser.add_argument("--swap-start", action="store_true", help="the other tripod starts first (diagnostic)")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    try:
        scenario = scenario_of(args)
        rows = [measure(scarab.run(scenario, seed=seed), scenario) for seed in args.seeds]
    except (ValueError, TypeError) as error:  # scarab.ConfigError is a ValueError; a seed out of range too
        return refuse("sideways_falls", error)
    print_table(rows, sys.stdout)
    print_summary(rows, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
