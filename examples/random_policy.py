#!/usr/bin/python3
"""The environment stepped by a random policy: small random offsets on top
of the paper's controller (the safety guard passes every goal), one trial
of the default rolling condition.

    PYTHONPATH=build/python /usr/bin/python3 examples/random_policy.py [--seconds S] [--seed N]
"""
import argparse

import numpy as np

import scarab


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0, help="the trial's time limit, s")
    parser.add_argument("--seed", type=int, default=1001)
    parser.add_argument("--scale", type=float, default=0.05, help="offset standard deviation, rad")
    args = parser.parse_args()
    scenario = scarab.Scenario()
    scenario["trial.time_limit_s"] = args.seconds
    env = scarab.Env(scenario, action="offsets")
    policy = np.random.default_rng(args.seed)  # the policy's own randomness, seeded
    obs, info = env.reset(seed=args.seed)
    total, steps = 0.0, 0
    while True:
        action = policy.normal(0.0, args.scale, env.action_size)
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        steps += 1
        if terminated or truncated:
            break
    print(f"{steps} steps, ball moved {total:.3f} m, success {info['success']}, failure {info['failure'] or '-'}, "
          f"roll {obs['orientation_deg'][0]:.1f} deg")


if __name__ == "__main__":
    main()
