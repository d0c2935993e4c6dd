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
    assert err.count("\n") == 1 and err.startswith("calibrate_sweep: ") and message in err


class FakeSweep:
    """scarab.sweep's answer for made-up records: per candidate name, (success, speed m/s, distance m) per seed."""

    def __init__(self, outcomes):
        self.outcomes = outcomes

    def __call__(self, experiment, out, jobs):
        class Done:
            records = [{"condition_name": name, "seed": 1 + k, "success": ok, "mean_speed_mps": speed,
                        "ball_distance_m": distance}
                       for name, trials in self.outcomes.items() for k, (ok, speed, distance) in enumerate(trials)]
        return Done()


def test_candidates_rank_by_successes_then_speed_then_distance_and_ties_by_index(tmp_path, monkeypatch):
    fake = FakeSweep({
        "c0000": [(False, 0.0, 0.5), (False, 0.0, 0.7)],  # none: mean distance 0.6 m
        "c0001": [(True, 0.30, 3.0), (False, 0.0, 1.0)],  # one, 15 cm/s off the target
        "c0002": [(True, 0.16, 3.0), (False, 0.0, 1.0)],  # one, 1 cm/s off: better than c0001
        "c0003": [(True, 0.15, 3.0), (True, 0.15, 3.0)],  # two: the best
        "c0004": [(False, 0.0, 0.7), (False, 0.0, 0.5)],  # as c0000: after it
    })
    monkeypatch.setattr(calibrate_sweep.scarab, "sweep", fake)
    args = calibrate_sweep.parse(["5", "--seeds", "1-2", "--out", str(tmp_path)])
    assert [k for _, k, _ in calibrate_sweep.search(args)] == [3, 2, 1, 0, 4]


def test_a_candidate_without_trials_is_refused_in_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(calibrate_sweep.scarab, "sweep", FakeSweep({"c0000": [(False, 0.0, 0.5)]}))
    assert calibrate_sweep.main(["2", "--seeds", "1-1", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no trial of these seeds" in err


def test_the_centre_is_a_best_line_and_anything_else_is_refused_in_one_line(tmp_path, capsys):
    centre = tmp_path / "centre"
    centre.write_text("best: trial.initial_pitch_deg=50 robot.missing_mass.pos_m=[0.01, 0, 0.3]\n")
    args = calibrate_sweep.parse(["50", "--seeds", "1-2", "--out", "x", "--centre", str(centre), "--spread", "1e-9"])
    drawn = calibrate.candidates(args, calibrate_sweep.random.Random(1))
    assert all(abs(c["trial.initial_pitch_deg"] - 50) < 1e-6 and abs(c["robot.missing_mass.pos_m.x"] - 0.01) < 1e-6
               for c in drawn)
    for text, message in [("", "no KEY=VALUE"), ("seed=3", "not a calibrated key"),
                          ("trial.initial_pitch_deg=x", "could not convert"), ("robot.missing_mass.pos_m=[1,2]", "expected 3")]:
        centre.write_text(text)
        assert calibrate_sweep.main(["1", "--seeds", "1-1", "--out", str(tmp_path / "o"), "--centre", str(centre)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and f"--centre {centre}" in err and message in err, err


def test_an_unusable_out_is_refused_in_one_line(tmp_path, capsys):
    blocked = tmp_path / "file"
    blocked.write_text("")
    assert calibrate_sweep.main(["1", "--seeds", "1-1", "--time-limit", "0.3", "--out", str(blocked / "sweep")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("calibrate_sweep: ")
