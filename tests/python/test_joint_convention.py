"""scripts/joint_convention.py: the default condition with the lab's model
drawn at other servo angles (docs/results/figure2-fresh-seeds.md)."""
import os
import sys

import pytest

import scarab

SOURCE = os.path.abspath(os.environ.get("SCARAB_SOURCE_DIR", "."))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import joint_convention  # noqa: E402  (the script, imported as a module)


def grid_of(argv):
    args = joint_convention.parse(argv)
    return args, list(joint_convention.variants(joint_convention.base_scenario(args), args))


def test_an_offset_moves_the_drawn_angle_of_every_leg_of_the_roles_and_nothing_else():
    args, points = grid_of(["--roles", "middle,hind", "--grid", "CF=0.2"])
    (name, s), = points
    base = joint_convention.base_scenario(args)
    assert name == "CF+0.2"
    for leg in base.leg_specs:
        for joint in joint_convention.JOINTS:
            before = getattr(getattr(base.robot.joints, leg["name"]), joint)
            after = getattr(getattr(s.robot.joints, leg["name"]), joint)
            moved = leg["role"] in ("middle", "hind") and joint == "CF"
            assert after.drawn_rad == pytest.approx(before.drawn_rad + 0.2 if moved else before.drawn_rad, abs=1e-12)
            assert (after.min_rad, after.max_rad) == (before.min_rad, before.max_rad)
    assert s.to_dict()["trial"] == base.to_dict()["trial"] and s.to_dict()["controller"] == base.to_dict()["controller"]


def test_an_axis_may_name_its_own_roles_and_the_same_joint_moves_on_two_axes():
    args, points = grid_of(["--roles", "middle,hind", "--grid", "front:CF=0.1", "--grid", "CF=-0.2"])
    (name, s), = points
    assert name == "front:CF+0.1 CF-0.2"
    base = joint_convention.base_scenario(args)
    for leg in base.leg_specs:
        before = getattr(base.robot.joints, leg["name"]).CF.drawn_rad
        moved = 0.1 if leg["role"] == "front" else -0.2
        assert getattr(s.robot.joints, leg["name"]).CF.drawn_rad == pytest.approx(before + moved, abs=1e-12)


def test_an_axis_of_other_roles_is_named_by_them_and_moves_only_their_legs():
    args, ((name, s),) = grid_of(["--roles", "hind", "--grid", "front,middle:CF=0.1", "--grid", "middle,hind:FT=0.05"])
    assert name == "front,middle:CF+0.1 middle,hind:FT+0.05"
    base = joint_convention.base_scenario(args)
    for leg in base.leg_specs:
        before, after = getattr(base.robot.joints, leg["name"]), getattr(s.robot.joints, leg["name"])
        assert after.CF.drawn_rad == pytest.approx(before.CF.drawn_rad + (0.1 if leg["role"] != "hind" else 0), abs=1e-12)
        assert after.FT.drawn_rad == pytest.approx(before.FT.drawn_rad + (0.05 if leg["role"] != "front" else 0), abs=1e-12)
        assert after.BC.drawn_rad == before.BC.drawn_rad
    # Roles equal to --roles, in any order, are left out of the name.
    _, ((name, _),) = grid_of(["--grid", "hind,middle:CF=0.1"])
    assert name == "CF+0.1"


def test_four_axes_give_every_combination_each_moving_its_own_joint_of_its_own_legs():
    # CF and FT on both groups at once: 2 x 2 x 1 x 2 points, in the order the axes are given.
    args, points = grid_of(["--grid", "front:CF=0,0.2", "--grid", "front:FT=-0.4,0", "--grid", "middle,hind:CF=-0.2",
                            "--grid", "middle,hind:FT=0,0.4"])
    assert [name for name, _ in points] == [f"front:CF+{cf} front:FT{ft} CF-0.2 FT+{mh_ft}"
                                            for cf in ("0.0", "0.2") for ft in ("-0.4", "+0.0") for mh_ft in ("0.0", "0.4")]
    base = joint_convention.base_scenario(args)
    name, s = points[-1]
    assert name == "front:CF+0.2 front:FT+0.0 CF-0.2 FT+0.4"
    for leg in base.leg_specs:
        before, after = getattr(base.robot.joints, leg["name"]), getattr(s.robot.joints, leg["name"])
        front = leg["role"] == "front"
        assert after.CF.drawn_rad == pytest.approx(before.CF.drawn_rad + (0.2 if front else -0.2), abs=1e-12)
        assert after.FT.drawn_rad == pytest.approx(before.FT.drawn_rad + (0 if front else 0.4), abs=1e-12)
        assert after.BC.drawn_rad == before.BC.drawn_rad


