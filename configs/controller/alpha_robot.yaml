# The ball-rolling controller as the authors' REAL-robot code runs it
# (controllers/.../real/dungBeetleController, the code that ran the paper's
# experiments): its motor factors (as in alpha_robot_gains.yaml) and its
# rolling pose (paper-facts, radians in the robot's joint signs, taken as
# scarab's: hind 0 / -0.4 / 0.3 plus the "grab" offset -0.8 / 0 / -0.4,
# middle 0.2 / -0.1 / 0.5, front 0.1 / -1.1 / 0.25), here in degrees. A
# scenario file: scarab run --scenario configs/controller/alpha_robot.yaml
controller:
  motor:
    overall_amplitude_rad: 1.0
    front:
      bc_bias_deg: 5.73
      cf_bias_deg: -63.03
      ft_bias_deg: 14.32
      bc_amplitude: 0.5
      cf_amplitude: -0.5
      ft_amplitude: -0.5
    middle:
      bc_bias_deg: 11.46
      cf_bias_deg: -5.73
      ft_bias_deg: 28.65
      bc_amplitude: 0.6
      cf_amplitude: 0.2
      ft_amplitude: 0.3
    hind:
      bc_bias_deg: -45.84
      cf_bias_deg: -22.92
      ft_bias_deg: -5.73
      bc_amplitude: 0.6
      cf_amplitude: 0.2
      ft_amplitude: 0.3
