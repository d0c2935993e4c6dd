"""scripts/settled_pitch.py: a sweep's trials by the pitch they settled at,
and the rule of docs/results/figure2-fresh-seeds.md judged on them."""
import json
import os
import sys

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import settled_pitch  # noqa: E402  (the script, imported as a module)
from scarab_report import records  # noqa: E402


def trial(seed, theta_r, on_ball_share, failure, condition="H1"):
    return {"schema": records.SCHEMA, "task": "rolling", "seed": seed, "condition_name": condition, "success": failure is None,
            "failure": failure, "pitch_reference_deg": theta_r,
            "failure_signals": {"ball_legs_on_ball_share": on_ball_share}}


def sweep(tmp_path, trials, tail=""):
    with open(tmp_path / "trials.jsonl", "w") as f:
        for t in trials:
            f.write(json.dumps(t) + "\n")
        f.write(tail)
    return str(tmp_path)


def run(capsys, argv):
    code = settled_pitch.main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_the_trials_are_counted_by_degree_and_the_rule_judged(tmp_path, capsys):
    trials = ([trial(s, -38.5, 0.2, "fell_off_pitch") for s in range(1, 20)] + [trial(20, -39.5, 0.6, "fell_sideways")]
              + [trial(s, -42.5, 0.9, "fell_sideways") for s in range(21, 28)] + [trial(28, -42.2, 1.0, None)]
              + [trial(s, -43.5, 0.1, "fell_off_pitch") for s in range(29, 31)])
    code, out, _ = run(capsys, [sweep(tmp_path, trials)])
    assert code == 0
    lines = out.splitlines()
    assert lines[0] == "H1: 30 trials, 1 succeed; theta_r median -38.5 deg (-43.5 to -38.5)"
    assert "  theta_r -44 to -43 deg:    2 trials,    0 on the ball at the end; 2 fell_off_pitch" in lines
    assert "  theta_r -43 to -42 deg:    8 trials,    8 on the ball at the end; 7 fell_sideways, 1 success" in lines
    assert "  theta_r -39 to -38 deg:   19 trials,    0 on the ball at the end; 19 fell_off_pitch" in lines
    # 19 of the 20 shallow trials off the ball: 95 %, the rule's edge; 8 of the 10 steep on it.
    assert "  rule 1: settled above -40 deg: off the ball at the end in 19 of 20 (95.0 %) (at least 95 %): holds" in lines
    assert "  rule 2: settled below -41 deg: on the ball at the end in 8 of 10 (80.0 %) (at least 70 %): holds" in lines
    assert "  rule 3: successes settled above -40 deg: 0 (none): holds" in lines


def test_a_contradiction_is_reported_as_one(tmp_path, capsys):
    trials = ([trial(s, -38.0, 0.9, "fell_sideways") for s in range(1, 4)] + [trial(4, -37.0, 1.0, None)]
              + [trial(s, -45.0, 0.1, "fell_off_pitch") for s in range(5, 8)])
    _, out, _ = run(capsys, [sweep(tmp_path, trials)])
    assert "  rule 1: settled above -40 deg: off the ball at the end in 0 of 4 (0.0 %) (at least 95 %): does not hold" in out
    assert "  rule 2: settled below -41 deg: on the ball at the end in 0 of 3 (0.0 %) (at least 70 %): does not hold" in out
    assert "  rule 3: successes settled above -40 deg: 1 (none): does not hold" in out


def test_the_thresholds_are_strict_and_the_median_of_an_even_count_is_the_middle_two_s_mean(tmp_path, capsys):
    # Exactly -40 and -41 degrees are neither shallow nor steep.
    trials = [trial(1, -40.0, 1.0, None), trial(2, -41.0, 1.0, None), trial(3, -39.0, 0.1, "fell_off_pitch"),
              trial(4, -42.0, 0.9, "fell_sideways")]
    _, out, _ = run(capsys, [sweep(tmp_path, trials)])
    assert out.splitlines()[0] == "H1: 4 trials, 2 succeed; theta_r median -40.5 deg (-42.0 to -39.0)"
    assert "off the ball at the end in 1 of 1 (100.0 %)" in out and "on the ball at the end in 1 of 1 (100.0 %)" in out
    assert "  rule 3: successes settled above -40 deg: 0 (none): holds" in out


def test_seeds_and_conditions_are_kept_apart(tmp_path, capsys):
    trials = [trial(s, -38.0, 0.1, "fell_off_pitch", condition=c) for c in ("b", "a") for s in range(1, 5)]
    _, out, _ = run(capsys, [sweep(tmp_path, trials), "--seeds", "2-3"])
    assert [line for line in out.splitlines() if not line.startswith(" ")] == [
        "a: 2 trials, 0 succeed; theta_r median -38.0 deg (-38.0 to -38.0)",
        "b: 2 trials, 0 succeed; theta_r median -38.0 deg (-38.0 to -38.0)"]


def test_a_damaged_line_is_skipped_and_counted(tmp_path, capsys):
    code, out, _ = run(capsys, [sweep(tmp_path, [trial(1, -38.0, 0.1, "fell_off_pitch")], tail='{"schema": ')])
    assert code == 0 and out.splitlines()[-1] == "(1 damaged lines of trials.jsonl skipped)"


def one_line_refusal(capsys, argv, message):
    try:
        code = settled_pitch.main(argv)
    except SystemExit as exit_:  # argparse's refusal
        code = exit_.code
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and err.startswith("settled_pitch: ") and message in err, err


def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys):
    one_line_refusal(capsys, [str(tmp_path / "missing")], "No such file")
    good = trial(1, -38.0, 0.1, "fell_off_pitch")
    one_line_refusal(capsys, [sweep(tmp_path, [good]), "--seeds", "5-9"], "no trial of these seeds in trials.jsonl")
    one_line_refusal(capsys, [sweep(tmp_path, [good]), "--seeds", "9-5"], "A <= B")
    one_line_refusal(capsys, [sweep(tmp_path, [])], "no trial in trials.jsonl")
    one_line_refusal(capsys, [sweep(tmp_path, [dict(good, failure_signals={"ball_legs_on_ball_share": None})])],
                     "trials.jsonl:1: ball_legs_on_ball_share is None, not a number")
    one_line_refusal(capsys, [sweep(tmp_path, [{k: v for k, v in good.items() if k != "pitch_reference_deg"}])],
                     "trials.jsonl:1: no pitch_reference_deg")
    one_line_refusal(capsys, [sweep(tmp_path, [dict(good, task="walking")])], "trials.jsonl:1: a walking trial")
    one_line_refusal(capsys, [sweep(tmp_path, [[1, 2]])], "trials.jsonl:1: a record of schema None")
    other = dict(trial(1, -38.0, 0.1, "fell_off_pitch"), schema=records.SCHEMA - 1)
    one_line_refusal(capsys, [sweep(tmp_path, [other])], "trials.jsonl:1: a record of schema")