def test_the_limits_are_each_axis_legs():
    # The front CF has room above H1's drawn angle that the middle CF has not.
    _, ((_, front),) = grid_of(["--grid", "front:CF=0.5"])
    _, ((_, middle),) = grid_of(["--grid", "CF=0.5"])
    assert not isinstance(front, str)
    assert isinstance(middle, str) and "(L2.CF drawn at " in middle


def test_an_axis_with_its_own_roles_needs_no_leg_of_the_default_roles():
    quadruped = os.path.join(SOURCE, "configs", "robots", "alpha-quadruped.yaml")  # front and hind legs only
    _, points = grid_of(["--robot", quadruped, "--grid", "front:CF=0", "--grid", "hind:CF=0"])
    assert [name for name, _ in points] == ["front:CF+0.0 hind:CF+0.0"]


def test_the_zero_offset_is_the_trial_of_the_robot_file():
    _, points = grid_of(["--grid", "CF=0", "--grid", "FT=0"])
    (_, s), = points
    shifted, default = scarab.run(s, seed=1001).record, scarab.run(scarab.Scenario(), seed=1001).record
    for record in (shifted, default):
        del record["wall_time_s"]
    assert shifted == default


def test_a_drawn_angle_outside_the_limits_is_listed_and_not_run():
    base = scarab.Scenario()
    middle_cf = base.robot.joints.L2.CF
    beyond = middle_cf.max_rad - middle_cf.drawn_rad + 0.01  # just above the upper limit
    _, points = grid_of(["--roles", "middle", "--grid", f"CF={beyond!r}", "--also", "trial.initial_pitch_deg=45,50"])
    assert [name.split()[1] for name, _ in points] == ["trial.initial_pitch_deg=45", "trial.initial_pitch_deg=50"]
    for _, reason in points:
        assert isinstance(reason, str) and reason.startswith("outside the joint's limits (L2.CF drawn at ")
        assert f"limits {middle_cf.min_rad:.4f}..{middle_cf.max_rad:.4f}" in reason


def test_the_limits_checked_are_those_after_the_points_other_settings():
    base = scarab.Scenario()
    middle_cf = base.robot.joints.L2.CF
    beyond = middle_cf.max_rad - middle_cf.drawn_rad + 0.01  # outside the robot file's upper limit
    widened = f"robot.joints.{{leg}}.CF.max_rad={middle_cf.max_rad + 0.005!r},{middle_cf.max_rad + 0.02!r}"
    args = joint_convention.parse(["--roles", "middle", "--grid", f"CF={beyond!r}", "--also", widened.format(leg="L2")])
    args.also.append(("robot.joints.R2.CF.max_rad", args.also[0][1]))  # R2 alike (a second axis, the same values)
    points = list(joint_convention.variants(joint_convention.base_scenario(args), args))
    # Only where both middle CFs' limits were widened past the drawn angle does the variant run.
    runs = [not isinstance(s, str) for _, s in points]
    assert runs == [False, False, False, True]


def test_offsets_are_named_exactly():
    _, points = grid_of(["--roles", "middle", "--grid", "FT=0.1234567,0.1234568,-0.05"])
    assert [name for name, _ in points] == ["FT+0.1234567", "FT+0.1234568", "FT-0.05"]


def test_a_vector_axis_takes_its_values_by_semicolons_or_alone():
    _, points = grid_of(["--grid", "CF=0", "--also", "robot.missing_mass.pos_m=[-0.1, 0, 0.3];[0.1, 0, 0.3]"])
    assert [name for name, _ in points] == ["CF+0.0 robot.missing_mass.pos_m=[-0.1, 0, 0.3]",
                                            "CF+0.0 robot.missing_mass.pos_m=[0.1, 0, 0.3]"]
    assert [list(s.robot.missing_mass.pos_m) for _, s in points] == [[-0.1, 0, 0.3], [0.1, 0, 0.3]]
    _, (point,) = grid_of(["--grid", "CF=0", "--also", "robot.missing_mass.pos_m=[0.05, 0, 0.3]"])
    assert list(point[1].robot.missing_mass.pos_m) == [0.05, 0, 0.3]


