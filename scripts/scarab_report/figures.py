"""The report's figures (PNG and SVG), from summaries and trial records."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from . import records as R  # noqa: E402

FAILURE_COLOURS = {"fell_off_pitch": "#4c72b0", "fell_sideways": "#dd8452", "pushed_in_place": "#8172b3",
                   "lost_ball": "#64b5cd", "sim_unstable": "#c44e52", "timeout": "#937860",
                   "imu_lost": "#8c8c8c", "fell_over": "#55a868", "stalled": "#da8bc3"}
SETUPS = ("NL/LCPG", "NL/LCPG+ROC", "FL/LCPG", "FL/LCPG+ROC", "FL+SM/LCPG+ROC")
PANELS = ("soft/flat", "soft/uneven", "rigid/flat", "rigid/uneven")
VERDICT_COLOURS = {"reproduced": "#cdebd0", "not reproduced": "#f7d0d0", "inconclusive at this N": "#f8efc8"}


def save(fig, out_dir, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=100, bbox_inches="tight")
    plt.close(fig)
    return f"{name}.png"


def mean(values, empty=0.0):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else empty


def per_condition(conditions, trials, of, empty=0.0):
    return [mean([of(t) for t in trials if R.get(t, "condition_name") == c["name"]], empty) for c in conditions]


def names_axis(ax, conditions):
    ax.set_xticks(list(range(len(conditions))))
    ax.set_xticklabels([c["name"] for c in conditions], rotation=60, ha="right", fontsize=8)


def bar_figure(conditions, values, errors, ylabel, title, out_dir, name, band=None):
    fig, ax = plt.subplots(figsize=(max(6, 0.45 * len(conditions) + 2), 4))
    # Bars only where there is a value (a nan bar, or all-nan error bars,
    # trouble this matplotlib); the others say "none" below.
    shown = [i for i, v in enumerate(values) if v == v]
    ax.bar(shown, [values[i] for i in shown], yerr=[0.0 if errors[i] != errors[i] else errors[i] for i in shown],
           color="#55a868", capsize=3)
    if band:
        ax.axhspan(band[0], band[1], color="gray", alpha=0.15)
    ax.set_xlim(-0.6, len(conditions) - 0.4)  # every condition's place, with a bar or none
    # A condition without a value (no successful trial) says so, not 0.
    for i, v in enumerate(values):
        if v != v:  # nan
            ax.text(i, 0.02, "none", transform=ax.get_xaxis_transform(), ha="center", va="bottom",
                    rotation=90, fontsize=7, color="gray")
    names_axis(ax, conditions)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    return save(fig, out_dir, name)


def grouped_bars(conditions, series, ylabel, title, out_dir, name):
    """Bars per condition, one per series: series is a list of (label, values)."""
    fig, ax = plt.subplots(figsize=(max(6, 0.45 * len(conditions) + 2), 4))
    width = 0.8 / len(series)
    for k, (label, values) in enumerate(series):
        shown = [i for i, v in enumerate(values) if v == v]  # no bar for a condition without trials
        ax.bar([i + (k - (len(series) - 1) / 2) * width for i in shown], [values[i] for i in shown], width=width,
               label=label)
    ax.set_xlim(-0.6, len(conditions) - 0.4)
    names_axis(ax, conditions)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend()
    return save(fig, out_dir, name)


def rate(c):
    """The success rate; none (nan, not drawn) for a condition with no trial yet."""
    return c["successes"] / c["trials"] if c["trials"] else float("nan")


def paper_beside_us(conditions, paper, out_dir, name="paper_beside_us", title=None):
    """Fig. 2D style: per condition our success rate with its 95 % Wilson interval, and the paper's k of n."""
    fig, ax = plt.subplots(figsize=(max(7, 0.5 * len(conditions) + 2), 4.5))
    x = list(range(len(conditions)))
    ours = [rate(c) for c in conditions]
    low = [rate(c) - c["success_interval"]["lower"] for c in conditions]
    high = [c["success_interval"]["upper"] - rate(c) for c in conditions]
    ax.bar(x, ours, yerr=[low, high], color="#55a868", capsize=3, label="ours (95 % interval)")
    px = [i for i, c in enumerate(conditions) if c["name"] in paper]
    ax.scatter(px, [paper[conditions[i]["name"]][0] / paper[conditions[i]["name"]][1] for i in px], color="black",
               marker="_", s=400, linewidths=3, zorder=3, label="the paper (k of 5)")
    for i in px:
        k, n = paper[conditions[i]["name"]]
        ax.annotate(f"{k}/{n}", (i, k / n), textcoords="offset points", xytext=(0, 5), ha="center", fontsize=7)
    names_axis(ax, conditions)
    ax.set_ylim(0, 1.1)
    ax.set_ylabel("success rate")
    ax.set_title(title or "Success per condition: the paper beside us (Fig. 2D, 6H)")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1, 1))
    return save(fig, out_dir, name)


