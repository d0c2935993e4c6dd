#!/usr/bin/python3
"""One-off calibration of the robot's unknown geometry (issue "Faithful ALPHA").

What may be calibrated: only what no public source gives (the coxa mounts,
hip positions, body length and the initial pitch of the posture), only on
the default condition (soft ball, flat floor, FL legs, LCPG+ROC) and only on
development seeds (1-500). Every other condition is then a prediction.

Objective (written down before the search): over the seeds used, the number
of successful trials (ball rolled 3 m) first; among equals, the mean speed
closest to the middle of the paper's band, 15 cm/s; trials that fail count
by the distance the ball rolled while the robot stayed with it (a trial
that ends within 5 s or moves the ball faster than 30 cm/s was a kick, not
rolling, and counts zero). Random search, candidates from a fixed
seed, so the search itself replays.

Usage: scripts/calibrate.py SCARAB_BINARY CANDIDATES SEEDS [JOBS [SEARCH_SEED]]
Prints the best candidate as --set arguments and a table of all candidates.
"""
import json
import random
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

RANGES = {
    "world.robot.mount_yaw_deg.front": (20.0, 60.0),
    "world.robot.mount_yaw_deg.middle": (0.0, 45.0),
    "world.robot.mount_yaw_deg.hind": (-60.0, -20.0),
    "world.robot.mount_depression_deg.front": (-45.0, 10.0),
    "world.robot.mount_depression_deg.middle": (10.0, 70.0),
    "world.robot.mount_depression_deg.hind": (10.0, 60.0),
    "world.robot.mount_twist_deg.front": (-45.0, 10.0),
    "world.robot.mount_twist_deg.middle": (0.0, 90.0),
    "world.robot.mount_twist_deg.hind": (20.0, 90.0),
    "world.robot.hip_x_m.front": (0.06, 0.11),
    "world.robot.hip_x_m.middle": (-0.03, 0.03),
    "world.robot.hip_x_m.hind": (-0.11, -0.06),
    "world.robot.hip_y_m": (0.06, 0.10),
    "world.robot.hip_z_m": (-0.04, 0.0),
    "world.robot.body_length_m": (0.30, 0.45),
    "trial.initial_pitch_deg": (45.0, 75.0),
}
TIME_LIMIT_S = 20.0
# A candidate is tried on the later seeds only if the first rolled this far.
PROMISING_M = 0.4


def trial(binary, setting, seed):
    with tempfile.TemporaryDirectory() as out:
        args = [binary, "run", "--seed", str(seed), "--out", out, "--set", f"trial.time_limit_s={TIME_LIMIT_S}"]
        for k, v in setting.items():
            args += ["--set", f"{k}={v:.4f}"]
        subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            with open(f"{out}/result.json") as f:
                return json.load(f)
        except (OSError, ValueError):
            return {"success": False, "ball_distance_m": 0.0, "mean_speed_mps": 0.0}


def score(results):
    wins = sum(r["success"] for r in results)
    dist = sum(r["ball_distance_m"] for r in results
               if r.get("duration_s", 0.0) >= 5.0 and r["mean_speed_mps"] <= 0.3)
    speeds = [100 * r["mean_speed_mps"] for r in results if r["success"]]
    band = -abs(sum(speeds) / len(speeds) - 15.0) if speeds else -100.0
    return (wins, band if wins else dist)


def main():
    binary, n, seeds = sys.argv[1], int(sys.argv[2]), [int(s) for s in sys.argv[3].split(",")]
    jobs = int(sys.argv[4]) if len(sys.argv) > 4 else 2
    assert all(1 <= s <= 500 for s in seeds), "calibration uses development seeds 1-500 only"
    rng = random.Random(int(sys.argv[5]) if len(sys.argv) > 5 else 20261213)
    candidates = [{k: rng.uniform(*r) for k, r in RANGES.items()} for _ in range(n)]
    def evaluate(c):
        # Later seeds only for a candidate that rolled the ball on the first.
        res = [trial(binary, c, seeds[0])]
        if res[0]["ball_distance_m"] >= PROMISING_M and score(res)[1] != 0:
            res += [trial(binary, c, s) for s in seeds[1:]]
        else:
            res += [res[0]] * (len(seeds) - 1)  # counted as equally bad
        return res

    with ThreadPoolExecutor(jobs) as pool:
        futures = [pool.submit(evaluate, c) for c in candidates]
        scored = []
        for c, f in zip(candidates, futures):
            res = f.result()
            scored.append((score(res), c, res))
            print(score(res), [round(r["ball_distance_m"], 2) for r in res],
                  " ".join(f"--set {k}={v:.4f}" for k, v in c.items()), flush=True)
    scored.sort(key=lambda t: t[0], reverse=True)
    best = scored[0]
    print("best", best[0], [round(100 * r["mean_speed_mps"], 1) for r in best[2]])
    print(" ".join(f"--set {k}={v:.4f}" for k, v in best[1].items()))


if __name__ == "__main__":
    main()
