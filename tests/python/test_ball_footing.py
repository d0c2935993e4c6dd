"""scripts/ball_footing.py: where the feet stand in a rolling trial, on a
trial made up step by step (every figure known) and on a real one."""
import math
import os
import sys

import numpy as np
import pytest

import scarab

SOURCE = os.path.abspath(os.environ.get("SCARAB_SOURCE_DIR", "."))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import ball_footing  # noqa: E402  (the script, imported as a module)

CODE = {name: k for k, name in enumerate(scarab.foot_contacts)}
G, B, N = CODE["ground"], CODE["ball"], CODE["none"]
R = 0.3  # m: the made-up ball's radius, its centre at (0, 0, R)


class MadeUpTrial:
    """Four control steps of a six-legged robot of 1 kg: the front feet on
    the ground in turn, L2 on the ball's top and R2 at its equator, L3 on
    it all along at 45, 30, 45 and 60 degrees from the top, R3 never on
    the ball."""

    record = {"seed": 7, "failure": None, "duration_s": 4.0, "robot_mass_kg": 1.0,
              "legs": [{"name": n, "role": r} for n, r in
                       (("L1", "front"), ("R1", "front"), ("L2", "middle"), ("R2", "middle"),
                        ("L3", "hind"), ("R3", "hind"))]}
    columns = {
        "contact.L1": [G, G, N, N], "contact.R1": [G, N, N, G],
        "contact.L2": [B, B, N, N], "contact.R2": [B, N, N, N],
        "contact.L3": [B, B, B, B], "contact.R3": [N, N, N, N],
        "ground_load_n.L1": [10, 10, 0, 0], "ground_load_n.R1": [10, 0, 0, 10],
        "ball_load_n.L2": [1, 1, 1, 1],
        "time_s": [0.0, 0.017, 0.033, 0.05],
        "roll_deg": [0.0, 10.0, -2.0, 4.0],
        "yaw_deg": [0.0] * 4,
        "ball_x": [0] * 4, "ball_y": [0] * 4, "ball_z": [R] * 4,
        "foot_x.L2": [0] * 4, "foot_z.L2": [2 * R] * 4,
        "foot_x.R2": [R] * 4, "foot_z.R2": [R] * 4,
        # L3 at 45 degrees from the top, then 30, 45 and 60 (the start: 45).
        "foot_x.L3": [R * math.sin(math.radians(a)) for a in (45, 30, 45, 60)],
        "foot_z.L3": [R + R * math.cos(math.radians(a)) for a in (45, 30, 45, 60)],
    }

    def series(self, name):
        if name in self.columns:
            return np.array(self.columns[name], dtype=float)
        if name.startswith(("ball_load_n.", "ground_load_n.", "foot_")):
            return np.zeros(4)  # nothing where a made-up column is not given
        raise KeyError(name)


def test_every_figure_of_a_made_up_trial():
    row = ball_footing.measure(MadeUpTrial(), gravity_mps2=10.0)
    assert row["how"] == "success" and row["end_s"] == 4.0
    # Front feet down: 2, 1, 0, 1.
    assert row["one_front"] == 0.5 and row["no_front"] == 0.25
    assert row["roll_deg"] == pytest.approx(3.0)
    # The front feet carry 20, 10, 0, 10 N, a mean of the 10 N weight.
    assert row["front_weight_share"] == pytest.approx(1.0)
    assert row["on_ball_n"] == pytest.approx(1.0)
    # Middle: 3 of 8 leg-steps on the ball, at 0, 0 and 90 degrees.
    assert row["middle_on_ball"] == pytest.approx(3 / 8) and row["middle_angle_deg"] == pytest.approx(0.0)
    # At the first step both middle feet are on it, at 0 and 90: the median 45.
    assert row["middle_start_deg"] == pytest.approx(45.0) and row["hind_start_deg"] == pytest.approx(45.0)
    # Hind: 4 of 8, at 45, 30, 45 and 60 degrees: the median 45.
    assert row["hind_on_ball"] == pytest.approx(0.5) and row["hind_angle_deg"] == pytest.approx(45.0)
    # Every foot on the ball sits in the plane along the heading.
    assert row["middle_lateral"] == pytest.approx(0.0) and row["hind_lateral"] == pytest.approx(0.0)
    assert row["middle_start_across_m"] == pytest.approx(0.0) and row["hind_start_across_m"] == pytest.approx(0.0)


