"""The Python package `scarab` (apps/python: the extension _scarab) against the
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


CONTACT_CODES = {name: code for code, name in enumerate(scarab.foot_contacts)}


def test_the_contact_codes_are_the_time_series_names_in_order():
    # The codes obs["contacts"] and Trial.table hold; the wall is not ground.
    assert scarab.foot_contacts == ["none", "ground", "ball", "wall"]


@pytest.mark.parametrize("task", ["rolling", "walking"])
def test_the_same_seed_gives_the_command_lines_record_and_time_series(task):
    s = scarab.Scenario(task=task)
    s["trial.time_limit_s"] = 2.0
    t = scarab.run(s, seed=1001)
    record, rows = cli_trial(["--task", task, "--seed", "1001", "--set", "trial.time_limit_s=2"])
    assert without_wall_time(t.record) == without_wall_time(record)
    assert t.columns == rows[0]
    assert t.table.shape == (len(rows) - 1, len(rows[0]))
    # Every column: the CSV prints the table's doubles rounded (at most 3
    # decimals), the contacts by name.
    for k, name in enumerate(rows[0]):
        if name.startswith("contact."):
            assert list(t.table[:, k]) == [CONTACT_CODES[r[k]] for r in rows[1:]], name
        else:
            assert np.allclose(t.table[:, k], [float(r[k]) for r in rows[1:]], atol=5e-4, equal_nan=True), name


def test_the_quadruped_and_the_cylinder_from_python():
    s = scarab.Scenario(robot=QUADRUPED)
    s["world.object"] = "cylinder"
    assert s.legs == ["L1", "L3", "R1", "R3"]
    assert s.robot.name == "ALPHA-Q"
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
    # A refused value leaves the scenario as it was, even one the field
    # takes and the scenario's checks refuse (rolling needs an object).
    before = s.to_yaml()
    with pytest.raises(scarab.ConfigError, match="does not suit task rolling"):
        s["world.object"] = "none"
    assert s.to_yaml() == before
    with pytest.raises(scarab.ConfigError, match="seed"):
        s.seed = -1
    with pytest.raises(scarab.ConfigError, match="seed"):
        scarab.run(s, seed=-1)
    with pytest.raises(TypeError):
        s.seed = "one"
    assert s.to_yaml() == before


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
    assert without_wall_time(a.record) == without_wall_time(b.record)
    assert a.wall_time_s == a.record["wall_time_s"] > 0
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
    assert set(obs) == {"orientation_deg", "imu_deg", "joint_angles", "contacts", "object_position", "object_velocity",
                        "object_angular_velocity", "body_position"}
    assert obs["joint_angles"].shape == (18,) and obs["contacts"].shape == (6,)
    steps, total, obs, info, terminated, truncated = step_to_the_end(env)
    record = scarab.run(s, seed=1001).record
    assert without_wall_time(env.outcome().record) == without_wall_time(record)  # bit for bit
    assert steps == len(scarab.run(s, seed=1001).series("time_s"))
    assert total == pytest.approx(record["ball_distance_m"], abs=1e-12)  # rewards sum to the distance
    assert truncated == (record["failure"] == "timeout")  # the time limit truncates; a monitor terminates
    assert info["success"] == record["success"] and info["ended"] and info["ended_by"] == record["ended_by"]
    with pytest.raises(ValueError, match="reset"):
        env.step()


def test_the_observation_holds_the_imu_and_info_says_when_the_action_acts():
    s = scarab.Scenario()
    s.trial.time_limit_s = 2.0
    s.trial.faults.imu_dropout_period_s = 1.0  # the IMU silent for 20 steps (0.33 s) each second
    s.trial.faults.imu_dropout_steps = 20
    env = scarab.Env(s, action="offsets")
    obs, info = env.reset(seed=1001)
    assert obs["imu_deg"].shape == (2,) and info["phase"] == "pitch reference"  # the last tick before the gait
    applied, imu_roll, true_roll = [], [], []
    while True:
        obs, reward, terminated, truncated, info = env.step(np.zeros(env.action_size))
        assert info["phase"] == "gait"
        applied.append(info["action_applied"])
        imu_roll.append(obs["imu_deg"][0])
        true_roll.append(obs["orientation_deg"][0])
        if terminated or truncated:
            break
    held = env.outcome().record["imu_hold_steps"]
    assert held > 0 and applied.count(False) == held  # a silent IMU holds the posture: no action then
    assert not np.array_equal(imu_roll, true_roll)  # the controller's reading is the noisy IMU, not the truth
    assert np.corrcoef(imu_roll, true_roll)[0, 1] > 0.5


def test_the_balls_velocities_are_its_motions_in_the_world_frame():
    s = scarab.Scenario()
    s.trial.time_limit_s = 3.0
    env = scarab.Env(s, action="none")
    obs, info = env.reset(seed=1001)
    radius = s.world.ball_params.diameter_m / 2
    positions, velocities, spins = [], [], []
    while True:
        obs, reward, terminated, truncated, info = env.step()
        positions.append(obs["object_position"])
        velocities.append(obs["object_velocity"])
        spins.append(obs["object_angular_velocity"])
        if terminated or truncated:
            break
    positions, velocities, spins = map(np.array, (positions, velocities, spins))
    dt = 1.0 / s.controller.control_rate_hz
    moved = np.diff(positions[:, 0]) / dt
    assert np.corrcoef(moved, velocities[1:, 0])[0, 1] > 0.9
    # Rolling on the ground without slipping: v_x = omega_y R, v_y = -omega_x R,
    # which holds only if the spin is in the world frame as the ball turns
    # (the ball's own frame's spin misses it by 0.02-0.09 m/s rms, seed 1001).
    rolling_error = np.hstack([velocities[:, 0] - spins[:, 1] * radius, velocities[:, 1] + spins[:, 0] * radius])
    assert np.sqrt(np.mean(rolling_error ** 2)) < 0.012


def test_offsets_and_goals_act_through_the_guard():
    s = scarab.Scenario()
    s["trial.time_limit_s"] = 1.0
    env = scarab.Env(s, action="offsets")
    env.reset(seed=1001)
    plain = scarab.run(s, seed=1001)
    offsets = np.zeros(env.action_size)
    offsets[1::3] = 0.3  # every CF down by 0.3 rad
    step_to_the_end(env, offsets)
    # The first gait step starts from the same state as the plain trial's:
    # every CF goal is the plain one plus the offset, up to the joint's
    # upper limit (the guard's clamp), and BC and FT are the plain ones.
    shifted = env.outcome()
    joints = s.to_dict()["robot"]["joints"]
    for leg in s.legs:
        for joint in ("BC", "CF", "FT"):
            first, plain_first = (r.series(f"target.{leg}.{joint}")[0] for r in (shifted, plain))
            expected = min(plain_first + 0.3, joints[leg][joint]["max_rad"]) if joint == "CF" else plain_first
            assert first == pytest.approx(expected, abs=1e-9), (leg, joint)
    # Goals far outside the limits, alternately above and below: every goal
    # sent (the target columns) lies within the joint's limits and moves
    # at most the rate limit per step.
    env = scarab.Env(s, action="goals")
    env.reset(seed=1001)
    for step in range(30):
        obs, reward, terminated, truncated, info = env.step(np.full(env.action_size, 10.0 if step % 2 else -10.0))
        if terminated or truncated:
            break
    t = env.outcome()
    max_step = s["robot.safety.max_step_rad"]
    for leg in s.legs:
        for joint in ("BC", "CF", "FT"):
            goals = t.series(f"target.{leg}.{joint}")
            limits = joints[leg][joint]
            assert goals.min() >= limits["min_rad"] - 1e-5 and goals.max() <= limits["max_rad"] + 1e-5, (leg, joint)
            assert np.all(np.abs(np.diff(goals)) <= max_step + 1e-5), (leg, joint)
            assert goals.max() - goals.min() > 0.1, (leg, joint)  # the goals did act
    with pytest.raises(ValueError, match="one per joint"):
        env.step(np.zeros(3))
    for wrong in ("up", object(), {"a": 1}):
        with pytest.raises((TypeError, ValueError)):  # a Python exception, never a crash
            env.step(wrong)
    with pytest.raises(ValueError):
        t.table[0, 0] = 1.0  # the record's data is read-only
    with pytest.raises(ValueError, match="allowed: offsets, goals, none"):
        scarab.Env(s, action="torques")


EXAMPLES = os.path.join(SOURCE, "examples")


@pytest.mark.parametrize("script, args, expect", [
    ("random_policy.py", ["--seconds", "1"], "steps, ball moved"),
    ("roll_reflex.py", ["--seconds", "1"], "gain 0.005 rad/deg"),
    ("gain_sweep.py", ["--seeds", "1", "--seconds", "1", "--jobs", "2"], "wrote"),
])
def test_the_examples_run(script, args, expect, tmp_path):
    env = dict(os.environ)
    out = subprocess.run(["/usr/bin/python3", os.path.join(EXAMPLES, script), *args], cwd=tmp_path, env=env,
                         check=True, capture_output=True, text=True).stdout
    assert expect in out
