"""Sweeps and the report from Python: an experiment file or a list of
scenarios over threads, resumable, the records as a list and as numpy
columns, the same records `scarab sweep` writes; the report as `scarab
report` makes it."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import scarab

SCARAB = os.path.abspath(os.environ.get("SCARAB_BIN", "build/bin/scarab"))
SOURCE = os.path.abspath(os.environ.get("SCARAB_SOURCE_DIR", "."))

EXPERIMENT = """\
name: python_sweep
trials: 2
first_seed: 1001
set:
  trial.time_limit_s: 1.0
factors:
  legs:
    FL: {world.legs: FL}
    NL: {world.legs: NL}
"""


def without_wall_time(record):
    return {k: v for k, v in record.items() if k != "wall_time_s"}


def by_id(records):
    return {r["id"]: without_wall_time(r) for r in records}


def test_an_experiment_file_gives_the_records_of_scarab_sweep(tmp_path):
    path = tmp_path / "experiment.yaml"
    path.write_text(EXPERIMENT)
    e = scarab.Experiment(str(path))
    assert e.conditions == ["FL", "NL"] and e.trials == 2 and e.first_seed == 1001
    result = scarab.sweep(e, out=str(tmp_path / "py"), jobs=2)
    assert (result.planned, result.skipped, result.ran) == (4, 0, 4)
    subprocess.run([SCARAB, "sweep", str(path), "--out", str(tmp_path / "cli"), "--jobs", "2"], check=True,
                   capture_output=True)
    with open(tmp_path / "cli" / "trials.jsonl") as f:
        cli = [json.loads(line) for line in f]
    assert by_id(result.records) == by_id(cli)
    with open(tmp_path / "cli" / "summary.json") as f:
        cli_summary = json.load(f)
    assert result.summary["conditions"] == cli_summary["conditions"]


def test_a_sweep_resumes_and_its_table_holds_the_records_columns(tmp_path):
    scenarios = []
    for terrain in ("flat", "uneven"):
        s = scarab.Scenario()
        s.trial.time_limit_s = 0.8
        s.world.terrain = terrain
        scenarios.append(s)
    e = scarab.Experiment.of(scenarios, names=["flat", "uneven"], trials=1, first_seed=1001)
    out = str(tmp_path / "sweep")
    first = scarab.sweep(e, out=out, jobs=2)
    assert first.ran == 2
    e.trials = 2  # more seeds for the same conditions: only the new trials run
    second = scarab.sweep(e, out=out, jobs=2)
    assert (second.skipped, second.ran) == (2, 2) and len(second.records) == 4
    table = second.table
    assert list(table["id"]) == [r["id"] for r in second.records]
    assert table["ball_distance_m"].dtype == np.float64 and table["success"].dtype == bool
    assert list(table["condition.terrain"]) == [r["condition"]["terrain"] for r in second.records]
    assert np.array_equal(table["duty_factor.L1"], [r["duty_factor"]["L1"] for r in second.records])
    # A record of the sweep is the trial scarab.run gives for its scenario.
    one = scarab.run(e.scenario("uneven", 1002))
    record = next(r for r in second.records if r["id"] == "uneven#1002")
    assert without_wall_time(one.record) == {**without_wall_time(record), "id": "", "condition_name": ""}
    # The same conditions built again (their own seeds differ, and are not
    # used): the sweep resumes, nothing runs again.
    rebuilt = []
    for terrain, seed in (("flat", 5), ("uneven", 6)):
        s = scarab.Scenario()
        s.trial.time_limit_s = 0.8
        s.world.terrain = terrain
        s.seed = seed
        rebuilt.append(s)
    again = scarab.sweep(scarab.Experiment.of(rebuilt, names=["flat", "uneven"], trials=2, first_seed=1001), out=out)
    assert (again.skipped, again.ran) == (4, 0)
    back = scarab.load_sweep(out)
    assert by_id(back.records) == by_id(second.records) and back.ran == 0
    columns = scarab.records_table([one.record, {**one.record, "ball_distance_m": float("nan")}])
    assert columns["seed"].tolist() == [1002.0, 1002.0] and np.isnan(columns["ball_distance_m"][1])
    with pytest.raises(TypeError, match=r"records\[0\]\.x"):
        scarab.records_table([{"x": object()}])
    with pytest.raises(scarab.ConfigError, match="different experiment"):
        scarab.sweep(scarab.Experiment.of(scenarios[:1], trials=1, first_seed=1001), out=out)


def test_bad_sweeps_raise_named_errors(tmp_path):
    s = scarab.Scenario()
    with pytest.raises(scarab.ConfigError, match="each once"):
        scarab.Experiment.of([s, s], names=["a", "a"])
    with pytest.raises(scarab.ConfigError, match="one name per scenario"):
        scarab.Experiment.of([s, s], names=["a"])
    with pytest.raises(scarab.ConfigError, match=r"trials: 0 \(allowed: 1 to 100000\)"):
        scarab.Experiment.of([s], trials=0)
    with pytest.raises(scarab.ConfigError, match="first_seed"):
        scarab.Experiment.of([s], first_seed=-3)
    with pytest.raises(scarab.ConfigError, match="cannot open"):
        scarab.Experiment(str(tmp_path / "missing.yaml"))
    with pytest.raises(scarab.ConfigError, match=r"jobs: -1 \(allowed: 0 to 1024\)"):
        scarab.sweep(scarab.Experiment.of([s]), out=str(tmp_path / "x"), jobs=-1)
    e = scarab.Experiment.of([s], first_seed=2147483647)
    with pytest.raises(scarab.ConfigError, match="first_seed"):
        e.trials = 5
    with pytest.raises(scarab.ConfigError, match=r"seed: -5 \(allowed: 0 to 2147483647\)"):
        e.scenario("scenario-1", -5)
    with pytest.raises(scarab.ConfigError, match="seed: 1180591620717411303424"):
        e.scenario("scenario-1", 2 ** 70)
    with pytest.raises(scarab.ConfigError, match="first_seed"):
        scarab.Experiment.of([s], first_seed=2 ** 70)
    with pytest.raises(scarab.ConfigError, match="trials"):
        e.trials = 2 ** 40
    with pytest.raises(scarab.ConfigError, match="jobs"):
        scarab.sweep(scarab.Experiment.of([s]), out=str(tmp_path / "y"), jobs=2 ** 70)
    with pytest.raises(scarab.ConfigError, match="experiment.yaml"):
        scarab.load_sweep(str(tmp_path / "nothing"))
    with pytest.raises(scarab.UsageError, match="no experiment.yaml"):
        scarab.report(str(tmp_path / "nothing"))


def test_the_report_from_python(tmp_path):
    s = scarab.Scenario()
    s.trial.time_limit_s = 0.8
    out = str(tmp_path / "sweep")
    scarab.sweep(scarab.Experiment.of([s], names=["default"], trials=1, first_seed=1001), out=out, jobs=1)
    replayed = scarab.report(out)
    assert replayed == "default#1001"
    for name in ("index.html", "report.md"):
        assert os.path.getsize(os.path.join(out, "report", name)) > 0
    assert os.path.exists(os.path.join(out, "report", "trial", "result.json"))


INTERRUPTED = """
import sys, scarab
s = scarab.Scenario()
s.trial.time_limit_s = 1.0
e = scarab.Experiment.of([s], trials=200, first_seed=1001)
try:
    scarab.sweep(e, out=sys.argv[1], jobs=1)
