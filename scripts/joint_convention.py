#!/usr/bin/python3
"""One condition's trials with the lab's model drawn at other servo angles:
the joint convention H1 (ARCHITECTURE.md "Joint convention") shifted, to
see whether any reading of it nearby would make the robot roll.

    PYTHONPATH=build/python /usr/bin/python3 scripts/joint_convention.py \
        [--roles middle,hind] [--grid [ROLES:]CF=-0.4,-0.2,0,0.2,0.35] \
        [--grid [ROLES:]FT=-0.8,-0.4,0,0.4,0.8] [--trials 20] [--first-seed 1001] \
        [--also KEY=V1,V2,...] [--out out/joint_convention] [--jobs 0] \
        [--robot FILE] [--set KEY=VALUE ...]

A grid of axes, each a joint (BC, CF, FT) and its offsets in rad, gives
the variants (every combination: the grid grows as the product of its
axes; no two axes may move the same joint of one leg). A variant adds an axis's offset to the robot
file's `drawn_rad` of that joint on every leg of the axis's roles (the
robot file's roles: front, middle, hind; `ROLES:` before the joint, else
--roles'; e.g. `--grid front:CF=... --grid middle,hind:CF=...`), so the
model is drawn at that servo angle: every angle the controller commands
turns the joint by the offset less than under H1. The controller, its
poses and the real robot's limits are unchanged; a drawn angle outside a
joint's limits is listed as such and not run. `--also` adds another axis
to the grid: any scenario field and its values, e.g. the placement's
`trial.initial_pitch_deg`, which was calibrated with H1 and may need
another value with another convention (values holding commas, such as
`robot.missing_mass.pos_m=[x, y, z];[x, y, z]`, are separated by
semicolons). No variant is a calibration of
anything; the trials run through `scarab.sweep` (resumable in --out).

Per variant it prints the successes, the median ball distance, end of the
trial (from the gait's start), and of each trial's mean loads the feet's
on the object (summed over the legs) and on the ground (per role), medians
over the trials; and the failures. Then the variants with the most
successes, and each successful trial. The figures and their reading: docs/results/figure2-fresh-seeds.md.
"""
import argparse
import itertools
import os
import sys

import numpy as np

import scarab
from one_line_parser import OneLineParser
from scenario_args import add_scenario_arguments, apply_settings, check_key, refuse, robot_scenario

JOINTS = ("BC", "CF", "FT")
CM_PER_M = 100
# The middle and hind CF grid stops at +0.35: the middle CF's upper limit,
# -0.0153 rad, leaves +0.3847 above H1's -0.4.
DEFAULT_GRIDS = ("CF=-0.4,-0.2,0,0.2,0.35", "FT=-0.8,-0.4,0,0.4,0.8")


def grid(text):
    """[ROLES:]JOINT=OFFSET,OFFSET,... in rad: (roles or None for --roles', joint, offsets)."""
    target, equals, values = text.partition("=")
    roles, colon, joint = target.rpartition(":")
    if not equals or joint not in JOINTS:
        raise argparse.ArgumentTypeError(f"{text}: expected [ROLES:]JOINT=OFFSET,... with JOINT one of {', '.join(JOINTS)}")
    if colon and "" in roles.split(","):
        raise argparse.ArgumentTypeError(f"{text}: a role before ':' is empty")
    try:
        offsets = [float(v) for v in values.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text}: the offsets must be numbers (rad)") from None
    if not all(np.isfinite(offsets)):
        raise argparse.ArgumentTypeError(f"{text}: the offsets must be finite (rad)")
    if len(set(offsets)) != len(offsets):
        raise argparse.ArgumentTypeError(f"{text}: an offset is given twice")
    return (tuple(roles.split(",")) if roles else None), joint, offsets


def also(text):
    """KEY=VALUE,VALUE,...: another axis of the grid, any scenario field;
    vectors ([x, y, z], which hold commas) are separated by semicolons."""
    key, equals, values = text.partition("=")
    if not equals or not key or not values:
        raise argparse.ArgumentTypeError(f"{text}: expected KEY=VALUE,... (or KEY=[x, y, z];[x, y, z] for vectors)")
    try:
        check_key(key)
    except scarab.ConfigError as error:
        raise argparse.ArgumentTypeError(f"{text}: {error}") from None
    if key.endswith(".drawn_rad"):
        raise argparse.ArgumentTypeError(f"{text}: the drawn angles are the grid's (--grid)")
    vector = ";" in values or values.lstrip().startswith("[")
    items = [v.strip() for v in values.split(";" if vector else ",")]
    if "" in items or len(set(items)) != len(items):
        raise argparse.ArgumentTypeError(f"{text}: a value is empty or given twice")
    return key, items


