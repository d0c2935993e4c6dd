#!/usr/bin/python3
"""One condition's trials with the lab's model drawn at other servo angles:
the joint convention H1 (ARCHITECTURE.md "Joint convention") shifted, to
see whether any reading of it nearby would make the robot roll.

    PYTHONPATH=build/python /usr/bin/python3 scripts/joint_convention.py \
        [--roles middle,hind] [--grid CF=-0.4,-0.2,0,0.2,0.35] \
        [--grid FT=-0.8,-0.4,0,0.4,0.8] [--trials 20] [--first-seed 1001] \
        [--also KEY=V1,V2,...] [--out out/joint_convention] [--jobs 0] \
        [--robot FILE] [--set KEY=VALUE ...]

A grid of one or two joints (BC, CF, FT) gives offsets in rad. A variant
adds its offset to the robot file's `drawn_rad` of that joint on every leg
of the given roles (the robot file's roles: front, middle, hind), so the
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
trial, mean load of the feet on the object (the sum over the legs) and on
the ground (per role), and the failures; then the variant with the most
successes. The figures and their reading: docs/results/figure2-fresh-seeds.md.
"""
import argparse
import itertools
import os
import sys

import numpy as np

import scarab
from scenario_args import PRESET_KEYS, OneLineParser, apply_settings, robot_scenario

JOINTS = ("BC", "CF", "FT")
DEFAULT_GRIDS = ("CF=-0.4,-0.2,0,0.2,0.35", "FT=-0.8,-0.4,0,0.4,0.8")


def grid(text):
    """JOINT=OFFSET,OFFSET,... in rad."""
    joint, equals, values = text.partition("=")
    if not equals or joint not in JOINTS:
        raise argparse.ArgumentTypeError(f"{text}: expected JOINT=OFFSET,... with JOINT one of {', '.join(JOINTS)}")
    try:
        offsets = [float(v) for v in values.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text}: the offsets must be numbers (rad)") from None
    if not all(np.isfinite(offsets)):
        raise argparse.ArgumentTypeError(f"{text}: the offsets must be finite (rad)")
    return joint, offsets


def also(text):
    """KEY=VALUE,VALUE,...: another axis of the grid, any scenario field;
    values holding commas (a vector, [x, y, z]) are separated by semicolons."""
    key, equals, values = text.partition("=")
    if not equals or not key or not values:
        raise argparse.ArgumentTypeError(f"{text}: expected KEY=VALUE,... (or KEY=VALUE;VALUE;... for vectors)")
    if key in PRESET_KEYS:
        raise argparse.ArgumentTypeError(f"{text}: {key} is this script's own (allowed: any other field)")
    return key, values.split(";" if ";" in values else ",")


