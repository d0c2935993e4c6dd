#!/usr/bin/python3
"""A hand-written reflex on top of the paper's controller: when the robot
rolls, push the low side's middle and hind femurs down a little more
(CF > 0 lowers a femur; an extra roll response beside ROC, which stretches
the front legs), and compare the trial with and without it on the same
seed.

    PYTHONPATH=build/python /usr/bin/python3 examples/roll_reflex.py [--gain RAD_PER_DEG] [--seed N]
"""
import argparse

import numpy as np

import scarab


def run(scenario, seed, gain):
    env = scarab.Env(scenario, action="offsets")
    obs, info = env.reset(seed=seed)
    # The middle and hind legs, each with its CF joint (joints leg-major: BC, CF, FT).
    on_object = [(3 * k + 1, leg["side"]) for k, leg in enumerate(scenario.leg_specs) if leg["role"] != "front"]
    while True:
        roll = obs["orientation_deg"][0]  # > 0: right side down
        low_side = "right" if roll > 0 else "left"
        action = np.zeros(env.action_size)
        for cf, side in on_object:
            if side == low_side:
                action[cf] = gain * abs(roll)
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
