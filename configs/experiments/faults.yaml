# Faults beyond the paper (issue "scarab paper"): the default condition
# (soft ball, flat floor, fin-ray tarsi) with LCPG and with LCPG+ROC, each
# fault at growing magnitude. Relative values ("*2") scale the default, so
# this file never repeats a nominal value. The servo faults take the left
# hind leg's CF joint, the one that lifts the leg pushing the ball; the push
# is lateral (+y, towards the robot's left), 0.2 s long, 1 s into the gait,
# and the IMU drops out every 1 s of it (trial.faults' defaults).
name: faults
trials: 20
first_seed: 1001
set: {world.ball: soft, world.terrain: flat, world.legs: FL}
factors:
  controller:
    LCPG: {controller.variant: lcpg}
    LCPG+ROC: {controller.variant: lcpg+roc}
  fault:
    none: {}
    imu_noise_x2: {trial.imu_noise_deg: "*2"}
    imu_noise_x4: {trial.imu_noise_deg: "*4"}
    imu_dropout_5: {trial.faults.imu_dropout_steps: 5}
    imu_dropout_15: {trial.faults.imu_dropout_steps: 15}
    imu_dropout_30: {trial.faults.imu_dropout_steps: 30}
    latency_1: {trial.faults.control_latency_steps: 1}
    latency_2: {trial.faults.control_latency_steps: 2}
    latency_3: {trial.faults.control_latency_steps: 3}
    servo_half: {trial.faults.servo: L3.CF, trial.faults.servo_torque_factor: 0.5}
    servo_limp: {trial.faults.servo: L3.CF, trial.faults.servo_torque_factor: 0}
    push_10n: {trial.faults.push_force_n: 10}
    push_20n: {trial.faults.push_force_n: 20}
    push_40n: {trial.faults.push_force_n: 40}