def test_a_foot_on_the_balls_side_is_lateral_whatever_the_heading():
    # L3 on the ball's left side at its centre's height, then 30 degrees up
    # from there: lateral 1 and cos(30 degrees); the robot heading along x.
    trial = MadeUpTrial()
    up = math.radians(30)
    trial.columns = dict(trial.columns, **{
        "foot_x.L3": [0.0] * 4, "foot_y.L3": [R, R, R * math.cos(up), R * math.cos(up)],
        "foot_z.L3": [R, R, R + R * math.sin(up), R + R * math.sin(up)]})
    row = ball_footing.measure(trial, gravity_mps2=10.0)
    assert row["hind_lateral"] == pytest.approx(0.5 * (1 + math.cos(up)))  # the median of 1, 1, c, c
    assert row["hind_angle_deg"] == pytest.approx(75.0)  # 90, 90, 60, 60
    assert row["hind_start_across_m"] == pytest.approx(R)  # the first step's: on the side, R across
    # Turned a quarter (yaw 90 degrees), the same foot is in the plane along
    # the heading, and a foot ahead of the ball's centre (along x) is across it.
    trial.columns["yaw_deg"] = [90.0] * 4
    turned = ball_footing.measure(trial, gravity_mps2=10.0)
    assert turned["hind_lateral"] == pytest.approx(0.0, abs=1e-12)
    assert turned["middle_lateral"] == pytest.approx(0.0, abs=1e-12)  # L2 on top, R2 off the ball but for step 0
    trial.columns = dict(trial.columns, **{"foot_y.L3": [0.0] * 4, "foot_x.L3": [R] * 4, "foot_z.L3": [R] * 4})
    assert ball_footing.measure(trial, gravity_mps2=10.0)["hind_lateral"] == pytest.approx(1.0)


def test_a_role_never_on_the_ball_has_no_angle():
    trial = MadeUpTrial()
    trial.columns = dict(trial.columns, **{"contact.L3": [N] * 4})
    row = ball_footing.measure(trial, gravity_mps2=10.0)
    assert row["hind_on_ball"] == 0.0 and math.isnan(row["hind_angle_deg"]) and math.isnan(row["hind_start_deg"])


def test_a_trial_ended_before_its_first_step_has_no_figures():
    class EndedInThePlacement:
        record = dict(MadeUpTrial.record, failure="sim_unstable", duration_s=0.0)

        def series(self, name):
            return np.zeros(0)

    row = ball_footing.measure(EndedInThePlacement(), gravity_mps2=10.0)
    assert row["how"] == "sim_unstable" and row["end_s"] == 0.0 and row["seed"] == 7
    assert all(math.isnan(row[name]) for name, _ in ball_footing.MEASURED if name != "end_s")


def test_a_real_trial_agrees_with_its_record():
    scenario = ball_footing.condition_scenario(ball_footing.parse(["--set", "trial.time_limit_s=1"]))
    trial = scarab.run(scenario, seed=1001)
    record = trial.record
    row = ball_footing.measure(trial, scenario["world.gravity_mps2"])
    assert row["seed"] == 1001 and row["end_s"] == record["duration_s"]
    # The loads are the record's means over the same steps (measures.cpp).
    by_role = ball_footing.legs_by_role(record)
    on_ball = sum(record["ball_load_n"][leg] for role in ("middle", "hind") for leg in by_role[role])
    assert row["on_ball_n"] == pytest.approx(on_ball, abs=1e-9)
    front = sum(record["ground_load_n"][leg] for leg in by_role["front"])
    assert row["front_weight_share"] == pytest.approx(front / (record["robot_mass_kg"] * scenario["world.gravity_mps2"]), abs=1e-9)
    # On seed 1001 the middle and hind feet touch the ball on its side (60-90 degrees from the top).
    for role in ("middle", "hind"):
        assert 0.0 < row[f"{role}_on_ball"] <= 1.0
        assert 60.0 < row[f"{role}_angle_deg"] < 90.0