def parse(argv=None):
    parser = OneLineParser("joint_convention", description=__doc__.split("\n\n")[0])
    parser.add_argument("--roles", default="middle,hind",
                        help="the roles (comma-separated) whose legs an axis without ROLES: moves")
    parser.add_argument("--grid", action="append", type=grid, metavar="[ROLES:]JOINT=OFFSETS",
                        help="a joint (of the legs of ROLES, default --roles) and its offsets from H1's drawn angle, rad (repeatable; default: "
                        + " and ".join(DEFAULT_GRIDS) + ")")
    parser.add_argument("--also", action="append", default=[], type=also, metavar="KEY=VALUES",
                        help="another axis of the grid: a scenario field and its values (repeatable)")
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--first-seed", type=int, default=1001)
    parser.add_argument("--out", default="out/joint_convention")
    parser.add_argument("--jobs", type=int, default=0, help="threads (0: every core)")
    add_scenario_arguments(parser)
    args = parser.parse_args(argv)
    args.grid = args.grid or [grid(text) for text in DEFAULT_GRIDS]
    if len({key for key, _ in args.also}) != len(args.also):
        parser.error("--also: each field once")
    if args.trials < 1:
        parser.error(f"--trials {args.trials}: at least 1")
    if args.jobs < 0:
        parser.error(f"--jobs {args.jobs}: at least 0 (0: every core)")
    args.roles = args.roles.split(",")
    args.grid = [(list(roles or args.roles), joint, offsets) for roles, joint, offsets in args.grid]
    for roles in [args.roles] + [roles for roles, _, _ in args.grid]:
        if len(set(roles)) != len(roles):
            parser.error(f"roles {','.join(roles)}: each role once")
    for (roles_a, joint_a, _), (roles_b, joint_b, _) in itertools.combinations(args.grid, 2):
        if joint_a == joint_b and set(roles_a) & set(roles_b):
            parser.error(f"--grid: two axes move {joint_a} of the same legs")
    return args


def legs_by_role(scenario):
    """{role: [leg names]} in the robot file's order."""
    roles = {}
    for leg in scenario.leg_specs:
        roles.setdefault(leg["role"], []).append(leg["name"])
    return roles


def base_scenario(args):
    s = robot_scenario(args.robot)
    apply_settings(s, args.set)
    roles = legs_by_role(s)
    for axis_roles, joint, _ in args.grid:  # each axis's roles, --roles' where it names none
        unknown = [role for role in axis_roles if role not in roles]
        if unknown:
            raise scarab.ConfigError(f"--grid {joint}: roles {','.join(axis_roles)}: no leg of role {unknown[0]}"
                                     f" (allowed: {', '.join(sorted(roles))})")
    return s


def axis_label(args, roles, joint):
    """An axis's joint, with its roles (as --grid takes them) where they are not --roles'."""
    return joint if set(roles) == set(args.roles) else f"{','.join(roles)}:{joint}"


def variant_name(args, offsets, settings):
    """The offsets in their shortest exact form (+0.2, +0.0), then the settings."""
    return " ".join([f"{axis_label(args, roles, joint)}{offset:+}" for roles, joint, offset in offsets]
                    + [f"{key}={value}" for key, value in settings])


def axis_legs(roles, axis_roles):
    """The legs an axis moves: every leg of its roles (`roles`: legs_by_role)."""
    return [leg for role in axis_roles for leg in roles[role]]


def drawn_outside_limits(scenario, roles, offsets):
    """Why a point's drawn angles cannot be, or None: the first one outside its joint's limits
    (the scenario's, after the point's other settings)."""
    for axis_roles, joint, offset in offsets:
        for leg in axis_legs(roles, axis_roles):
            spec = getattr(getattr(scenario.robot.joints, leg), joint)
            drawn = spec.drawn_rad + offset
            if not spec.min_rad <= drawn <= spec.max_rad:
                return f"outside the joint's limits ({leg}.{joint} drawn at {drawn:.4f} rad, limits {spec.min_rad:.4f}..{spec.max_rad:.4f})"
    return None


def variants(base, args):
    """(name, scenario or the reason it cannot run) for every point of the grid."""
    roles = legs_by_role(base)
    offset_axes = [[(axis_roles, joint, offset) for offset in offsets] for axis_roles, joint, offsets in args.grid]
    setting_axes = [[(key, value) for value in values] for key, values in args.also]
    for point in itertools.product(*offset_axes, *setting_axes):
        offsets, settings = point[:len(offset_axes)], point[len(offset_axes):]
        name = variant_name(args, offsets, settings)
        s = base.copy()
        for key, value in settings:
            s.set(key, value)  # a bad key or value is bad input, refused as such
        reason = drawn_outside_limits(s, roles, offsets)
        if reason:
            yield name, reason
            continue
        for axis_roles, joint, offset in offsets:
            for leg in axis_legs(roles, axis_roles):
                drawn = getattr(getattr(s.robot.joints, leg), joint).drawn_rad
                s.set(f"robot.joints.{leg}.{joint}.drawn_rad", repr(drawn + offset))
        yield name, s


