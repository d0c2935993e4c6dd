# Fig. 6: the ball rolled into a wall (its face 1.2 m ahead, turned 30
# degrees), soft and rigid ball, FL+SM legs, LCPG+ROC, 5 trials each. The
# paper reports that the robot yaws until it is parallel to the wall, that
# roll and pitch control act more often than on open ground, and success
# rates of 80 % (soft) and 60 % (rigid).
name: wall
trials: 5
first_seed: 1
set: {world.terrain: wall, world.legs: FL+SM, controller.variant: lcpg+roc}
factors:
  ball:
    soft: {world.ball: soft}
    rigid: {world.ball: rigid}
