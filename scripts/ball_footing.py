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
- the body's mean roll over the trial, degrees (> 0 right side down);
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
  (where the placement put them), and the median over the steps on the
  ball of how far across the robot the foot sits on it: the component of
  the contact's direction (the foot centre from the ball's centre, a unit
  vector) along the robot's lateral axis, in absolute value (0: in the
  vertical plane along the robot's heading through the ball's centre,
  where a foot can push the ball along; 1: on the ball's side, where the
  contact's normal points across the rolling direction and the foot holds
  and pushes the ball by friction alone); and the median over that role's
  feet on the ball at the gait's first step of the foot centre's distance
  from that vertical plane, m (`*_start_across_m`, h: a foot centre that
  far from it touches the ball, radius R, foot radius r, no higher than
  asin(h / (R + r)) from its top).
Then the medians over the trials.

With --grid KEYS=V1,V2,... (repeatable) it runs every combination of the
axes' values, each over the seeds, and prints one line per variant: its
settings, its trials' failures and the medians. KEYS is one scenario
field, or several joined by "+" that take the same value (e.g. the middle
and the hind legs' CF bias alike).

With --sample KEYS=LO:HI (repeatable) and --samples N it runs N variants
instead, each axis's value drawn uniformly from [LO, HI] by a generator
seeded with --sample-seed (so a run replays), and prints them as --grid
does, each value with 4 decimals as it was set. With --reach DEG,N either
ends with how many variants start both roles within DEG of the ball's
top with at least N on it (in their trials' medians), and the five
nearest the top and the five that load the ball most. The figures and
their reading: docs/notes/lab-alpha-calibration.md ("a ball that the
robot cannot push away", "is there a rolling pose that puts the feet on
top of the ball?", "every leg group's pose, the placement and the body
joint drawn together").
"""
import itertools
import math
import sys

import numpy as np

import scarab
from one_line_parser import OneLineParser, seed_range
from scenario_args import add_condition_arguments, add_scenario_arguments, apply_settings, condition_scenario, refuse

BALL_ROLES = ("middle", "hind")
DEFAULT_SAMPLES = 100  # --samples
DEFAULT_SAMPLE_SEED = 1  # --sample-seed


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


def across_m(series, leg):
    """The foot centre's distance from the vertical plane along the robot's
    heading (from the torso's yaw) through the ball's centre, m, at every
    control step; and the distance from the ball's centre, m."""
    dx = series(f"foot_x.{leg}") - series("ball_x")
    dy = series(f"foot_y.{leg}") - series("ball_y")
    dz = series(f"foot_z.{leg}") - series("ball_z")
    yaw = np.radians(series("yaw_deg"))
    return np.abs(-dx * np.sin(yaw) + dy * np.cos(yaw)), np.sqrt(dx * dx + dy * dy + dz * dz)




def measure(trial, gravity_mps2):
    """The figures of one trial (a dict); NaN for every measured figure of
    a trial that ended before its first control step (in the placement)."""
    record, series = trial.record, trial.series
    if len(series("time_s")) == 0:
        return dict({name: math.nan for name, _ in MEASURED}, seed=record["seed"],
                    how=record["failure"] or "success", end_s=record["duration_s"])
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
        "roll_deg": float(np.mean(series("roll_deg"))),
        "front_weight_share": float(sum(series(f"ground_load_n.{leg}") for leg in roles["front"]).mean() / weight_n),
        "on_ball_n": float(np.mean(sum((series(f"ball_load_n.{leg}") for role in BALL_ROLES
                                        for leg in roles.get(role, [])), np.zeros(len(series("time_s")))))),
    }
    for role in BALL_ROLES:
        legs = roles.get(role, [])  # a robot may have no legs of a role (the quadruped: no middle legs)
        if not legs:
            row[f"{role}_on_ball"] = row[f"{role}_start_deg"] = row[f"{role}_angle_deg"] = math.nan
            row[f"{role}_lateral"] = row[f"{role}_start_across_m"] = math.nan
            continue
        on = [contact[leg] == code["ball"] for leg in legs]
        angle = [angle_from_top_deg(series, leg) for leg in legs]
        during = np.concatenate([a[mask] for a, mask in zip(angle, on)])
        # The contact direction's component across the heading (0: in the plane
        # along it through the ball's centre, 1: on the ball's side), and h.
        across_by_leg = [across_m(series, leg) for leg in legs]
        across = np.concatenate([(h / d)[mask] for (h, d), mask in zip(across_by_leg, on)])
        at_start = np.array([a[0] for a, mask in zip(angle, on) if mask[0]])
        across_at_start = np.array([h[0] for (h, _), mask in zip(across_by_leg, on) if mask[0]])
        row[f"{role}_on_ball"] = float(np.mean(on))
        row[f"{role}_start_deg"] = float(np.median(at_start)) if at_start.size else math.nan
        row[f"{role}_angle_deg"] = float(np.median(during)) if during.size else math.nan
        row[f"{role}_lateral"] = float(np.median(across)) if across.size else math.nan
        row[f"{role}_start_across_m"] = float(np.median(across_at_start)) if across_at_start.size else math.nan
    return row


COLUMNS = [("seed", "{:d}"), ("how", "{}"), ("end_s", "{:.2f}"), ("one_front", "{:.2f}"), ("no_front", "{:.2f}"),
           ("roll_deg", "{:.1f}"), ("front_weight_share", "{:.2f}"), ("on_ball_n", "{:.1f}"), ("middle_on_ball", "{:.2f}"),
           ("middle_start_deg", "{:.0f}"), ("middle_angle_deg", "{:.0f}"), ("middle_lateral", "{:.2f}"),
           ("middle_start_across_m", "{:.3f}"), ("hind_on_ball", "{:.2f}"), ("hind_start_deg", "{:.0f}"),
           ("hind_angle_deg", "{:.0f}"), ("hind_lateral", "{:.2f}"), ("hind_start_across_m", "{:.3f}")]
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


def sample_axis(text):
    """--sample KEYS=LO:HI: (the keys, (LO, HI)) with LO < HI."""
    keys, equals, bounds = text.partition("=")
    low, colon, high = bounds.partition(":")
    try:
        interval = (float(low), float(high))
    except ValueError:
        interval = None
    if (not equals or not keys or not colon or interval is None or not all(map(math.isfinite, interval))
            or not interval[0] < interval[1]):
        raise ValueError(f"--sample {text}: expected KEY[+KEY...]=LO:HI, finite numbers with LO < HI")
    return keys.split("+"), interval


def sampled_variants(axes, count, seed):
    """`count` variants, each axis's value uniform in its interval, drawn
    by a generator seeded with `seed`: a list of (label, [KEY=VALUE, ...]).
    Each value is written with 4 decimals, as it is set (so a bound given
    with more decimals may be passed by less than 0.00005)."""
    rng = np.random.default_rng(seed)
    keys_per_axis = [keys for keys, _ in axes]
    return [labelled(keys_per_axis, [f"{rng.uniform(low, high):.4f}" for _, (low, high) in axes])
            for _ in range(count)]


def labelled(keys_per_axis, values):
    """(label, [KEY=VALUE, ...]) of one variant: each axis's keys set to its value."""
    settings = [f"{key}={value}" for keys, value in zip(keys_per_axis, values) for key in keys]
    label = " ".join(f"{'+'.join(keys)}={value}" for keys, value in zip(keys_per_axis, values))
    return label, settings


def variants(axes):
    """Every combination of the axes' values: a list of (label, [KEY=VALUE, ...])."""
    keys_per_axis = [keys for keys, _ in axes]
    return [labelled(keys_per_axis, values) for values in itertools.product(*(v for _, v in axes))]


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


def variants_of(args):
    """The variants --grid or --sample names (a ValueError for both)."""
    if args.grid and args.sample:
        raise ValueError("--grid and --sample: give one or the other")
    if args.sample:
        count = DEFAULT_SAMPLES if args.samples is None else args.samples
        seed = DEFAULT_SAMPLE_SEED if args.sample_seed is None else args.sample_seed
        if count < 1:
            raise ValueError(f"--samples {count}: expected at least 1")
        return sampled_variants([sample_axis(text) for text in args.sample], count, seed)
    return variants([grid_axis(text) for text in args.grid])


def refuse_unused(args):
    """A ValueError for an option that only --sample or --grid reads, given without it."""
    if not args.sample and (args.samples is not None or args.sample_seed is not None):
        raise ValueError("--samples and --sample-seed: only with --sample")
    if args.reach and not (args.sample or args.grid):
        raise ValueError("--reach: only with --grid or --sample")


def reach_rule(text):
    """--reach DEG,N: (the angle from the top, degrees; the load on the ball, N)."""
    angle, comma, load = text.partition(",")
    try:
        rule = (float(angle), float(load))
    except ValueError:
        rule = None
    if not comma or rule is None or not all(math.isfinite(v) and v >= 0 for v in rule):
        raise ValueError(f"--reach {text}: expected DEG,N (two numbers >= 0)")
    return rule


def farther_start_deg(medians):
    """The farther of the middle and the hind feet's median start from the
    ball's top, degrees (both must be numbers: max() is not NaN-safe)."""
    return max(medians["middle_start_deg"], medians["hind_start_deg"])


def print_reach(results, rule, out, shown=5):
    """How many variants meet the reach rule (in the medians over their
    trials, both roles start within DEG of the top and the ball carries at
    least N; a trial without a role's foot on the ball at the start is left
    out of that role's median, as median_of does), then the `shown`
    nearest by the farther start and the `shown` that load the ball most."""
    angle_deg, load_n = rule
    medians = [(label, {name: median_of(rows, name) for name, _ in MEASURED}) for label, rows in results]
    both_on = [(label, m) for label, m in medians
               if not (math.isnan(m["middle_start_deg"]) or math.isnan(m["hind_start_deg"]))]
    meet = [label for label, m in both_on if farther_start_deg(m) <= angle_deg and m["on_ball_n"] >= load_n]
    print(f"reach (both roles start within {angle_deg:g} deg of the top, the ball carries >= {load_n:g} N): "
          f"{len(meet)} of {len(medians)} variants; {len(both_on)} start with both roles on the ball", file=out)
    for label in meet:
        print(f"  meets: {label}", file=out)
    nearest = sorted(both_on, key=lambda lm: farther_start_deg(lm[1]))[:shown]
    loaded = [(label, m) for label, m in medians if not math.isnan(m["on_ball_n"])]  # NaN would scramble the sort
    heaviest = sorted(loaded, key=lambda lm: -lm[1]["on_ball_n"])[:shown]
    for title, chosen in (("nearest the top", nearest), ("most load on the ball", heaviest)):
        print(f"{title}:", file=out)
        for label, m in chosen:
            print(f"  middle {m['middle_start_deg']:.0f} deg, hind {m['hind_start_deg']:.0f} deg, "
                  f"{m['on_ball_n']:.1f} N: {label}", file=out)


def run_variants(args, out):
    rule = reach_rule(args.reach) if args.reach else None  # refused before any trial runs
    results = []
    for label, settings in variants_of(args):
        scenario = condition_scenario(args)
        apply_settings(scenario, settings)
        rows = rows_of(scenario, args.seeds)
        print(f"{label}: {summary_text(rows)}", file=out, flush=True)
        results.append((label, rows))
    if rule:
        print_reach(results, rule, out)


def parse(argv=None):
    parser = OneLineParser("ball_footing", description=__doc__.split("\n\n")[0])
    add_condition_arguments(parser, ball="soft", legs="FL")
    parser.add_argument("--seeds", type=seed_range, default=seed_range("1001-1020"))
    add_scenario_arguments(parser)
    parser.add_argument("--grid", action="append", default=[], metavar="KEYS=V1,V2,...",
                        help="an axis of a grid of variants (repeatable); KEYS: fields joined by +, set alike")
    parser.add_argument("--sample", action="append", default=[], metavar="KEYS=LO:HI",
                        help="an axis of randomly drawn variants (repeatable), its value uniform in [LO, HI]")
    parser.add_argument("--samples", type=int, help=f"how many variants --sample draws ({DEFAULT_SAMPLES})")
    parser.add_argument("--sample-seed", type=int, help=f"the seed of --sample's generator ({DEFAULT_SAMPLE_SEED})")
    parser.add_argument("--reach", metavar="DEG,N",
                        help="after the variants: how many start both roles within DEG of the ball's top with N on it")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    try:
        refuse_unused(args)
        if args.grid or args.sample:
            run_variants(args, sys.stdout)
            return 0
        rows = rows_of(condition_scenario(args), args.seeds)
    except (ValueError, TypeError) as error:  # scarab.ConfigError is a ValueError; a seed out of range too
        return refuse("ball_footing", error)
    print_table(rows, sys.stdout)
    print_summary(rows, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
