#!/usr/bin/python3
"""Where the feet stand in a rolling trial: how high on the ball the
middle and hind feet are, what the ball carries, and how often the robot
stands on one front foot alone. Each trial is rerun through the Python
package (the same trial, bit for bit, as `scarab run --seed N`),
measured from its time series.

    PYTHONPATH=build/python /usr/bin/python3 scripts/ball_footing.py \
        [--ball soft] [--legs FL] [--terrain flat] [--controller lcpg+roc] \
        [--seeds 1001-1020] [--robot FILE] [--set KEY=VALUE ...]

Per trial it prints:
- how it ended (success or the failure) and when, from the gait's start;
- the share of control steps with exactly one front foot on the ground,
  and with none;
- the share of the robot's weight the front feet carry on the ground, and
  the middle and hind feet's load on the ball, N (means over the trial;
  vertical components, negative where a foot bears on the ball's lower
  half);
- per role of the legs on the ball (middle, hind; NaN for a role the
  robot has no legs of): the share of steps a foot of that role touches
  the ball, and the median over those steps of
  the foot centre's angle from the ball's top, degrees (0: on top, 90: at
  its equator, above 90: on its lower half), and the median over that
  role's feet on the ball at the gait's first step of that angle then
  (where the placement put them).
Then the medians over the trials.

With --grid KEYS=V1,V2,... (repeatable) it runs every combination of the
axes' values, each over the seeds, and prints one line per variant: its
settings, its trials' failures and the medians. KEYS is one scenario
field, or several joined by "+" that take the same value (e.g. the middle
and the hind legs' CF bias alike). The figures and their reading:
docs/notes/lab-alpha-calibration.md ("a ball that the robot cannot push
away").
"""
import itertools
import math
import sys

import numpy as np

import scarab
from one_line_parser import OneLineParser, seed_range
from scenario_args import add_condition_arguments, add_scenario_arguments, apply_settings, condition_scenario, refuse

BALL_ROLES = ("middle", "hind")


def legs_by_role(record):
    roles = {}
    for leg in record["legs"]:
        roles.setdefault(leg["role"], []).append(leg["name"])
    return roles


def angle_from_top_deg(series, leg):
    """The polar angle of the foot's centre about the ball's centre, from
    straight up, degrees, at every control step."""
    dx = series(f"foot_x.{leg}") - series("ball_x")
    dy = series(f"foot_y.{leg}") - series("ball_y")
    dz = series(f"foot_z.{leg}") - series("ball_z")
    return np.degrees(np.arctan2(np.hypot(dx, dy), dz))


def measure(trial, gravity_mps2):
    """The figures of one trial (a dict)."""
    record, series = trial.record, trial.series
    code = {name: k for k, name in enumerate(scarab.foot_contacts)}
    roles = legs_by_role(record)
    contact = {leg: series(f"contact.{leg}") for legs in roles.values() for leg in legs}
    fronts_down = sum((contact[leg] == code["ground"]).astype(int) for leg in roles["front"])
    weight_n = record["robot_mass_kg"] * gravity_mps2
    row = {
        "seed": record["seed"],
        "how": record["failure"] or "success",
        "end_s": record["duration_s"],
        "one_front": float(np.mean(fronts_down == 1)),
        "no_front": float(np.mean(fronts_down == 0)),
        "front_weight_share": float(sum(series(f"ground_load_n.{leg}") for leg in roles["front"]).mean() / weight_n),
        "on_ball_n": float(np.mean(sum((series(f"ball_load_n.{leg}") for role in BALL_ROLES
                                        for leg in roles.get(role, [])), np.zeros(len(series("time_s")))))),
    }
    for role in BALL_ROLES:
        legs = roles.get(role, [])  # a robot may have no legs of a role (the quadruped: no middle legs)
        if not legs:
            row[f"{role}_on_ball"] = row[f"{role}_start_deg"] = row[f"{role}_angle_deg"] = math.nan
            continue
        on = [contact[leg] == code["ball"] for leg in legs]
        angle = [angle_from_top_deg(series, leg) for leg in legs]
        during = np.concatenate([a[mask] for a, mask in zip(angle, on)])
        at_start = np.array([a[0] for a, mask in zip(angle, on) if mask[0]])
        row[f"{role}_on_ball"] = float(np.mean(on))
        row[f"{role}_start_deg"] = float(np.median(at_start)) if at_start.size else math.nan
        row[f"{role}_angle_deg"] = float(np.median(during)) if during.size else math.nan
    return row