def success_figure(conditions, out_dir):
    fig, ax = plt.subplots(figsize=(max(6, 0.45 * len(conditions) + 2), 4.5))
    x = list(range(len(conditions)))
    ok = [rate(c) for c in conditions]
    ax.bar(x, ok, color="#55a868", label="success")
    bottom = ok[:]
    for kind, colour in FAILURE_COLOURS.items():
        share = [c["failures"].get(kind, 0) / max(1, c["trials"]) for c in conditions]
        if any(share):
            ax.bar(x, share, bottom=bottom, color=colour, label=kind)
            bottom = [b + s for b, s in zip(bottom, share)]
    names_axis(ax, conditions)
    ax.set_ylabel("share of trials")
    ax.set_ylim(0, 1.05)
    ax.set_title("Success and failure kinds per condition (Fig. 2D-F)")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1, 1))
    return save(fig, out_dir, "success")


def wall_figure(trials, out_dir):
    """The heading relative to the wall over time, with the window rule's tolerance."""
    wall = [t for t in trials if R.is_wall(t)]
    if not wall:
        return None
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for t in wall:
        trace, dt = R.wall(t, "trace"), R.wall(t, "trace_period_s")
        ax.plot([k * dt for k in range(len(trace))], [abs(v) for v in trace],
                color="#c44e52" if R.get(t, "ball") == "rigid" else "#4c72b0", alpha=0.6)
    tolerance, window = R.wall(wall[0], "tolerance_deg"), R.wall(wall[0], "window_s")
    ax.axhline(tolerance, color="gray", linestyle=":", label=f"parallel: the {window:g} s mean within {tolerance:g} degrees")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("|yaw to the wall| (degrees)")
    ax.set_title("Robot heading relative to the wall (blue: soft ball, red: rigid)")
    ax.legend(fontsize=8)
    return save(fig, out_dir, "wall")


def value(x):
    """A summary's number; a mean over no trial (JSON null) is not drawn."""
    return float("nan") if x is None else x


def standard_figures(conditions, trials, out_dir, speed_band):
    """Fig. 1E, 2C-G, 6F-H from a sweep's conditions and trials."""
    figures = [("Success and failure kinds (Fig. 2D-F)", success_figure(conditions, out_dir))]
    sp = [c["speed_cm_per_s"] for c in conditions]
    figures.append(("Speed of successful trials (Fig. 2C)", bar_figure(
        conditions, [value(s["mean"]) for s in sp], [value(s["std"]) for s in sp], "cm/s",
        "Mean speed of successful trials (band: the paper's range)", out_dir, "speed", band=speed_band)))
    cot = [c["cost_of_transport"] for c in conditions]
    figures.append(("Cost of transport (Fig. 2G)", bar_figure(
        conditions, [value(s["mean"]) for s in cot], [value(s["std"]) for s in cot], "COT", "Cost of transport", out_dir,
        "cost_of_transport")))
    figures.append(("Support patterns (Fig. 1E)", grouped_bars(
        conditions, [("tripod", [value(c["tripod_share"]["mean"]) for c in conditions]),
                     ("atypical tripod", [value(c["atypical_tripod_share"]["mean"]) for c in conditions])],
        "share of control steps", "Support patterns (Fig. 1E)", out_dir, "support")))
    figures.append(("ROC activation (Fig. 6F-G)", grouped_bars(
        conditions, [("roll", [value(c["roll_activation_percent"]["mean"]) for c in conditions]),
                     ("pitch", [value(c["pitch_activation_percent"]["mean"]) for c in conditions])],
        "% of control steps", "ROC activation (Fig. 6F-G)", out_dir, "activation")))
    wall = wall_figure(trials, out_dir)
    if wall:
        figures.append(("Heading relative to the wall (Fig. 6H)", wall))
    return figures