def parse(argv=None):
    parser = OneLineParser("joint_convention", description=__doc__.split("\n\n")[0])
    parser.add_argument("--roles", default="middle,hind", help="the legs' roles whose joints move (comma-separated)")
    parser.add_argument("--grid", action="append", type=grid, metavar="JOINT=OFFSETS",
                        help="a joint and its offsets from H1's drawn angle, rad (one or two; default: "
                        + " and ".join(DEFAULT_GRIDS) + ")")
    parser.add_argument("--also", action="append", default=[], type=also, metavar="KEY=VALUES",
                        help="another axis of the grid: a scenario field and its values (repeatable)")
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--first-seed", type=int, default=1001)
    parser.add_argument("--out", default="out/joint_convention")
    parser.add_argument("--jobs", type=int, default=0, help="threads (0: every core)")
    parser.add_argument("--robot", help="a robot file instead of ALPHA's (configs/robots/alpha.yaml)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="any scenario field, as `scarab run --set` takes it (repeatable): the condition")
    args = parser.parse_args(argv)
    args.grid = args.grid or [grid(text) for text in DEFAULT_GRIDS]
    if len(args.grid) > 2 or len({joint for joint, _ in args.grid}) != len(args.grid):
        parser.error("--grid: one or two different joints")
    if args.trials < 1 or args.jobs < 0:
        parser.error("--trials must be at least 1 and --jobs at least 0")
    args.roles = args.roles.split(",")
    return args


def base_scenario(args):
    s = robot_scenario(args.robot)
    apply_settings(s, args.set)
    roles = {leg["role"] for leg in s.leg_specs}
    unknown = [role for role in args.roles if role not in roles]
    if unknown:
        raise scarab.ConfigError(f"--roles {','.join(args.roles)}: no leg of role {unknown[0]} (allowed: {', '.join(sorted(roles))})")
    return s


def variant_name(offsets, settings):
    return " ".join([f"{joint}{offset:+.2f}" for joint, offset in offsets] + [f"{key}={value}" for key, value in settings])


def variants(base, args):
    """(name, scenario or the reason it cannot run) for every point of the grid."""
    legs = [leg["name"] for leg in base.leg_specs if leg["role"] in args.roles]
    offset_axes = [[(joint, offset) for offset in offsets] for joint, offsets in args.grid]
    setting_axes = [[(key, value) for value in values] for key, values in args.also]
    for point in itertools.product(*offset_axes, *setting_axes):
        offsets, settings = point[:len(offset_axes)], point[len(offset_axes):]
        name = variant_name(offsets, settings)
        s = base.copy()
        for key, value in settings:
            s.set(key, value)  # a bad key or value is bad input, refused as such
        try:
            for joint, offset in offsets:
                for leg in legs:
                    key = f"robot.joints.{leg}.{joint}.drawn_rad"
                    s.set(key, repr(getattr(getattr(base.robot.joints, leg), joint).drawn_rad + offset))
        except scarab.ConfigError as error:
            yield name, f"outside the joint's limits ({str(error).split(': ', 1)[-1]})"
            continue
        yield name, s


def summary_line(name, records, roles):
    """One variant's row; `roles`: each role's legs, whose ground loads it sums."""
    n = len(records)
    failures = {}
    for r in records:
        if not r["success"]:
            failures[r["failure"]] = failures.get(r["failure"], 0) + 1
    failed = ", ".join(f"{count} {failure}" for failure, count in sorted(failures.items(), key=lambda kv: -kv[1]))
    load = np.median([sum(r["ball_load_n"].values()) for r in records])
    ground = ", ".join(f"{role} {np.median([sum(r['ground_load_n'][leg] for leg in legs) for r in records]):.1f}"
                       for role, legs in roles.items())
    return (f"{name}  {sum(r['success'] for r in records)}/{n}  ball {np.median([r['ball_distance_m'] for r in records]):.2f} m"
            f"  end {np.median([r['duration_s'] for r in records]):.1f} s  on the object {load:.1f} N"
            f"  on the ground {ground} N  {failed or '-'}")


def main(argv=None):
    args = parse(argv)
    try:
        base = base_scenario(args)
        grid_points = list(variants(base, args))
        runnable = [(name, s) for name, s in grid_points if not isinstance(s, str)]
        experiment = scarab.Experiment.of([s for _, s in runnable], names=[name for name, _ in runnable],
                                          trials=args.trials, first_seed=args.first_seed, name="joint_convention")
        done = scarab.sweep(experiment, out=args.out, jobs=args.jobs)
    except (ValueError, TypeError) as error:  # scarab.ConfigError is a ValueError
        print(f"joint_convention: {error}", file=sys.stderr)
        return 2
    by_condition = {}
    for record in done.records:
        by_condition.setdefault(record["condition_name"], []).append(record)
    roles = {}
    for leg in base.leg_specs:
        roles.setdefault(leg["role"], []).append(leg["name"])
    print(f"{'+'.join(args.roles)} legs, offsets from H1's drawn angles (rad); seeds {args.first_seed}-{args.first_seed + args.trials - 1}; "
          f"trials in {os.path.abspath(args.out)}")
    print("variant  successes  medians: ball distance, end, load on the object, on the ground by role  failures")
    for name, result in grid_points:
        print(f"{name}  {result}" if isinstance(result, str) else summary_line(name, by_condition[name], roles))
    successes = {name: sum(r["success"] for r in by_condition[name]) for name, _ in runnable}
    best = max(successes, key=successes.get, default=None)
    if best is not None:
        print(f"most successes: {successes[best]}/{args.trials} ({best}) of {len(runnable)} variants run")
    return 0


if __name__ == "__main__":
    sys.exit(main())
