# The paper's Fig. 2 matrix: ball x terrain x leg setup/controller, 5 trials
# each (seeds 1..5): 100 trials. Trials of a condition differ only by seed:
# initial posture noise (0.02 rad per joint), a fresh uneven terrain, and the
# IMU noise (0.5 degrees per sample).
name: figure2
trials: 5
first_seed: 1
# Applied to the default scenario before each condition's own settings.
set: {}
# Conditions: the cartesian product of the factors, named level/level/...
factors:
  ball:
    soft: {world.ball: soft}
    rigid: {world.ball: rigid}
  terrain:
    flat: {world.terrain: flat}
    uneven: {world.terrain: uneven}
  setup:
    NL/LCPG: {world.legs: NL, controller.variant: lcpg}
    NL/LCPG+ROC: {world.legs: NL, controller.variant: lcpg+roc}
    FL/LCPG: {world.legs: FL, controller.variant: lcpg}
    FL/LCPG+ROC: {world.legs: FL, controller.variant: lcpg+roc}
    FL+SM/LCPG+ROC: {world.legs: FL+SM, controller.variant: lcpg+roc}
