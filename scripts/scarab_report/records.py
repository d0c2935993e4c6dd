"""The trial records, summaries and claims as scarab writes them.

The one place the report names a key of a record (src/trial/record.hpp
lists them for the C++ side); CTest's Scripts.ReportReadsTheKeysScarabWrites
checks every key path here against a record `scarab run` writes. A record of
another schema is refused.
"""
import json
import os

import yaml

SCHEMA = 6  # kTrialRecordSchema in src/trial/record.hpp

# Key paths of a trial record (result.json, a line of trials.jsonl).
KEYS = {
    "schema": ("schema",), "id": ("id",), "condition_name": ("condition_name",), "task": ("task",), "seed": ("seed",),
    "ball": ("condition", "ball"), "terrain": ("condition", "terrain"), "legs": ("condition", "legs"),
    "controller": ("condition", "controller"),
    "success": ("success",), "failure": ("failure",),
    "ball_distance_m": ("ball_distance_m",), "body_distance_m": ("body_distance_m",), "mean_speed_mps": ("mean_speed_mps",),
    "mean_speed_leg_lengths_per_s": ("mean_speed_leg_lengths_per_s",), "duration_s": ("duration_s",),
    "roll_activation": ("roc_activation", "roll"), "pitch_activation": ("roc_activation", "pitch"),
    "ball_ahead_m": ("failure_signals", "ball_ahead_m"), "ball_aside_m": ("failure_signals", "ball_aside_m"),
    "pitch_change_deg": ("failure_signals", "pitch_change_deg"), "end_roll_deg": ("failure_signals", "end_roll_deg"),
    "ball_legs_on_ball_share": ("failure_signals", "ball_legs_on_ball_share"),
    "pitch_reference_deg": ("pitch_reference_deg",),
    "histogram_low_deg": ("orientation_histogram", "low_deg"), "histogram_bin_deg": ("orientation_histogram", "bin_deg"),
    "histogram_roll": ("orientation_histogram", "roll"), "histogram_pitch": ("orientation_histogram", "pitch"),
}
# The robot's legs: a list of {"name", "side", "role", "phase_group"} in the
# robot file's order; every per-leg field is keyed by their names.
LEG_LIST = ("legs",)
LEG_KEYS = ("name", "side", "role", "phase_group")
LEG_FIELDS = ("duty_factor", "stance_speed_mps", "slip_speed_mps", "ball_load_n", "ground_load_n",
              "support_load_in_swing_n", "support_load_in_stance_n")
# A wall trial's "wall" section.
WALL_KEYS = {
    "final_yaw": ("final_yaw_to_wall_deg",), "parallel": ("parallel",), "parallel_by_hold": ("parallel_by_hold",),
    "contact_time_s": ("contact_time_s",), "window_s": ("window_s",), "hold_s": ("hold_s",),
    "tolerance_deg": ("parallel_tolerance_deg",), "max_spread_deg": ("parallel_spread_deg",),
    "last_window_mean_deg": ("last_window_mean_deg",),
    "last_window_spread_deg": ("last_window_spread_deg",), "trace": ("yaw_to_wall_trace_deg",),
    "trace_period_s": ("trace_period_s",),
}
WALL_ACTIVITY = ("activity",)
ACTIVITY_PHASES = {"before": "roc_activation_before_contact", "after": "roc_activation_after_contact"}


def _get(d, path):
    for k in path:
        d = d[k]
    return d


def get(record, name):
    return _get(record, KEYS[name])


def leg(record, field, name):
    """A per-leg value (None where the record has null: e.g. a robot run without force sensing)."""
    return record[field][name]


def leg_names(record, role=None, not_role=None):
    """The record's leg names in the robot's order, of one role (front, middle,
    hind) or of every role but one."""
    return [entry["name"] for entry in _get(record, LEG_LIST)
            if (role is None or entry["role"] == role) and (not_role is None or entry["role"] != not_role)]