COLUMNS = [("seed", "{:d}"), ("how", "{}"), ("end_s", "{:.2f}"), ("one_front", "{:.2f}"), ("no_front", "{:.2f}"),
           ("front_weight_share", "{:.2f}"), ("on_ball_n", "{:.1f}"), ("middle_on_ball", "{:.2f}"),
           ("middle_start_deg", "{:.0f}"), ("middle_angle_deg", "{:.0f}"), ("hind_on_ball", "{:.2f}"),
           ("hind_start_deg", "{:.0f}"), ("hind_angle_deg", "{:.0f}")]
MEASURED = COLUMNS[2:]


def print_table(rows, out):
    print(" ".join(name for name, _ in COLUMNS), file=out)
    for row in rows:
        print(" ".join(fmt.format(row[name]) for name, fmt in COLUMNS), file=out)


def median_of(rows, name):
    """The median over the trials that have the figure (NaN if none has)."""
    values = [r[name] for r in rows if not math.isnan(r[name])]
    return float(np.median(values)) if values else math.nan


def print_summary(rows, out):
    counts, medians = summary_text(rows).split("; ")
    print(f"{len(rows)} trials: {counts}", file=out)
    print(medians, file=out)


def grid_axis(text):
    """--grid KEYS=V1,V2,...: (the keys, the values as text)."""
    keys, equals, values = text.partition("=")
    if not equals or not keys or not values:
        raise ValueError(f"--grid {text}: expected KEY[+KEY...]=V1,V2,...")
    return keys.split("+"), values.split(",")


def variants(axes):
    """Every combination of the axes' values: a list of (label, [KEY=VALUE, ...])."""
    combos = []
    for values in itertools.product(*(v for _, v in axes)):
        settings = [f"{key}={value}" for (keys, _), value in zip(axes, values) for key in keys]
        label = " ".join(f"{'+'.join(keys)}={value}" for (keys, _), value in zip(axes, values))
        combos.append((label, settings))
    return combos


def summary_text(rows):
    """The failures and the medians of one variant's trials, one line."""
    kinds = {}
    for row in rows:
        kinds[row["how"]] = kinds.get(row["how"], 0) + 1
    counts = ", ".join(f"{n} {kind}" for kind, n in sorted(kinds.items()))
    medians = ", ".join(f"{name} {median_of(rows, name):.2f}" for name, _ in MEASURED)
    return f"{counts}; medians: {medians}"


def rows_of(scenario, seeds):
    """The figures of the scenario's trial on each seed."""
    g = scenario["world.gravity_mps2"]
    return [measure(scarab.run(scenario, seed=seed), g) for seed in seeds]


def run_grid(args, out):
    axes = [grid_axis(text) for text in args.grid]
    for label, settings in variants(axes):
        scenario = condition_scenario(args)
        apply_settings(scenario, settings)
        rows = rows_of(scenario, args.seeds)
        print(f"{label}: {summary_text(rows)}", file=out, flush=True)


def parse(argv=None):
    parser = OneLineParser("ball_footing", description=__doc__.split("\n\n")[0])
    add_condition_arguments(parser, ball="soft", legs="FL")
    parser.add_argument("--seeds", type=seed_range, default=seed_range("1001-1020"))
    add_scenario_arguments(parser)
    parser.add_argument("--grid", action="append", default=[], metavar="KEYS=V1,V2,...",
                        help="an axis of a grid of variants (repeatable); KEYS: fields joined by +, set alike")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    try:
        if args.grid:
            run_grid(args, sys.stdout)
            return 0
        rows = rows_of(condition_scenario(args), args.seeds)
    except (ValueError, TypeError) as error:  # scarab.ConfigError is a ValueError; a seed out of range too
        return refuse("ball_footing", error)
    print_table(rows, sys.stdout)
    print_summary(rows, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
