"""scripts/sideways_falls.py: the measured sideways falls of
docs/results/figure2-fresh-seeds.md, on one of its seeds."""
import argparse
import os
import sys

import pytest

import scarab

SOURCE = os.path.abspath(os.environ.get("SCARAB_SOURCE_DIR", "."))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import sideways_falls  # noqa: E402  (the script, imported as a module)

TIPPING = ["--ball", "rigid", "--legs", "FL+SM", "--terrain", "flat", "--controller", "lcpg+roc"]


def row_of(extra, seed=1001):
    """The script's row of one trial of the tipping condition."""
    parsed = argparse.Namespace(
        ball="rigid", legs="FL+SM", terrain="flat", controller="lcpg+roc", robot=None, set=[],
        swap_start="--swap-start" in extra)
    scenario = sideways_falls.scenario_of(parsed)
    trial = scarab.run(scenario, seed=seed)
    return trial, sideways_falls.measure(trial, scenario)


def test_a_row_reads_the_trials_record():
    trial, row = row_of([])
    record = trial.record
    assert row["seed"] == 1001
    assert (row["how"] in sideways_falls.SIDEWAYS) == (record["failure"] == "fell_sideways")
    assert row["low"] == ("right" if record["failure_signals"]["end_roll_deg"] > 0 else "left")
    assert 0.0 <= row["stretch_at_limit"] <= 1.0 and 0.0 <= row["held"] <= 1.0
    assert 0.0 < row["front_weight_share"] < 1.0


def test_the_robot_slides_off_the_ball_to_the_side_the_first_tripod_sets():
    _, kept = row_of([])
    _, swapped = row_of(["--swap-start"])
    assert kept["how"] == "tipped" and swapped["how"] == "tipped"
    assert kept["low"] == "right" and swapped["low"] == "left"
    # The body leaves the ball; the ball stays in line.
    for row in (kept, swapped):
        assert abs(row["body_across_m"]) > 0.2 and abs(row["ball_across_m"]) < 0.1
    assert kept["body_across_m"] * swapped["body_across_m"] < 0


def test_the_command_prints_the_table_and_its_summary(capsys):
    assert sideways_falls.main(TIPPING + ["--seeds", "1001"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].split()[:3] == ["seed", "how", "low"]
    assert out[1].startswith("1001 tipped right")
    assert out[2].startswith("1 of 1 trials fell sideways: 1 tipped, 0 ball aside")


def test_bad_input_is_refused_with_exit_2(capsys):
    with pytest.raises(SystemExit) as exit_:
        sideways_falls.main(["--seeds", "5-3"])
    assert exit_.value.code == 2
    assert sideways_falls.main(["--legs", "XX", "--seeds", "1"]) == 2
    assert "world.legs" in capsys.readouterr().err
    assert sideways_falls.main(["--set", "world.ball", "--seeds", "1"]) == 2
    assert "expected KEY=VALUE" in capsys.readouterr().err
    assert sideways_falls.main(["--robot", "/nonexistent.yaml", "--seeds", "1"]) == 2
    assert "cannot open" in capsys.readouterr().err


def test_a_set_reaches_the_trial(capsys):
    assert sideways_falls.main(TIPPING + ["--seeds", "1001", "--set", "trial.time_limit_s=0.5"]) == 0
    row = capsys.readouterr().out.splitlines()[1].split()
    assert row[:2] == ["1001", "timeout"] and float(row[3]) == pytest.approx(0.5, abs=0.02)
