"""The report of a sweep (`scarab report SWEEP_DIR`): figures and our numbers beside the paper's.

The paper's numbers come from the claims file (configs/paper/claims.yaml), the
monitors' thresholds from the sweep's summary.json; verdicts are `scarab
paper`'s alone (claims.json), so this report states numbers, not verdicts.
"""
import os
from statistics import median

from . import figures as F
from . import page
from . import records as R


def failure_meanings(monitors):
    """What each failure kind means, in the thresholds the trials ran with."""
    m = monitors
    offset = f"{m['fall_offset_ball_radii']:g} ball radius" + ("" if m["fall_offset_ball_radii"] == 1 else "es")
    return {
        "fell_sideways": f"fell sideways (roll beyond {m['sideways_roll_deg']:g} degrees, or the robot left the ball "
                         f"to the side by {offset})",
        "fell_off_pitch": f"fell off in pitch (the ball ran {offset} ahead of the robot, or the body pitched "
                          f"{m['pitch_off_deg']:g} degrees off)",
        "lost_ball": f"lost the ball ({m['lost_ball_time_s']:g} s without a middle or hind foot on it, its middle "
                     f"and hind feet on the ground in more control steps of the last {m['lost_ball_time_s']:g} s than "
                     "on the ball, or the body on the ground) in no way the signals name",
        "pushed_in_place": f"pushed the ball in place (less than {m['stall_distance_m']:g} m in "
                           f"{m['stall_window_s']:g} s)",
        "sim_unstable": "the simulation became unstable (a MuJoCo warning or an implausible ball speed)",
        "imu_lost": "the IMU was silent beyond the robot file's safety.imu_lost_s (the fault the robot stops on; "
                    "a simulated dropout)",
        "fell_over": f"walking: fell over (roll beyond {m['sideways_roll_deg']:g} degrees, pitch "
                     f"{m['pitch_off_deg']:g} degrees off the standing pitch, or the body on the ground)",
        "stalled": f"walking: less than {m['stall_distance_m']:g} m forward, along the heading at the gait's start, in "
                   f"{m['stall_window_s']:g} s",
        "timeout": f"still going at the time limit ({m['time_limit_s']:g} s) without reaching "
                   f"{m['success_distance_m']:g} m",
    }


def mean_over(trials, field, role=None, not_role=None):
    """A per-leg value's mean over the trials' legs of a role (or of every role but one)."""
    values = [R.leg(t, field, name) for t in trials for name in R.leg_names(t, role, not_role)
              if R.leg(t, field, name) is not None]
    return sum(values) / len(values) if values else None


def mechanism(condition, trials, meanings):
    """One sentence on how this condition's trials failed, from their records alone."""
    mine = [t for t in trials if R.get(t, "condition_name") == condition["name"]]
    failed = [t for t in mine if not R.get(t, "success")]
    if not failed:
        return "no trial failed"
    kinds = {}
    for t in failed:
        kinds.setdefault(R.get(t, "failure"), []).append(t)
    kind, these = max(kinds.items(), key=lambda kv: len(kv[1]))
    text = (f"{len(these)} of {len(mine)} trials {meanings.get(kind, kind)}, after a median "
            f"{median([R.get(t, 'duration_s') for t in these]):.1f} s with the ball "
            f"{median([R.get(t, 'ball_distance_m') for t in these]):.2f} m out "
            f"({median([R.speed_cm_per_s(t) for t in these]):.1f} cm/s; the ball "
            f"{median([R.get(t, 'ball_ahead_m') for t in these]):.2f} m further ahead of the robot and "
            f"{median([R.get(t, 'ball_aside_m') for t in these]):.2f} m further aside than at the start)")
    front_duty = mean_over(these, "duty_factor", "front")
    front_stroke = mean_over(these, "stance_speed_mps", "front")
    front_slip = mean_over(these, "slip_speed_mps", "front")
    ball_slip = mean_over(these, "slip_speed_mps", not_role="front")
    if None not in (front_duty, front_stroke, front_slip, ball_slip):
        text += (f"; front feet on the ground {100 * front_duty:.0f} % of the time, moving "
                 f"{100 * front_stroke:.1f} cm/s relative to the torso in stance and slipping {100 * front_slip:.1f} cm/s; "
                 f"middle and hind feet slipping {100 * ball_slip:.1f} cm/s on the ball")
    return text


