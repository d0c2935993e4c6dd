#!/usr/bin/python3
"""How the pitch a robot settles at decides its rolling trial: the trials
of a sweep (scarab sweep, scripts/joint_convention.py) by their pitch
reference theta_r (result.json `pitch_reference_deg`, the pitch the robot
settled at against the ball, measured over 1 s before the gait).

    /usr/bin/python3 scripts/settled_pitch.py SWEEP_DIR [--seeds A-B]

Per condition (by name) it prints theta_r's median and range, the trials per degree
of theta_r with their successes, failures, and how many ended with the
middle and hind feet mostly on the ball (the last window's
`failure_signals.ball_legs_on_ball_share` above one half), then the rule
of docs/results/figure2-fresh-seeds.md ("the settled pitch decides the
trial"), judged on these trials:
  1. settled less head down than SHALLOW_DEG: off the ball at the end in
     at least 95 % of such trials;
  2. settled more head down than STEEP_DEG: on the ball at the end in at
     least 70 %;
  3. no trial settled less head down than SHALLOW_DEG succeeds.
"""
import collections
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from one_line_parser import OneLineParser, seed_range  # noqa: E402
from scarab_report import records  # noqa: E402  (the record's keys, named once)

# The rule, written on development seeds 101-300 (H1, the default
# condition, placements 49.1, 50 and 53 degrees) before the run on seeds
# 4001-4200 that tested it (2026-12-18).
SHALLOW_DEG = -40.0
STEEP_DEG = -41.0
OFF_THE_BALL_AT_LEAST = 0.95
ON_THE_BALL_AT_LEAST = 0.70
# "Mostly on the ball": more than half of the last window's control steps
# with a middle or hind foot on it.
MOSTLY = 0.5
BIN_DEG = 1.0


# What a record must hold, each a number but the name and the outcome.
NEEDED = ("seed", "condition_name", "success", "pitch_reference_deg", "ball_legs_on_ball_share")


def checked(record, where):
    """The record if it is a rolling trial of this schema with every needed value; else ValueError naming it."""
    if not isinstance(record, dict) or record.get("schema") != records.SCHEMA:
        schema = record.get("schema") if isinstance(record, dict) else None
        raise ValueError(f"{where}: a record of schema {schema}; this script reads schema {records.SCHEMA} "
                         "(rerun the trials with this scarab)")
    if record.get("task") != "rolling":
        raise ValueError(f"{where}: a {record.get('task')} trial; the settled pitch is a rolling trial's")
    for name in NEEDED:
        try:
            value = records.get(record, name)
        except (KeyError, TypeError):
            raise ValueError(f"{where}: no {name}") from None
        numeric = name in ("pitch_reference_deg", "ball_legs_on_ball_share")
        if numeric and not (isinstance(value, (int, float)) and math.isfinite(value)):
            raise ValueError(f"{where}: {name} is {value!r}, not a number")
    return record


def load(sweep_dir, seeds):
    """The trials of the sweep (of `seeds`, all if None) by condition, sorted by name, and how many
    lines were damaged (a line cut short when a sweep was stopped: skipped, as scarab.sweep does)."""
    path = os.path.join(sweep_dir, "trials.jsonl")
    by_condition, damaged = {}, 0
    with open(path) as f:
        for n, line in enumerate(f, start=1):
            try:
                record = json.loads(line)
            except ValueError:
                damaged += 1
                continue
            checked(record, f"{path}:{n}")
            if seeds is None or records.get(record, "seed") in seeds:
                by_condition.setdefault(records.get(record, "condition_name"), []).append(record)
    return dict(sorted(by_condition.items())), damaged


def on_ball(record):
    return records.get(record, "ball_legs_on_ball_share") > MOSTLY


def outcome(record):
    return "success" if records.get(record, "success") else records.get(record, "failure")


def counts_text(trials):
    kinds = collections.Counter(outcome(r) for r in trials)
    return ", ".join(f"{n} {kind}" for kind, n in sorted(kinds.items(), key=lambda kv: (-kv[1], kv[0])))


def bins_lines(trials):
    """One line per degree of theta_r, most head down first."""
    by_bin = collections.defaultdict(list)
    for r in trials:
        by_bin[math.floor(records.get(r, "pitch_reference_deg") / BIN_DEG)].append(r)
    return [f"  theta_r {BIN_DEG * b:+.0f} to {BIN_DEG * (b + 1):+.0f} deg: {len(rs):4d} trials, "
            f"{sum(on_ball(r) for r in rs):4d} on the ball at the end; {counts_text(rs)}"
            for b, rs in sorted(by_bin.items())]


def share_text(part, whole):
    # One decimal, so that a share just below a threshold does not print as the threshold.
    return f"{part} of {whole} ({100 * part / whole:.1f} %)" if whole else "no trial"


def rule_lines(trials):
    """The rule's three points, each with its numbers and whether it holds."""
    shallow = [r for r in trials if records.get(r, "pitch_reference_deg") > SHALLOW_DEG]
    steep = [r for r in trials if records.get(r, "pitch_reference_deg") < STEEP_DEG]
    off = sum(not on_ball(r) for r in shallow)
    on = sum(on_ball(r) for r in steep)
    shallow_wins = sum(records.get(r, "success") for r in shallow)
    holds = [not shallow or off >= OFF_THE_BALL_AT_LEAST * len(shallow),
             not steep or on >= ON_THE_BALL_AT_LEAST * len(steep),
             shallow_wins == 0]
    texts = [f"settled above {SHALLOW_DEG:g} deg: off the ball at the end in {share_text(off, len(shallow))}"
             f" (at least {100 * OFF_THE_BALL_AT_LEAST:.0f} %)",
             f"settled below {STEEP_DEG:g} deg: on the ball at the end in {share_text(on, len(steep))}"
             f" (at least {100 * ON_THE_BALL_AT_LEAST:.0f} %)",
             f"successes settled above {SHALLOW_DEG:g} deg: {shallow_wins} (none)"]
    return [f"  rule {k}: {text}: {'holds' if ok else 'does not hold'}" for k, (text, ok) in enumerate(zip(texts, holds), 1)]


def condition_lines(name, trials):
    refs = sorted(records.get(r, "pitch_reference_deg") for r in trials)
    median = refs[len(refs) // 2] if len(refs) % 2 else 0.5 * (refs[len(refs) // 2 - 1] + refs[len(refs) // 2])
    wins = sum(records.get(r, "success") for r in trials)
    return ([f"{name}: {len(trials)} trials, {wins} succeed; theta_r median {median:.1f} deg ({refs[0]:.1f} to {refs[-1]:.1f})"]
            + bins_lines(trials) + rule_lines(trials))


def main(argv=None):
    parser = OneLineParser("settled_pitch", description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep_dir")
    parser.add_argument("--seeds", type=seed_range, help="only these seeds, A-B")
    args = parser.parse_args(argv)
    try:
        by_condition, damaged = load(args.sweep_dir, args.seeds)
    except (OSError, ValueError) as error:
        print(f"settled_pitch: {error}", file=sys.stderr)
        return 2
    if not by_condition:
        which = "of these seeds " if args.seeds else ""
        print(f"settled_pitch: {args.sweep_dir}: no trial {which}in trials.jsonl", file=sys.stderr)
        return 2
    for name, trials in by_condition.items():
        for line in condition_lines(name, trials):
            print(line)
    if damaged:
        print(f"({damaged} damaged lines of trials.jsonl skipped)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