def record(success, failure, seed=1, ball=(0.0, 0.0), ground=(10.0, 0.0, 0.0, 10.0, 0.0, 0.0), distance=0.5, end=2.0):
    legs = ("L1", "L2", "L3", "R1", "R2", "R3")
    return {"success": success, "failure": failure, "seed": seed, "ball_distance_m": distance, "duration_s": end,
            "mean_speed_mps": 0.15, "ball_load_n": dict(zip(legs, (0.0, ball[0], ball[1], 0.0, ball[0], ball[1]))),
            "ground_load_n": dict(zip(legs, ground))}


def test_a_row_gives_the_medians_over_the_trials_and_the_ground_load_per_role():
    roles = {"front": ["L1", "R1"], "middle": ["L2", "R2"], "hind": ["L3", "R3"]}
    records = [record(False, "fell_off_pitch", ball=(1.0, 2.0), distance=0.2, end=1.0),
               record(False, "fell_sideways", ball=(2.0, 2.0), ground=(12.0, 1.0, 0.0, 12.0, 1.0, 0.0), distance=0.4, end=2.0),
               record(True, None, ball=(3.0, 3.0), ground=(20.0, 5.0, 2.0, 20.0, 5.0, 2.0), distance=3.0, end=9.0),
               record(False, "fell_off_pitch", ball=(0.0, 0.0), distance=0.3, end=1.5)]
    m = joint_convention.medians(records, roles)
    assert m["ball_distance_m"] == pytest.approx(0.35) and m["end_s"] == pytest.approx(1.75)
    assert m["on_object_n"] == pytest.approx(7.0)  # sums 6, 8, 12, 0
    assert m["on_ground_n"] == pytest.approx({"front": 22.0, "middle": 1.0, "hind": 0.0})
    line = joint_convention.summary_line("CF+0.0", records, roles)
    assert line == ("CF+0.0  1/4  ball 0.35 m  end 1.8 s  on the object 7.0 N  on the ground front 22.0, middle 1.0, hind 0.0 N"
                    "  2 fell_off_pitch, 1 fell_sideways")


def test_failures_are_listed_most_frequent_first_and_ties_by_name_whatever_their_order():
    records = [record(False, "lost_ball"), record(False, "fell_sideways"), record(False, "fell_off_pitch"),
               record(False, "fell_off_pitch"), record(True, None)]
    assert joint_convention.failures_text(records) == "2 fell_off_pitch, 1 fell_sideways, 1 lost_ball"
    assert joint_convention.failures_text(records[::-1]) == "2 fell_off_pitch, 1 fell_sideways, 1 lost_ball"
    assert joint_convention.failures_text([record(True, None)]) == "-"


def test_the_best_line_names_every_tied_variant_or_that_none_succeeded():
    one = [record(True, None, seed=1), record(False, "lost_ball", seed=2)]
    none = [record(False, "lost_ball", seed=1), record(False, "lost_ball", seed=2)]
    assert joint_convention.best_text({"a": none, "b": none}) == "no variant succeeded (2 run)"
    assert joint_convention.best_text({"a": one, "b": none, "c": one}) == "most successes: 1 of 2 in a; c (3 variants run)"
    assert joint_convention.successes_text({"a": one, "b": none}) == ["success: a seed 1 at 15 cm/s"]


def test_the_command_prints_a_row_per_variant_and_counts_only_this_runs_seeds(tmp_path, capsys):
    argv = ["--roles", "middle", "--grid", "FT=0,0.5", "--out", str(tmp_path / "sweep"), "--jobs", "1",
            "--set", "trial.time_limit_s=0.5"]
    assert joint_convention.main(argv + ["--trials", "2"]) == 0
    capsys.readouterr()
    assert joint_convention.main(argv + ["--trials", "1"]) == 0  # resumes: nothing runs, one seed is counted
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("offsets from H1's drawn angles (rad) of middle FT; seeds 1001-1001")
    assert out[2].startswith("FT+0.0  0/1  ball ") and out[2].endswith("1 timeout")
    assert "on the ground front " in out[2] and ", middle " in out[2] and ", hind " in out[2]
    assert out[3].startswith("FT+0.5  0/1  ball ")
    assert out[4] == "no variant succeeded (2 run)" and len(out) == 5


