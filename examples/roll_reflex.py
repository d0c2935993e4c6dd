#!/usr/bin/python3
"""A hand-written reflex on top of the paper's controller: when the robot
rolls, push the low side's middle and hind femurs down a little more (an
extra roll response beside ROC), and compare the trial with and without it
on the same seed.

    PYTHONPATH=build/python /usr/bin/python3 examples/roll_reflex.py [--gain RAD_PER_DEG] [--seed N]
"""
import argparse

import numpy as np

import scarab


def run(scenario, seed, gain):
    env = scarab.Env(scenario, action="offsets")
    obs, info = env.reset(seed=seed)
    legs = scenario.legs
    cf = [3 * k + 1 for k, name in enumerate(legs)]  # each leg's CF joint (leg-major: BC, CF, FT)
    left = [name.startswith("L") for name in legs]
    while True:
        roll = obs["orientation_deg"][0]  # > 0: right side down
        action = np.zeros(env.action_size)
        for k, joint in enumerate(cf):
            low_side = (roll > 0) != left[k]
            action[joint] = gain * abs(roll) if low_side else 0.0
        obs, reward, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            return env.outcome().record


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gain", type=float, default=0.005, help="rad of CF per degree of roll")
    parser.add_argument("--seed", type=int, default=1001)
    parser.add_argument("--seconds", type=float, default=5.0)
    args = parser.parse_args()
    scenario = scarab.Scenario()
    scenario["trial.time_limit_s"] = args.seconds
    for gain in (0.0, args.gain):
        r = run(scenario, args.seed, gain)
        print(f"gain {gain:g} rad/deg: ball {r['ball_distance_m']:.2f} m in {r['duration_s']:.2f} s, "
              f"{'success' if r['success'] else r['failure']}")


if __name__ == "__main__":
    main()
