# The rolling task: ALPHA rolls the ball, the front legs walking backward
# on the ground, the middle and hind legs forward on the ball (paper). A
# scenario fragment (`scarab run --task rolling`, the default): the
# controller is configs/controller/default.yaml's (the defaults), the
# robot's body joints at the robot file's rolling angles. Success: the ball
# rolled trial.success_distance_m (3 m) with the robot on it; the failure
# kinds of the paper's Fig. 2F (README, "Failures").
task: rolling
world:
  object: ball
  legs: FL                   # the default condition's fin-ray tarsi on the front legs (paper: NL, FL, FL+SM)