def test_the_header_names_each_axis_by_its_roles(tmp_path, capsys):
    argv = ["--grid", "front:CF=0", "--grid", "FT=0", "--out", str(tmp_path / "sweep"), "--jobs", "1",
            "--trials", "1", "--set", "trial.time_limit_s=0.2"]
    assert joint_convention.main(argv) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("offsets from H1's drawn angles (rad) of front CF, middle+hind FT; seeds 1001-1001")
    assert out[2].startswith("front:CF+0.0 FT+0.0  0/1  ")


def assert_refused_in_one_line(capsys, message=""):
    """Bad input: exactly one line on stderr, naming the script, holding `message`."""
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("joint_convention: ") and message in err


@pytest.mark.parametrize("argv, message", [
    (["--grid", "KNEE=0.1"], "expected [ROLES:]JOINT=OFFSET"),
    (["--grid", "CF=a"], "must be numbers"),
    (["--grid", "CF=nan"], "must be finite"),
    (["--grid", "CF=0.1,0.1"], "given twice"),
    (["--grid", "CF=0", "--grid", "CF=0.1"], "two axes move CF of the same legs"),
    (["--grid", "front,middle:CF=0", "--grid", "middle:CF=0.1"], "two axes move CF of the same legs"),
    (["--grid", "front:CF=0", "--grid", "FT=0", "--grid", "front,hind:CF=0.1"], "two axes move CF of the same legs"),
    (["--grid", "front,front:CF=0"], "roles front,front: each role once"),
    (["--grid", "front,:CF=0"], "a role before ':' is empty"),
    (["--grid", ":CF=0"], "a role before ':' is empty"),
    (["--also", "seed=1,2"], "this script's own"),
    (["--also", "trial.initial_pitch_deg=50,50"], "given twice"),
    (["--also", "robot.joints.L2.CF.drawn_rad=0,1"], "the grid's"),
    (["--also", "trial.initial_pitch_deg=50", "--also", "trial.initial_pitch_deg=45"], "each field once"),
    (["--roles", "middle,middle"], "roles middle,middle: each role once"),
    (["--trials", "0"], "--trials 0: at least 1"),
    (["--jobs", "-1"], "--jobs -1: at least 0"),
])
def test_bad_arguments_are_refused_in_one_line_with_exit_2(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_:
        joint_convention.parse(argv)
    assert exit_.value.code == 2
    assert_refused_in_one_line(capsys, message)


@pytest.mark.parametrize("argv, message", [
    (["--roles", "tail"], "--grid CF: roles tail: no leg of role tail (allowed: front, hind, middle)"),
    (["--grid", "tail:CF=0"], "--grid CF: roles tail: no leg of role tail"),
    (["--grid", "front,tail:CF=0"], "roles front,tail: no leg of role tail"),
    (["--also", "trial.initial_pitch_deg=95"], "trial.initial_pitch_deg"),
    (["--set", "trial.nonsense=1"], "trial.nonsense"),
    (["--roles", "middle", "--grid", "CF=2"], "every variant of the grid is outside the joints' limits"),
    (["--roles", "middle", "--grid", "CF=0", "--also", "trial.initial_pitch_deg=50,50.0"],
     "two points of the grid are the same scenario (CF+0.0 trial.initial_pitch_deg=50; CF+0.0 "
     "trial.initial_pitch_deg=50.0)"),
])
def test_bad_values_are_refused_in_one_line_with_exit_2(argv, message, tmp_path, capsys):
    assert joint_convention.main(argv + ["--out", str(tmp_path / "sweep"), "--trials", "1"]) == 2
    assert_refused_in_one_line(capsys, message)


def test_an_output_directory_that_cannot_be_made_is_refused_in_one_line(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    argv = ["--roles", "middle", "--grid", "CF=0", "--trials", "1", "--out", str(blocker / "sweep")]
    assert joint_convention.main(argv) == 2
    assert_refused_in_one_line(capsys)
