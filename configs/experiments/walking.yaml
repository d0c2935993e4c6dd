# ALPHA walking forward (issue "One loop, the robot and the task as data"):
# the walking task (configs/tasks/walking.yaml: the authors' walking
# controller and pose, no object, the robot's own feet) on flat and uneven
# ground, seeds never used to tune anything.
name: walking
trials: 20
first_seed: 1001
set: {task: walking}
factors:
  terrain:
    flat: {world.terrain: flat}
    uneven: {world.terrain: uneven}