def claims_figure(claims, out_dir):
    """The verdicts at a glance: one row per claim, coloured by verdict."""
    rows = [[str(c["number"]), c["figure"], c["statement"] if len(c["statement"]) < 95 else c["statement"][:92] + "...",
             c["verdict"]] for c in claims["claims"]]
    fig, ax = plt.subplots(figsize=(12, 0.24 * len(rows) + 0.4))
    ax.axis("off")
    table = ax.table(cellText=rows, colLabels=["#", "figure", "the paper's claim", "verdict"], loc="center",
                     cellLoc="left", colWidths=[0.03, 0.08, 0.72, 0.17])
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    for k, c in enumerate(claims["claims"], start=1):
        for col in range(4):
            table[k, col].set_facecolor(VERDICT_COLOURS.get(c["verdict"], "white"))
    ax.set_title("The paper's claims, judged on this run's trials (claims.json)", fontsize=10)
    return save(fig, out_dir, "claims")


def loads_figure(conditions, trials, out_dir):
    """Fig. 3: vertical loads of the leg pairs (front on the ground, middle and hind on the ball)."""
    series = [("front pair on the ground", per_condition(conditions, trials, lambda t: R.role_sum(t, "ground_load_n", "front"), empty=float("nan"))),
              ("middle pair on the ball", per_condition(conditions, trials, lambda t: R.role_sum(t, "ball_load_n", "middle"), empty=float("nan"))),
              ("hind pair on the ball", per_condition(conditions, trials, lambda t: R.role_sum(t, "ball_load_n", "hind"), empty=float("nan")))]
    return grouped_bars(conditions, series, "mean vertical load, N",
                        "Vertical loads of the leg pairs (Fig. 3; the paper: hind > middle on the ball)", out_dir, "loads")


def slip_figure(conditions, trials, out_dir):
    def per_foot_cm(t, role):
        legs = R.leg_names(t, role)
        pair = R.leg_sum(t, "slip_speed_mps", legs)
        return None if pair is None else 100.0 * pair / len(legs)
    series = [("front feet on the ground", per_condition(conditions, trials, lambda t: per_foot_cm(t, "front"), empty=float("nan"))),
              ("hind feet on the ball", per_condition(conditions, trials, lambda t: per_foot_cm(t, "hind"), empty=float("nan")))]
    return grouped_bars(conditions, series, "mean slip speed per foot, cm/s",
                        "Slip of the feet (Fig. 3: hind-leg slip on the rigid ball)", out_dir, "slip")


def swing_load_figure(conditions, trials, out_dir):
    """Whether a front foot unloads when the controller swings it (no bar where no trial swung)."""
    def per_foot(field):
        def of(t):
            front = R.leg_names(t, "front")
            pair = R.leg_sum(t, field, front)
            return None if pair is None else pair / len(front)
        return of
    series = [(label, per_condition(conditions, trials, per_foot(field), empty=float("nan")))
              for label, field in (("front foot, commanded swing", "support_load_in_swing_n"),
                                   ("front foot, commanded stance", "support_load_in_stance_n"))]
    return grouped_bars(conditions, series, "mean load on the ground per front foot, N",
                        "Does a swung front foot lift? (a foot that lifts carries little in swing)", out_dir, "swing_loads")


def histogram_share(trials, axis):
    """Summed roll or pitch histogram of these trials, as shares, and the bins' centres."""
    counts, low, width = None, None, None
    for t in trials:
        low, width = R.get(t, "histogram_low_deg"), R.get(t, "histogram_bin_deg")
        h = R.get(t, "histogram_" + axis)
        counts = h if counts is None else [a + b for a, b in zip(counts, h)]
    if not counts or not sum(counts):
        return None, None
    total = sum(counts)
    return [low + width * (k + 0.5) for k in range(len(counts))], [c / total for c in counts]


def orientation_figure(trials, wall_trials, out_dir):
    """The supporting information's roll and pitch distributions per condition."""
    panels = list(PANELS) + (["wall"] if wall_trials else [])
    fig, axes = plt.subplots(2, len(panels), figsize=(3.2 * len(panels), 5.5), sharey="row")
    for col, panel in enumerate(panels):
        for row, axis in enumerate(("roll", "pitch")):
            ax = axes[row][col]
            groups = ([(s, [t for t in trials if R.get(t, "condition_name") == f"{panel}/{s}"]) for s in SETUPS]
                      if panel != "wall" else [(b, [t for t in wall_trials if R.get(t, "ball") == b]) for b in ("soft", "rigid")])
            for label, these in groups:
                centres, shares = histogram_share(these, axis)
                if centres:
                    ax.plot(centres, shares, label=label)
            ax.set_title(f"{panel}: {axis}", fontsize=9)
            ax.set_xlabel(f"{axis} (degrees)", fontsize=8)
            if col == 0:
                ax.set_ylabel("share of control steps")
    axes[0][0].legend(fontsize=6)
    if wall_trials:
        axes[0][-1].legend(fontsize=6)
    fig.suptitle("Roll and pitch distributions per condition (supporting information)")
    fig.tight_layout()
    return save(fig, out_dir, "orientation_histograms")


