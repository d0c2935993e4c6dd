"""scripts/calibrate_sweep.py: calibrate.py's candidates, every one on
every seed through scarab.sweep."""
import os
import sys

import pytest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import calibrate  # noqa: E402
import calibrate_sweep  # noqa: E402  (the script, imported as a module)


def test_the_candidates_are_calibrate_pys_and_the_search_replays(tmp_path, capsys):
    argv = ["2", "--seeds", "1-2", "--time-limit", "0.3", "--search-seed", "7"]
    assert calibrate_sweep.main(argv + ["--out", str(tmp_path / "a")]) == 0
    first = capsys.readouterr().out
    assert calibrate_sweep.main(argv + ["--out", str(tmp_path / "b")]) == 0
    assert capsys.readouterr().out == first
    lines = first.splitlines()
    assert lines[-2] == "candidates by successes: 0: 2"  # nothing rolls 3 m in 0.3 s
    args = calibrate_sweep.parse(argv + ["--out", "x"])
    drawn = calibrate.candidates(args, calibrate_sweep.random.Random(7))
    assert len(lines) == 2 + len(drawn)
    shown = {line.split("m  ", 1)[1] for line in lines[:len(drawn)]}
    assert shown == {" ".join(calibrate.set_arguments(c)) for c in drawn}
    assert lines[-1].startswith("best: ") and lines[-1][len("best: "):] in shown


def test_the_time_limit_and_the_draws_reach_the_scenario():
    setting = {key: lo for key, (lo, hi) in calibrate.RANGES.items()}
    s = calibrate_sweep.scenario_of(setting, 0.3)
    assert s["trial.time_limit_s"] == 0.3 and s["trial.initial_pitch_deg"] == calibrate.RANGES["trial.initial_pitch_deg"][0]
    assert s["robot.missing_mass.pos_m"] == (calibrate.RANGES["robot.missing_mass.pos_m.x"][0], 0.0,
                                             calibrate.RANGES["robot.missing_mass.pos_m.z"][0])


@pytest.mark.parametrize("argv, message", [
    (["2", "--seeds", "499-501", "--out", "x"], "development seeds only"),
    (["2", "--seeds", "1001-1020", "--out", "x"], "development seeds only"),
    (["2", "--seeds", "5-3", "--out", "x"], "A <= B"),
    (["0", "--seeds", "1-2", "--out", "x"], "at least 1"),
    (["2", "--seeds", "1-2", "--out", "x", "--spread", "0"], "above 0"),
])
def test_bad_arguments_exit_2_with_one_line(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_:
        calibrate_sweep.parse(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert message in err


def test_an_unusable_out_is_refused_in_one_line(tmp_path, capsys):
    blocked = tmp_path / "file"
    blocked.write_text("")
    assert calibrate_sweep.main(["1", "--seeds", "1-1", "--time-limit", "0.3", "--out", str(blocked / "sweep")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("calibrate_sweep: ")
