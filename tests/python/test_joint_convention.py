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
    assert name == "CF+0.20"
    for leg in base.leg_specs:
        for joint in joint_convention.JOINTS:
            before = getattr(getattr(base.robot.joints, leg["name"]), joint).drawn_rad
            after = getattr(getattr(s.robot.joints, leg["name"]), joint).drawn_rad
            moved = leg["role"] in ("middle", "hind") and joint == "CF"
            assert after == pytest.approx(before + 0.2 if moved else before, abs=1e-12)


def test_the_zero_offset_is_the_trial_of_the_robot_file():
    _, points = grid_of(["--grid", "CF=0", "--grid", "FT=0"])
    (_, s), = points
    assert scarab.run(s, seed=1001).record["ball_distance_m"] == scarab.run(scarab.Scenario(), seed=1001).record["ball_distance_m"]


def test_a_drawn_angle_outside_the_limits_is_listed_and_not_run():
    # The middle CF's upper limit is -0.0153 rad; H1 draws it at -0.4.
    _, points = grid_of(["--roles", "middle", "--grid", "CF=0.5", "--also", "trial.initial_pitch_deg=45,50"])
    assert [name for name, _ in points] == ["CF+0.50 trial.initial_pitch_deg=45", "CF+0.50 trial.initial_pitch_deg=50"]
    assert all(isinstance(reason, str) and reason.startswith("outside the joint's limits") for _, reason in points)


def test_a_vector_axis_takes_its_values_by_semicolons():
    args, points = grid_of(["--grid", "CF=0", "--also", "robot.missing_mass.pos_m=[-0.1, 0, 0.3];[0.1, 0, 0.3]"])
    assert [name for name, _ in points] == ["CF+0.00 robot.missing_mass.pos_m=[-0.1, 0, 0.3]",
                                            "CF+0.00 robot.missing_mass.pos_m=[0.1, 0, 0.3]"]
    assert [list(s.robot.missing_mass.pos_m) for _, s in points] == [[-0.1, 0, 0.3], [0.1, 0, 0.3]]


def test_the_command_prints_a_row_per_variant_and_the_best(tmp_path, capsys):
    argv = ["--roles", "middle", "--grid", "FT=0,0.5", "--trials", "1", "--out", str(tmp_path / "sweep"),
            "--jobs", "1", "--set", "trial.time_limit_s=0.5"]
    assert joint_convention.main(argv) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("middle legs, offsets from H1's drawn angles (rad); seeds 1001-1001")
    assert out[2].startswith("FT+0.00  0/1  ball ") and out[2].endswith("1 timeout")
    assert "on the ground front " in out[2] and ", middle " in out[2] and ", hind " in out[2]
    assert out[3].startswith("FT+0.50  0/1  ball ")
    assert out[4].startswith("most successes: 0/1 (FT+0.00) of 2 variants run")


@pytest.mark.parametrize("argv, message", [
    (["--grid", "KNEE=0.1"], "expected JOINT=OFFSET"),
    (["--grid", "CF=a"], "must be numbers"),
    (["--grid", "CF=nan"], "must be finite"),
    (["--grid", "CF=0", "--grid", "CF=0.1"], "one or two different joints"),
    (["--also", "seed=1,2"], "this script's own"),
    (["--trials", "0"], "--trials must be at least 1"),
])
def test_bad_arguments_are_refused_in_one_line_with_exit_2(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_:
        joint_convention.parse(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("joint_convention: ") and message in err


@pytest.mark.parametrize("argv, message", [
    (["--roles", "tail"], "no leg of role tail (allowed: front, hind, middle)"),
    (["--also", "trial.initial_pitch_deg=95"], "trial.initial_pitch_deg"),
    (["--set", "trial.nonsense=1"], "trial.nonsense"),
])
def test_bad_values_are_refused_in_one_line_with_exit_2(argv, message, tmp_path, capsys):
    assert joint_convention.main(argv + ["--out", str(tmp_path / "sweep"), "--trials", "1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("joint_convention: ") and message in err
