"""The Python module `scarab` (src/python/scarab_module.cpp) against the
command line: the same seed gives the same record and time series, bad
values raise scarab.ConfigError naming the field and its range.

Run by CTest (Python.Module) with PYTHONPATH=build/python and SCARAB_BIN."""
import csv
import json
import os
import subprocess
import tempfile

import numpy as np
import pytest

import scarab

SCARAB = os.path.abspath(os.environ.get("SCARAB_BIN", "build/bin/scarab"))
SOURCE = os.path.abspath(os.environ.get("SCARAB_SOURCE_DIR", "."))
QUADRUPED = os.path.join(SOURCE, "configs", "robots", "alpha-quadruped.yaml")


def cli_trial(args):
    """result.json and timeseries.csv of `scarab run ARGS`."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([SCARAB, "run", *args, "--out", out], check=True, capture_output=True)
        with open(os.path.join(out, "result.json")) as f:
            record = json.load(f)
        with open(os.path.join(out, "timeseries.csv"), newline="") as f:
            rows = list(csv.reader(f))
    return record, rows


def without_wall_time(record):
    return {k: v for k, v in record.items() if k != "wall_time_s"}


@pytest.mark.parametrize("task, extra", [("rolling", []), ("walking", [])])
def test_the_same_seed_gives_the_command_lines_record_and_time_series(task, extra):
    s = scarab.Scenario(task=task)
    s["trial.time_limit_s"] = 2.0
    t = scarab.run(s, seed=1001)
    record, rows = cli_trial(["--task", task, "--seed", "1001", "--set", "trial.time_limit_s=2", *extra])
    assert without_wall_time(t.record) == without_wall_time(record)
    assert t.columns == rows[0]
    assert t.table.shape == (len(rows) - 1, len(rows[0]))
    # The CSV rounds; the table holds the doubles it printed.
    roll = rows[0].index("roll_deg")
    assert np.allclose(t.series("roll_deg"), [float(r[roll]) for r in rows[1:]], atol=1e-4)


def test_the_quadruped_and_the_cylinder_from_python():
    s = scarab.Scenario(robot=QUADRUPED)
    s["world.object"] = "cylinder"
    assert s.legs == ["L1", "L3", "R1", "R3"]
    assert s.robot == "ALPHA-Q"
    t = scarab.run(s, seed=1001)
    assert [leg["name"] for leg in t.record["legs"]] == s.legs
    assert t.record["condition"]["object"] == "cylinder"
    assert "contact.R3" in t.columns and "contact.L2" not in t.columns


def test_a_bad_value_raises_a_config_error_naming_the_field_and_its_range():
    s = scarab.Scenario()
    with pytest.raises(scarab.ConfigError, match=r"trial\.time_limit_s.*allowed"):
        s["trial.time_limit_s"] = -5
    with pytest.raises(scarab.ConfigError, match="world.terrain"):
        s.set("world.terrain", "moon")
    with pytest.raises(scarab.ConfigError):
        scarab.Scenario(task="swimming")
    with pytest.raises(scarab.ConfigError, match="cannot open"):
        scarab.Scenario(robot="/nonexistent/robot.yaml")
    with pytest.raises(KeyError):
        s["no.such.key"]
    with pytest.raises(TypeError):
        s["trial.time_limit_s"] = [1, 2]
    assert issubclass(scarab.ConfigError, ValueError)


def test_fields_list_every_key_with_its_range_and_values_read_back():
    s = scarab.Scenario()
    fields = {f["key"]: f for f in s.fields()}
    mass = fields["world.ball_params.mass_kg"]
    assert mass["kind"] == "number" and mass["max"] == 100.0
    assert fields["world.terrain"]["choices"] == ["flat", "uneven", "wall"]
    assert "controller.roc.k_cf_rad_per_deg" in fields
    s["world.ball_params.mass_kg"] = 3.5
    assert s["world.ball_params.mass_kg"] == 3.5
    assert s.to_dict()["world"]["ball_params"]["mass_kg"] == 3.5


def test_a_scenario_replays_from_its_yaml_and_a_series_is_a_view():
    s = scarab.Scenario()
    s["trial.time_limit_s"] = 1.0
    s.seed = 7
    again = scarab.Scenario.from_yaml(s.to_yaml())
    assert again.to_yaml() == s.to_yaml()
    a, b = scarab.run(s), scarab.run(again)
    assert a.record == b.record
    roll = a.series("roll_deg")
    assert np.shares_memory(roll, a.table)  # no copy per column
    with pytest.raises(KeyError):
        a.series("no_such_column")
    with pytest.raises(scarab.ConfigError, match="malformed YAML"):
        scarab.Scenario.from_yaml("world: [1, 2")


def step_to_the_end(env, action=None):
    steps, total = 0, 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(action)
        steps += 1
        total += reward
        if terminated or truncated:
            return steps, total, obs, info, terminated, truncated


def test_the_environment_without_an_action_is_the_trial():
    s = scarab.Scenario()
    s["trial.time_limit_s"] = 1.5
    env = scarab.Env(s, action="none")
    obs, info = env.reset(seed=1001)
    assert set(obs) == {"orientation_deg", "joint_angles", "contacts", "object_position", "body_position"}
    assert obs["joint_angles"].shape == (18,) and obs["contacts"].shape == (6,)
    steps, total, obs, info, terminated, truncated = step_to_the_end(env)
    record = scarab.run(s, seed=1001).record
    assert env.outcome().record == record  # bit for bit
    assert steps == len(scarab.run(s, seed=1001).series("time_s"))
    assert total == pytest.approx(record["ball_distance_m"], abs=1e-12)  # rewards sum to the distance
    assert terminated != truncated
    assert info["success"] == record["success"]
    with pytest.raises(ValueError, match="reset"):
        env.step()


def test_offsets_and_goals_act_through_the_guard():
    s = scarab.Scenario()
    s["trial.time_limit_s"] = 1.0
    env = scarab.Env(s, action="offsets")
    env.reset(seed=1001)
    plain = scarab.run(s, seed=1001).record
    offsets = np.zeros(env.action_size)
    offsets[1::3] = 0.3  # every CF down by 0.3 rad
    step_to_the_end(env, offsets)
    assert env.outcome().record != plain
    # Goals far outside the limits: the guard holds every joint inside them.
    env = scarab.Env(s, action="goals")
    obs, info = env.reset(seed=1001)
    for _ in range(30):
        obs, reward, terminated, truncated, info = env.step(np.full(env.action_size, 10.0))
        if terminated or truncated:
            break
    # Within the servo limits (the model's joint stops lie 0.05 rad outside).
    joints = s.to_dict()["robot"]["joints"]
    for k, angle in enumerate(obs["joint_angles"]):
        leg, joint = s.legs[k // 3], ("BC", "CF", "FT")[k % 3]
        assert angle <= joints[leg][joint]["max_rad"] + 0.06, (leg, joint, angle)
    with pytest.raises(ValueError, match="one per joint"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="allowed: offsets, goals, none"):
        scarab.Env(s, action="torques")


EXAMPLES = os.path.join(SOURCE, "examples")


@pytest.mark.parametrize("script, args, expect", [
    ("random_policy.py", ["--seconds", "1"], "steps, ball moved"),
    ("roll_reflex.py", ["--seconds", "1"], "gain 0.005 rad/deg"),
    ("gain_sweep.py", ["--seeds", "1", "--seconds", "1"], "wrote"),
])
def test_the_examples_run(script, args, expect, tmp_path):
    env = dict(os.environ)
    out = subprocess.run(["/usr/bin/python3", os.path.join(EXAMPLES, script), *args], cwd=tmp_path, env=env,
                         check=True, capture_output=True, text=True).stdout
    assert expect in out