def leg_sum(record, field, legs):
    """A per-leg value summed over the named legs (None if any is null, or none is named)."""
    values = [leg(record, field, name) for name in legs]
    return None if not values or any(v is None for v in values) else sum(values)


def role_sum(record, field, role):
    """A per-leg value summed over the legs of one role (None if the robot has none)."""
    return leg_sum(record, field, leg_names(record, role))


def wall(record, name):
    """A wall section's value, None for a trial without a wall."""
    section = record.get("wall")
    return None if section is None else _get(section, WALL_KEYS[name])


def wall_activity(record, phase, axis):
    """ROC activity before or after the ball met the wall (None if it never did)."""
    section = record.get("wall") or {}
    activity = section.get(WALL_ACTIVITY[0])
    return None if activity is None else activity[ACTIVITY_PHASES[phase]][axis]


def is_wall(record):
    return record.get("wall") is not None


def speed_cm_per_s(record):
    return 100.0 * get(record, "mean_speed_mps")


def check_schema(record, where):
    if record.get("schema") != SCHEMA:
        raise SystemExit(f"report: {where}: a record of schema {record.get('schema', 1)}; this report reads "
                         f"schema {SCHEMA} (rerun the trials with this scarab)")


def planned_ids(summary):
    """The ids of the trials summary.json counts ("NAME#SEED"), or None for a
    summary written before it gave its first seed."""
    if "first_seed" not in summary:
        return None
    first = summary["first_seed"]
    return {f"{c['name']}#{first + t}" for c in summary["conditions"] for t in range(c["planned_trials"])}


def load_sweep(sweep_dir):
    """summary.json and the trials it counts: the planned ones, each id once
    (its first record), as the summary and the claims count them (a log may
    hold more trials per condition from an earlier run, or a trial twice)."""
    with open(os.path.join(sweep_dir, "summary.json")) as f:
        summary = json.load(f)
    planned = planned_ids(summary)
    trials, seen = [], set()
    with open(os.path.join(sweep_dir, "trials.jsonl")) as f:
        for n, line in enumerate(f, start=1):
            try:
                record = json.loads(line)
            except ValueError:
                continue  # a damaged line: summary.json lists it
            check_schema(record, f"{sweep_dir}/trials.jsonl:{n}")
            trial_id = record.get("id")
            if trial_id in seen or (planned is not None and trial_id not in planned):
                continue
            seen.add(trial_id)
            trials.append(record)
    return summary, trials


CLAIMS_SCHEMA = 3  # kClaimsSchema in src/analysis/claims.hpp


def load_claims(paper_dir):
    path = os.path.join(paper_dir, "claims.json")
    with open(path) as f:
        claims = json.load(f)
    if claims.get("schema") != CLAIMS_SCHEMA:
        raise SystemExit(f"{path}: schema {claims.get('schema')!r}, this report reads schema {CLAIMS_SCHEMA} "
                         "(rerun scarab paper with this scarab)")
    return claims


def paper_rates(claims_yaml):
    """The paper's k of n per condition, from the claims file: {name: (k, n)}; the wall's conditions as wall/BALL."""
    with open(claims_yaml) as f:
        doc = yaml.safe_load(f)
    rates = {}
    for claim in doc["claims"]:
        for part in claim["parts"]:
            if part["kind"] == "rate":
                prefix = "wall/" if part.get("experiment") == "wall" else ""
                rates[prefix + part["condition"]] = tuple(part["paper"])
    return rates


def paper_speed_range(claims_yaml):
    with open(claims_yaml) as f:
        doc = yaml.safe_load(f)
    for claim in doc["claims"]:
        for part in claim["parts"]:
            if part["kind"] == "speed_range":
                return tuple(part["range_cm_per_s"])
    return None


def key_paths():
    """Every key path this module reads, for the test against a record scarab writes."""
    paths = [list(p) for p in KEYS.values()]
    paths += [list(LEG_LIST)]
    paths += [[field] for field in LEG_FIELDS]
    paths += [["wall"] + list(p) for p in WALL_KEYS.values()]
    return paths
