# 2 conditions x 2 trials with a short time limit, for the sweep tests.
name: small
trials: 2
first_seed: 1
set: {trial.time_limit_s: 1.5}
factors:
  setup:
    FL/LCPG: {world.legs: FL, controller.variant: lcpg}
    FL/LCPG+ROC: {world.legs: FL, controller.variant: lcpg+roc}