def answers(conditions, trials, speed_band):
    """Questions the paper asks, answered with numbers from the data (None where the sweep lacks the conditions)."""
    c = {x["name"]: x for x in conditions}
    out = []

    def pairs(rows):
        return [(c[a], c[b]) for a, b in rows if a in c and b in c]

    def rates(question, rows, label):
        rows = pairs(rows)
        if rows:
            out.append((question, "; ".join(f"{a['name']} {a['successes']} of {a['trials']} -> {label} "
                                            f"{b['successes']} of {b['trials']}" for a, b in rows) + "."))

    rates("Does ROC raise success for the rigid ball?",
          [(f"rigid/{t}/{l}/LCPG", f"rigid/{t}/{l}/LCPG+ROC") for t in ("flat", "uneven") for l in ("NL", "FL")], "with ROC")
    rates("Do the tarsi (FL) raise success on uneven terrain?",
          [(f"{b}/uneven/NL/{ctl}", f"{b}/uneven/FL/{ctl}") for b in ("soft", "rigid") for ctl in ("LCPG", "LCPG+ROC")], "FL")
    speeds = [R.speed_cm_per_s(t) for t in trials if R.get(t, "success")]
    if speeds and speed_band:
        inside = sum(speed_band[0] <= v <= speed_band[1] for v in speeds)
        out.append((f"Is the speed {speed_band[0]:g}-{speed_band[1]:g} cm/s?",
                    f"{inside} of {len(speeds)} successful trials lie in the range (range {min(speeds):.1f}-"
                    f"{max(speeds):.1f} cm/s)."))
    elif speed_band:
        out.append((f"Is the speed {speed_band[0]:g}-{speed_band[1]:g} cm/s?",
                    "No trial succeeded, so there is no speed to compare."))
    wall = [t for t in trials if R.is_wall(t)]
    if wall:
        met = sum(R.wall(t, "contact_time_s") is not None for t in wall)
        out.append(("Does the robot yaw parallel to the wall?",
                    f"The ball met the wall in {met} of {len(wall)} wall trials; the robot's heading averaged over "
                    f"{R.wall(wall[0], 'window_s'):g} s then lay within {R.wall(wall[0], 'tolerance_deg'):g} degrees of the "
                    f"wall in {sum(R.wall(t, 'parallel') for t in wall)} (the old rule, {R.wall(wall[0], 'hold_s'):g} s "
                    f"without a break within it: {sum(R.wall(t, 'parallel_by_hold') for t in wall)})."))
    return out


