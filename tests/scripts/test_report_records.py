#!/usr/bin/python3
"""The report reads every key it names (scripts/scarab_report/records.py) from a
record scarab writes: a renamed or removed key fails here, not in a report.

Usage (CTest): test_report_records.py RESULT_JSON, a wall trial's result.json."""
import json
import os
import sys
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))

from scarab_report import records  # noqa: E402

RESULT = sys.argv.pop(1) if len(sys.argv) > 1 else None


class TheReportSaysWhatALostBallIs(unittest.TestCase):
    def test_each_rule_of_a_lost_ball_in_the_thresholds_the_trials_ran_with(self):
        from scarab_report import sweep
        monitors = {"sideways_roll_deg": 50, "fall_offset_ball_radii": 1, "pitch_off_deg": 30, "lost_ball_time_s": 2.5,
                    "stall_distance_m": 0.15, "stall_window_s": 12, "time_limit_s": 60, "success_distance_m": 3}
        meaning = sweep.failure_meanings(monitors)["lost_ball"]
        self.assertIn("2.5 s without a middle or hind foot on it", meaning)
        self.assertIn("on the ground in more control steps of the last 2.5 s than on the ball", meaning)
        self.assertIn("the body on the ground", meaning)


class TheReportCountsTheTrialsTheSummaryCounts(unittest.TestCase):
    """load_sweep keeps the planned trials, each id once (its first record),
    as summary.json and the claims count them."""

    def test_a_trial_twice_and_one_beyond_the_plan_are_left_out(self):
        import tempfile
        with tempfile.TemporaryDirectory() as sweep_dir:
            summary = {"first_seed": 10, "conditions": [{"name": "a", "planned_trials": 2},
                                                         {"name": "b", "planned_trials": 2}]}
            with open(os.path.join(sweep_dir, "summary.json"), "w") as f:
                json.dump(summary, f)
            log = [("a#10", 1), ("a#10", 2), ("a#12", 3), ("b#11", 4), ("a#11", 5)]
            with open(os.path.join(sweep_dir, "trials.jsonl"), "w") as f:
                for trial_id, mark in log:
                    f.write(json.dumps({"schema": records.SCHEMA, "id": trial_id, "mark": mark}) + "\n")
                f.write("{damaged\n")
            _, trials = records.load_sweep(sweep_dir)
            self.assertEqual([(t["id"], t["mark"]) for t in trials], [("a#10", 1), ("b#11", 4), ("a#11", 5)])
            # A summary written before it gave its first seed: each id once.
            del summary["first_seed"]
            with open(os.path.join(sweep_dir, "summary.json"), "w") as f:
                json.dump(summary, f)
            _, trials = records.load_sweep(sweep_dir)
            self.assertEqual([t["id"] for t in trials], ["a#10", "a#12", "b#11", "a#11"])


class ReportReadsTheKeysScarabWrites(unittest.TestCase):
    def setUp(self):
        with open(RESULT) as f:
            self.record = json.load(f)

    def test_every_key_path_is_in_the_record(self):
        for path in records.key_paths():
            node = self.record
            for key in path:
                self.assertIn(key, node, "/".join(path))
                node = node[key]

    def test_the_schema_is_the_one_the_report_reads(self):
        self.assertEqual(self.record["schema"], records.SCHEMA)

    def test_the_accessors_read_it(self):
        self.assertIsInstance(records.get(self.record, "success"), bool)
        self.assertEqual(records.get(self.record, "terrain"), "wall")
        self.assertIsNotNone(records.wall(self.record, "trace"))
        self.assertIsNone(records.wall_activity(self.record, "after", "roll"))  # the ball never met the wall
        self.assertIsNotNone(records.role_sum(self.record, "ball_load_n", "hind"))
        self.assertEqual(records.leg_names(self.record, "front"), ["L1", "R1"])
        self.assertEqual(records.leg_names(self.record, not_role="front"), ["L2", "L3", "R2", "R3"])
        for entry in self.record["legs"]:
            self.assertEqual(sorted(entry), sorted(records.LEG_KEYS))
            for field in records.LEG_FIELDS:
                self.assertIn(entry["name"], self.record[field])


if __name__ == "__main__":
    unittest.main()