def failures_text(records):
    """The failures, most frequent first (ties by name: the same text whatever the threads' order)."""
    failures = {}
    for r in records:
        if not r["success"]:
            failures[r["failure"]] = failures.get(r["failure"], 0) + 1
    return ", ".join(f"{count} {failure}" for failure, count in sorted(failures.items(), key=lambda kv: (-kv[1], kv[0]))) or "-"


def medians(records, roles):
    """Over the trials: the ball's distance, m, the end (from the gait's start), s, and of each trial's
    mean loads, N, the sum on the object and the ground's per role."""
    return {
        "ball_distance_m": np.median([r["ball_distance_m"] for r in records]),
        "end_s": np.median([r["duration_s"] for r in records]),
        "on_object_n": np.median([sum(r["ball_load_n"].values()) for r in records]),
        "on_ground_n": {role: np.median([sum(r["ground_load_n"][leg] for leg in legs) for r in records])
                        for role, legs in roles.items()},
    }


def summary_line(name, records, roles):
    """One variant's row; `roles`: each role's legs, whose ground loads it sums."""
    m = medians(records, roles)
    ground = ", ".join(f"{role} {load:.1f}" for role, load in m["on_ground_n"].items())
    return (f"{name}  {sum(r['success'] for r in records)}/{len(records)}  ball {m['ball_distance_m']:.2f} m"
            f"  end {m['end_s']:.1f} s  on the object {m['on_object_n']:.1f} N  on the ground {ground} N"
            f"  {failures_text(records)}")


def best_text(by_variant):
    """The variants with the most successes, or that none succeeded."""
    successes = {name: sum(r["success"] for r in records) for name, records in by_variant.items()}
    most = max(successes.values())
    if most == 0:
        return f"no variant succeeded ({len(successes)} run)"
    best = [name for name, count in successes.items() if count == most]
    return f"most successes: {most} of {len(by_variant[best[0]])} in {'; '.join(best)} ({len(successes)} variants run)"


def successes_text(by_variant):
    """Each successful trial: its variant, seed and mean ball speed."""
    return [f"success: {name} seed {r['seed']} at {CM_PER_M * r['mean_speed_mps']:.0f} cm/s"
            for name, records in by_variant.items() for r in records if r["success"]]


def refuse_the_same_scenario_twice(runnable):
    """Two points that resolve to one scenario (50 and 50.0, say, which differ as text) would run one variant
    twice under two names: refused, naming both."""
    first = {}
    for name, s in runnable:
        text = s.to_yaml()
        if text in first:
            raise scarab.ConfigError(f"two points of the grid are the same scenario ({first[text]}; {name}): "
                                     "give each value once")
        first[text] = name


def run_grid(args):
    """Builds the grid and runs it; the points, and the records of the runnable ones by variant (this run's seeds)."""
    base = base_scenario(args)
    points = list(variants(base, args))
    runnable = [(name, s) for name, s in points if not isinstance(s, str)]
    if not runnable:
        raise scarab.ConfigError("every variant of the grid is outside the joints' limits")
    refuse_the_same_scenario_twice(runnable)
    os.makedirs(args.out, exist_ok=True)  # an unusable --out is an OSError here, before anything runs
    experiment = scarab.Experiment.of([s for _, s in runnable], names=[name for name, _ in runnable],
                                      trials=args.trials, first_seed=args.first_seed, name="joint_convention")
    done = scarab.sweep(experiment, out=args.out, jobs=args.jobs)
    seeds = range(args.first_seed, args.first_seed + args.trials)  # --out may hold more from an earlier run
    by_variant = {name: [] for name, _ in runnable}
    for record in done.records:
        if record["seed"] in seeds and record["condition_name"] in by_variant:
            by_variant[record["condition_name"]].append(record)
    for records in by_variant.values():
        records.sort(key=lambda r: r["seed"])  # trials.jsonl is in the order the threads finished
    return base, points, by_variant


def main(argv=None):
    args = parse(argv)
    try:
        base, points, by_variant = run_grid(args)
    except (ValueError, OSError) as error:  # scarab.ConfigError is a ValueError; an unusable --out an OSError
        return refuse("joint_convention", error)
    roles = legs_by_role(base)
    axes = ", ".join(f"{'+'.join(axis_roles)} {joint}" for axis_roles, joint, _ in args.grid)
    print(f"offsets from H1's drawn angles (rad) of {axes}; seeds {args.first_seed}-{args.first_seed + args.trials - 1}; "
          f"trials in {os.path.abspath(args.out)}")
    print("variant  successes  medians: ball distance, end, load on the object, on the ground by role  failures")
    for name, result in points:
        print(f"{name}  {result}" if isinstance(result, str) else summary_line(name, by_variant[name], roles))
    print(best_text(by_variant))
    for line in successes_text(by_variant):
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
