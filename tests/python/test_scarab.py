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

SCARAB = os.environ.get("SCARAB_BIN", "build/bin/scarab")
SOURCE = os.environ.get("SCARAB_SOURCE_DIR", ".")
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
