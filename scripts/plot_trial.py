#!/usr/bin/python3
"""Figures of one trial from its timeseries.csv (written by `scarab run`).

Usage: plot_trial.py RUN_DIR [OUT_DIR]
Writes gait.png (contact bars per leg: ground, ball or wall), neural.png
(CPG, PSN drives and motor targets of the first two legs, like the paper's Fig. 5C),
orientation.png (roll, pitch and ROC signals) and distance.png (the
task's distance over time: the ball's, or the body's walking) into OUT_DIR
(default RUN_DIR).
"""
import csv
import os
import sys

import matplotlib
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402



def leg_names(rows):
    """The robot's legs, in its order, from the time series' contact columns."""
    return [name[len("contact."):] for name in rows[0] if name.startswith("contact.")]


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no samples")
    return rows


def col(rows, name, cast=float):
    return [cast(r[name]) for r in rows]


def save(fig, out_dir, name, formats):
    for ext in formats:
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=110)
    plt.close(fig)


def gait_diagram(rows, out_dir, formats, window_s=6.0):
    t = col(rows, "time_s")
    # A window after the start-up, where the gait is steady.
    start = min(4.0, max(0.0, t[-1] - window_s))
    fig, ax = plt.subplots(figsize=(8, 3.2))
    colors = {"ground": "#7a5c3a", "ball": "#d33b2c", "wall": "#8c8c8c"}
    legs = leg_names(rows)
    end = min(t[-1], start + window_s)
    touches_wall = False
    for k, leg in enumerate(legs):
        contact = col(rows, f"contact.{leg}", str)
        touches_wall = touches_wall or any(c == "wall" for ti, c in zip(t, contact) if start <= ti <= end)
        run_start, run_kind = None, None
        for i, (ti, c) in enumerate(zip(t, contact)):
            kind = c if c != "none" else None
            if kind != run_kind:
                if run_kind and run_start is not None:
                    ax.barh(k, ti - run_start, left=run_start, height=0.7, color=colors[run_kind])
                run_start, run_kind = ti, kind
        if run_kind:
            ax.barh(k, t[-1] - run_start, left=run_start, height=0.7, color=colors[run_kind])
    ax.set_yticks(range(len(legs)))
    ax.set_yticklabels(legs)
    ax.invert_yaxis()
    ax.set_xlim(start, end)
    ax.set_xlabel("time (s)")
    wall = ", grey: on the wall" if touches_wall else ""
    ax.set_title(f"Gait: contact bars (brown: foot on the ground, red: on the ball{wall})")
    save(fig, out_dir, "gait", formats)


def neural_traces(rows, out_dir, formats, window_s=3.0):
    t = col(rows, "time_s")
    start = min(4.0, max(0.0, t[-1] - window_s))
    idx = [i for i, ti in enumerate(t) if start <= ti <= start + window_s]
    tw = [t[i] for i in idx]
    fig, axes = plt.subplots(4, 1, figsize=(8, 8), sharex=True)
    shown = leg_names(rows)[:2]  # ALPHA: L1 (front) and L2 (middle)
    for leg, style in zip(shown, ("-", "--")):
        for sig, ax, label in (("cpg0", axes[0], "CPG o0"), ("P11", axes[1], "PSN P11 (BC drive)"),
                               ("P12", axes[1], "PSN P12 (lift drive)")):
            v = col(rows, f"{leg}.{sig}")
            ax.plot(tw, [v[i] for i in idx], style, label=f"{leg} {label}")
        for joint, ax in (("BC", axes[2]), ("CF", axes[3]), ("FT", axes[3])):
            v = col(rows, f"target.{leg}.{joint}")
            ax.plot(tw, [v[i] for i in idx], style, label=f"{leg} {joint}")
    axes[0].set_ylabel("CPG")
    axes[1].set_ylabel("PFN")
    axes[2].set_ylabel("BC target (rad)")
    axes[3].set_ylabel("CF, FT target (rad)")
    axes[3].set_xlabel("time (s)")
    for ax in axes:
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle("CPG, pattern formation network and motor neurons (" + ", ".join(shown) + ")")
    save(fig, out_dir, "neural", formats)


def orientation(rows, out_dir, formats):
    t = col(rows, "time_s")
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    axes[0].plot(t, col(rows, "roll_deg"), label="roll")
    axes[0].plot(t, col(rows, "pitch_deg"), label="pitch")
    axes[0].set_ylabel("degrees")
    axes[0].legend()
    axes[1].plot(t, col(rows, "m_L"), label="m_L")
    axes[1].plot(t, col(rows, "m_R"), label="m_R")
    axes[1].fill_between(t, 0, col(rows, "roll_inhibition"), alpha=0.2, label="middle/hind inhibited")
    axes[1].set_ylabel("roll control")
    axes[1].legend()
    axes[2].plot(t, col(rows, "sf_F"), label="sf_F (front BC)")
    axes[2].plot(t, col(rows, "sf_B"), label="sf_B (middle, hind BC)")
    axes[2].set_ylabel("pitch control")
    axes[2].set_xlabel("time (s)")
    axes[2].legend()
    fig.suptitle("Orientation and robot orientation control")
    save(fig, out_dir, "orientation", formats)


def task_of(run_dir):
    """The run's task (config.yaml's task: rolling or walking)."""
    path = os.path.join(run_dir, "config.yaml")
    if not os.path.exists(path):
        return "rolling"
    with open(path) as f:
        return (yaml.safe_load(f) or {}).get("task", "rolling")


def distance(rows, out_dir, formats, task="rolling"):
    t = col(rows, "time_s")
    fig, ax = plt.subplots(figsize=(8, 3))
    walking = task == "walking"
    ax.plot(t, col(rows, "body_distance_m" if walking else "ball_distance_m"))
    ax.axhline(3.0, color="gray", linestyle=":", label="success (3 m)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("body travel forward (m)" if walking else "ball distance (m)")
    ax.legend()
    save(fig, out_dir, "distance", formats)


def main(argv):
    if len(argv) < 2:
        raise SystemExit(__doc__)
    run_dir = argv[1]
    out_dir = argv[2] if len(argv) > 2 else run_dir
    formats = argv[3].split(",") if len(argv) > 3 else ["png"]
    rows = load(os.path.join(run_dir, "timeseries.csv"))
    os.makedirs(out_dir, exist_ok=True)
    gait_diagram(rows, out_dir, formats)
    neural_traces(rows, out_dir, formats)
    orientation(rows, out_dir, formats)
    distance(rows, out_dir, formats, task_of(run_dir))


if __name__ == "__main__":
    main(sys.argv)
