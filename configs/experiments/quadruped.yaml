# The quadruped rolling (issue "One loop, the robot and the task as data"):
# ALPHA-Q (configs/robots/alpha-quadruped.yaml: ALPHA without its middle
# legs, trotting in diagonal pairs) with the rolling task's controller,
# ROC and default condition (soft object, flat ground, fin-ray tarsi on the
# front legs), rolling the ball and a cylinder of the ball's kind, diameter
# and mass; seeds never used to tune anything.
name: quadruped
trials: 20
first_seed: 1001
set: {robot_file: ../robots/alpha-quadruped.yaml}
factors:
  object:
    ball: {world.object: ball}
    cylinder: {world.object: cylinder}
