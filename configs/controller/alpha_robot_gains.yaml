# The ball-rolling controller with the motor-neuron factors of the authors'
# REAL-robot rolling code (controllers/.../real/dungBeetleController, the
# code that ran the paper's experiments), instead of their simulation's
# (configs/controller/default.yaml). Everything else as the default.
#   front:  BC, CF, FT  0.5 x 1.0 = 0.5
#   middle, hind: BC 0.6 (no 0.5 on these lines), CF 0.5 x 0.4 = 0.2,
#           FT 0.5 x 0.6 = 0.3
# The signs are scarab's (the foot rises in swing). Use with
#   scarab run --scenario configs/controller/alpha_robot_gains.yaml
# (a scenario file: keys left out keep their defaults).
controller:
  motor:
    overall_amplitude_rad: 1.0
    front:
      bc_amplitude: 0.5
      cf_amplitude: -0.5
      ft_amplitude: -0.5
    middle:
      bc_amplitude: 0.6
      cf_amplitude: 0.2
      ft_amplitude: 0.3
    hind:
      bc_amplitude: 0.6
      cf_amplitude: 0.2
      ft_amplitude: 0.3