def condition_table(conditions, paper):
    lines = ["| condition | trials | success (95 % interval) | the paper | failures | speed cm/s | L/s | COT | Froude | tripod | atypical | roll ctl % | pitch ctl % |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in conditions:
        k_n = paper.get(c["name"])
        paper_text = f"{k_n[0]} of {k_n[1]}" if k_n else "-"
        interval = c["success_interval"]
        fails = ", ".join(f"{k} {n}" for k, n in c["failures"].items()) or "-"
        sp, spl = c["speed_cm_per_s"], c["speed_leg_lengths_per_s"]
        ok = sp["n"] > 0  # speed, COT and Froude exist only for successful trials

        def num(stat, digits):
            return f"{stat['mean']:.{digits}f}" if ok else "-"
        speed = f"{sp['mean']:.1f} +- {sp['std']:.1f}" if ok else "-"
        lines.append(f"| {c['name']} | {c['trials']} | {c['successes']} ({100 * interval['lower']:.0f}-"
                     f"{100 * interval['upper']:.0f} %) | {paper_text} | {fails} | {speed} | {num(spl, 2)} | "
                     f"{num(c['cost_of_transport'], 2)} | {num(c['froude'], 4)} | {over_all(c['tripod_share'], 2)} | "
                     f"{over_all(c['atypical_tripod_share'], 2)} | {over_all(c['roll_activation_percent'], 1)} | "
                     f"{over_all(c['pitch_activation_percent'], 1)} |")
    return lines


def over_all(stat, digits):
    """A mean over every trial of a condition; "-" for one with none yet."""
    return "-" if stat["mean"] is None else f"{stat['mean']:.{digits}f}"


def scale_lines(conditions):
    lines = ["## Fig. 4: scale", "",
             "| condition | size ratio | weight ratio | Froude number (successful trials) | terrain roughness ratio |",
             "|---|---|---|---|---|"]
    for c in conditions:
        froude = f"{c['froude']['mean']:.4f}" if c["froude"]["n"] else "-"
        lines.append(f"| {c['name']} | {c['size_ratio']:.2f} | {c['weight_ratio']:.2f} | {froude} | "
                     f"{c.get('terrain_roughness_ratio', 0.0):.3f} |")
    lines += ["", "The paper's values: size ratio 1.71 (robot) and 2 (beetle), weight ratio about 1 (robot) and 10 "
              "(beetle); its table of other legged robots is not in scarab's sources. Roughness ratio: a typical "
              "peak-to-valley height (4 standard deviations of the bumps) over the leg length.", ""]
    return lines


def markdown(summary, trials, figures, trial_figs, paper, speed_band):
    conditions = summary["conditions"]
    meanings = failure_meanings(summary["monitors"])
    lines = [f"# scarab report: {summary['experiment']}", "",
             f"{summary['trials_done']} of {summary['trials_planned']} trials. One model and one controller "
             "parameter set for every condition; nothing is tuned per condition. The paper's numbers are those of "
             "configs/paper/claims.yaml; `scarab paper` judges them.", ""]
    if summary.get("damaged_lines"):
        lines += [f"Damaged records in trials.jsonl (ignored, their trials rerun): lines {summary['damaged_lines']}.", ""]
    lines += ["## Success per condition, beside the paper", ""] + condition_table(conditions, paper) + [""]
    lines += ["## The questions, answered from our data", ""]
    for q, a in answers(conditions, trials, speed_band):
        lines += [f"**{q}** {a}", ""]
    lines += ["## How the trials failed, where the paper reports a rate", ""]
    reported = [c for c in conditions if c["name"] in paper]
    lines += [f"- **{c['name']}**: ours {c['successes']} of {c['trials']}, the paper {paper[c['name']][0]} of "
              f"{paper[c['name']][1]}: {mechanism(c, trials, meanings)}." for c in reported] or ["- None of these conditions."]
    lines += [""] + scale_lines(conditions) + ["## Figures", ""]
    for title, f in figures + trial_figs:
        lines += [f"### {title}", "", f"![{title}]({f})", ""]
    return "\n".join(lines) + "\n"


def trial_figures(trial_dir, out_dir):
    figs = []
    if trial_dir:
        rel = os.path.relpath(trial_dir, out_dir)
        for name, title in (("gait", "Gait diagram of the replayed trial"),
                            ("orientation", "Roll, pitch and ROC of the replayed trial"),
                            ("neural", "Neural traces of the replayed trial (Fig. 5C)")):
            if os.path.exists(os.path.join(trial_dir, f"{name}.png")):
                figs.append((title, os.path.join(rel, f"{name}.png")))
    return figs


def main(sweep_dir, trial_dir, claims_yaml):
    out_dir = os.path.join(sweep_dir, "report")
    os.makedirs(out_dir, exist_ok=True)
    summary, trials = R.load_sweep(sweep_dir)
    paper = R.paper_rates(claims_yaml)
    # A sweep of the wall experiment names its conditions by the ball alone.
    for c in summary["conditions"]:
        if c["condition"].get("terrain") == "wall" and "wall/" + c["name"] in paper:
            paper[c["name"]] = paper["wall/" + c["name"]]
    speed_band = R.paper_speed_range(claims_yaml)
    figures = [("Success per condition, the paper beside us", F.paper_beside_us(summary["conditions"], paper, out_dir))]
    figures += F.standard_figures(summary["conditions"], trials, out_dir, speed_band)
    page.write(out_dir, markdown(summary, trials, figures, trial_figures(trial_dir, out_dir), paper, speed_band),
               "scarab report")