def test_a_robot_without_middle_legs_has_no_middle_figures():
    scenario = ball_footing.condition_scenario(ball_footing.parse(
        ["--robot", os.path.join(SOURCE, "configs", "robots", "alpha-quadruped.yaml"), "--set", "trial.time_limit_s=0.5"]))
    row = ball_footing.measure(scarab.run(scenario, seed=1001), scenario["world.gravity_mps2"])
    assert all(math.isnan(row[f"middle_{k}"]) for k in ("on_ball", "start_deg", "angle_deg"))
    assert not math.isnan(row["hind_on_ball"])


def test_bad_input_is_refused_in_one_line(capsys):
    assert ball_footing.main(["--seeds", "1-2", "--set", "trial.no_such_field=1"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("ball_footing: ") and err.count("\n") == 1


def test_a_grid_is_every_combination_and_joined_keys_take_one_value():
    axes = [ball_footing.grid_axis("a.x+b.x=1,2"), ball_footing.grid_axis("c=5,6,7")]
    combos = ball_footing.variants(axes)
    assert len(combos) == 6
    assert combos[0] == ("a.x+b.x=1 c=5", ["a.x=1", "b.x=1", "c=5"])
    assert combos[-1] == ("a.x+b.x=2 c=7", ["a.x=2", "b.x=2", "c=7"])


def test_a_grid_runs_each_variant_over_the_seeds(capsys):
    argv = ["--seeds", "1001", "--set", "trial.time_limit_s=0.1", "--grid", "trial.initial_pitch_deg=47,50"]
    assert ball_footing.main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in lines] == ["trial.initial_pitch_deg=47", "trial.initial_pitch_deg=50"]
    assert all("1 " in line.split(";")[0] and "medians: end_s" in line for line in lines)


@pytest.mark.parametrize("grid", ["nothing", "=1,2", "trial.initial_pitch_deg=", "trial.no_such_field=1"])
def test_a_bad_grid_is_refused_in_one_line(grid, capsys):
    assert ball_footing.main(["--seeds", "1", "--grid", grid]) == 2
    err = capsys.readouterr().err
    assert err.startswith("ball_footing: ") and err.count("\n") == 1


def test_samples_stay_in_their_intervals_replay_and_set_joined_keys_alike():
    axes = [ball_footing.sample_axis("a.x+b.x=-1:0.5"), ball_footing.sample_axis("c=10:20")]
    combos = ball_footing.sampled_variants(axes, 50, seed=3)
    assert len(combos) == 50 and combos == ball_footing.sampled_variants(axes, 50, seed=3)
    assert combos != ball_footing.sampled_variants(axes, 50, seed=4)
    for label, settings in combos:
        a, b, c = (float(s.split("=")[1]) for s in settings)
        assert a == b and -1 <= a <= 0.5 and 10 <= c <= 20
        assert label == f"a.x+b.x={settings[0].split('=')[1]} c={settings[2].split('=')[1]}"
    # Uniform, not stuck at a bound: the draws spread over the interval.
    cs = [float(settings[2].split("=")[1]) for _, settings in combos]
    assert min(cs) < 12 and max(cs) > 18


def test_samples_run_each_variant_over_the_seeds(capsys, monkeypatch):
    argv = ["--seeds", "1001-1002", "--set", "trial.time_limit_s=0.1", "--sample", f"{P}=47:50",
            "--samples", "2", "--sample-seed", "9"]
    run_with = []
    real_rows_of = ball_footing.rows_of

    def rows_of(scenario, seeds):
        run_with.append((scenario[P], list(seeds)))
        return real_rows_of(scenario, seeds)

    monkeypatch.setattr(ball_footing, "rows_of", rows_of)
    assert ball_footing.main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2 and all("2 " in line.split(";")[0] and "medians: end_s" in line for line in lines)
    # Each variant ran on both seeds with the value its label prints.
    labels = [float(line.split(":")[0].split("=")[1]) for line in lines]
    assert run_with == [(value, [1001, 1002]) for value in labels]
    assert all(47 <= value <= 50 for value in labels) and labels[0] != labels[1]


P = "trial.initial_pitch_deg"


@pytest.mark.parametrize("argv", [["--sample", f"{P}=50:47"], ["--sample", f"{P}=a:b"], ["--sample", f"{P}=47"],
                                  ["--sample", f"{P}=47:inf"], ["--sample", f"{P}=47:50", "--samples", "0"],
                                  ["--sample", f"{P}=47:50", "--grid", f"{P}=47,50"],
                                  ["--samples", "3"], ["--sample-seed", "3"], ["--reach", "45,15"]])
def test_a_bad_sample_is_refused_in_one_line(argv, capsys):
    assert ball_footing.main(["--seeds", "1"] + argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("ball_footing: ") and err.count("\n") == 1


def medians_row(middle, hind, load):
    return {"seed": 1, "how": "time_limit", "end_s": 0.2, "one_front": 0.0, "no_front": 0.0, "roll_deg": 0.0,
            "front_weight_share": 0.5, "on_ball_n": load, "middle_on_ball": 1.0, "middle_start_deg": middle,
            "middle_angle_deg": middle, "middle_lateral": 0.5, "hind_on_ball": 1.0, "hind_start_deg": hind,
            "hind_angle_deg": hind, "hind_lateral": 0.5, "middle_start_across_m": 0.2, "hind_start_across_m": 0.2}


def test_reach_counts_only_variants_meeting_both_angle_and_load(capsys):
    import io
    results = [("near and heavy", [medians_row(40, 44, 16)]),
               ("near but light", [medians_row(30, 30, 14.9)]),
               ("heavy but the middle far", [medians_row(46, 20, 30)]),
               ("hind off the ball", [medians_row(10, math.nan, 40)])]
    out = io.StringIO()
    ball_footing.print_reach(results, ball_footing.reach_rule("45,15"), out)
    lines = out.getvalue().splitlines()
    assert lines[0].endswith("1 of 4 variants; 3 start with both roles on the ball")
    assert lines[1] == "  meets: near and heavy"
    nearest = lines[lines.index("nearest the top:") + 1]
    assert nearest.endswith("near but light")
    heaviest = lines[lines.index("most load on the ball:") + 1]
    assert heaviest.endswith("hind off the ball")


def test_reach_takes_its_bounds_as_met_and_leaves_an_unloaded_variant_out_of_the_load_ranking():
    import io
    results = [("on the bounds", [medians_row(45.0, 45.0, 15.0)]),
               ("ended in the placement", [medians_row(math.nan, math.nan, math.nan)]),
               ("light", [medians_row(50, 50, 1.0)]), ("heavy", [medians_row(60, 60, 30.0)])]
    out = io.StringIO()
    ball_footing.print_reach(results, ball_footing.reach_rule("45,15"), out)
    lines = out.getvalue().splitlines()
    assert lines[0].endswith("1 of 4 variants; 3 start with both roles on the ball")
    assert lines[1] == "  meets: on the bounds"
    start = lines.index("most load on the ball:") + 1
    assert [line.rsplit(": ", 1)[1] for line in lines[start:]] == ["heavy", "on the bounds", "light"]


@pytest.mark.parametrize("rule", ["45", "a,15", "45,-1", "nan,15"])
def test_a_bad_reach_rule_is_refused_before_any_trial(rule, capsys):
    assert ball_footing.main(["--seeds", "1", "--grid", "trial.initial_pitch_deg=47", "--reach", rule]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("ball_footing: ") and captured.err.count("\n") == 1