def wall_activity_figure(trials, wall_trials, out_dir):
    """Fig. 6C, F, G: ROC activity on open ground and at the wall (FL+SM/LCPG+ROC)."""
    def open_ground(terrain, axis):
        return 100 * mean([R.get(t, axis + "_activation") for t in trials
                           if R.get(t, "terrain") == terrain and R.get(t, "condition_name").endswith("FL+SM/LCPG+ROC")])

    def at_wall(phase, axis):
        return 100 * mean([R.wall_activity(t, phase, axis) for t in wall_trials])

    groups = [("flat", lambda a: open_ground("flat", a)), ("uneven", lambda a: open_ground("uneven", a)),
              ("wall, before contact", lambda a: at_wall("before", a)),
              ("wall, after contact", lambda a: at_wall("after", a))]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for k, axis in enumerate(("roll", "pitch")):
        ax.bar([i + (k - 0.5) * 0.4 for i in range(len(groups))], [g[1](axis) for g in groups], width=0.4, label=axis)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([g[0] for g in groups])
    ax.set_ylabel("% of control steps")
    ax.set_title("Roll and pitch control activity, FL+SM/LCPG+ROC (Fig. 6C, F, G)")
    ax.legend()
    return save(fig, out_dir, "wall_activity")


def faults_figure(summary, trials, out_dir):
    """Success and ball distance against each fault, LCPG and LCPG+ROC."""
    faults = []
    for c in summary["conditions"]:
        fault = c["name"].split("/", 1)[1]
        if fault not in faults:
            faults.append(fault)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(max(7, 0.55 * len(faults) + 2), 6), sharex=True)
    for k, controller in enumerate(("LCPG", "LCPG+ROC")):
        shift = [i + (k - 0.5) * 0.4 for i in range(len(faults))]
        rates, distances = [], []
        for fault in faults:
            name = f"{controller}/{fault}"
            c = next((c for c in summary["conditions"] if c["name"] == name), None)
            rates.append(100 * rate(c) if c else 0)
            distances.append(mean([R.get(t, "ball_distance_m") for t in trials if R.get(t, "condition_name") == name]))
        top.bar(shift, rates, width=0.4, label=controller)
        bottom.bar(shift, distances, width=0.4, label=controller)
    top.set_ylabel("success, %")
    top.set_ylim(0, 105)
    bottom.set_ylabel("mean ball distance, m")
    bottom.set_xticks(range(len(faults)))
    bottom.set_xticklabels(faults, rotation=45, ha="right", fontsize=8)
    top.legend()
    top.set_title(f"Faults on the default condition ({summary['conditions'][0]['trials']} trials each)")
    return save(fig, out_dir, "faults")


def tornado_figure(sens, out_dir):
    """Per claim, the change of its headline number when each parameter is at -30 % and +30 %."""
    claims = sens["claims"]
    fig, axes = plt.subplots(len(claims), 1, figsize=(9, 2.2 * len(claims)))
    for ax, c in zip(axes if len(claims) > 1 else [axes], claims):
        nominal = c["nominal"]["estimate"]
        by_parameter = {}
        for v in c["variations"]:
            change = (v["estimate"] - nominal) if v["estimate"] is not None and nominal is not None else 0.0
            by_parameter.setdefault(v["parameter"], []).append((v["level"], change))
        ranked = sorted(by_parameter.items(), key=lambda kv: -max(abs(ch) for _, ch in kv[1]))[:8]
        for row, (parameter, changes) in enumerate(ranked):
            for level, change in changes:
                ax.barh(row, change, color="#4c72b0" if level.startswith("-") else "#dd8452", alpha=0.8)
        ax.set_yticks(range(len(ranked)))
        ax.set_yticklabels([p.replace("world.", "") for p, _ in ranked], fontsize=7)
        ax.axvline(0, color="black", linewidth=0.8)
        ax.invert_yaxis()
        survives = "verdict survives every variation" if c["verdict_survives_every_variation"] else "verdict changes"
        ax.set_title(f"{c['number']} {c['id']}: {c['headline']} ({c['unit']}); {survives}", fontsize=8)
    fig.suptitle(f"Sensitivity: change of each claim's number, blue -30 %, orange +30 % "
                 f"({sens['trials_per_condition']} trials per condition)", fontsize=10)
    fig.tight_layout()
    return save(fig, out_dir, "sensitivity")