except KeyboardInterrupt:
    print("interrupted")
"""
SWEEP_STARTS_WITHIN_S = 120


def test_ctrl_c_stops_a_sweep_that_then_resumes(tmp_path):
    out = tmp_path / "sweep"
    # SIGINT as a terminal gives it: a parent that ignores it (a background
    # job, some CI runners) would pass that on.
    proc = subprocess.Popen([sys.executable, "-c", INTERRUPTED, str(out)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=dict(os.environ),
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    log = out / "trials.jsonl"
    deadline = time.monotonic() + SWEEP_STARTS_WITHIN_S
    while not (log.exists() and log.read_text().count("\n") >= 2):  # two trials done: it runs
        assert proc.poll() is None, "the sweep ended before it was interrupted"
        assert time.monotonic() < deadline, "no trial finished"
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)  # the trial under way finishes, no other begins
    assert "interrupted" in stdout and "stopping once the trials under way are done" in stderr
    done = log.read_text().count("\n")
    assert 2 <= done < 200
    back = scarab.load_sweep(str(out))
    assert len(back.records) == done and not back.damaged_lines
    s = scarab.Scenario()
    s.trial.time_limit_s = 1.0
    resumed = scarab.sweep(scarab.Experiment.of([s], trials=done + 1, first_seed=1001), out=str(out), jobs=1)
    assert (resumed.skipped, resumed.ran) == (done, 1)
