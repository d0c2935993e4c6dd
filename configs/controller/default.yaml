# Default parameters of the ball-rolling controller (scarab::ControllerParams).
# Units are in the key names; sources and ranges are in src/core/*.hpp.
# A key left out keeps its default; an unknown key is an error.
controller:
  variant: lcpg+roc          # lcpg | lcpg+roc | lcpg+roll | lcpg+pitch
  control_rate_hz: 60        # paper: 60 Hz
  tripod_delay_steps: 70     # tau (paper): second tripod starts 70 steps later
  cpg:
    modulatory_input: 0.203  # MI; period 28.0 steps, so tau = 2.50 periods (anti-phase)
    self_weight: 1.4         # w00 = w11
    cross_weight: 0.18       # w01 = -w10 = 0.18 + MI
    initial_output: 0.1
  pfn:
    pc1_threshold: 0.8       # protraction (swing) window
    pc2_threshold: 0.5       # lift window, contains PC1's
    max_up_steps: 20
    max_down_steps: 70
  motor:
    overall_amplitude_rad: 0.5
    front:
      walk_backward: true    # input neuron i = 1
      bc_bias_deg: 10
      cf_bias_deg: -75
      ft_bias_deg: 10
      bc_amplitude: 0.5
      cf_amplitude: 0.55
      ft_amplitude: 0.7
      bc_range_rad: {min: -0.35, max: 1.556}
      cf_range_rad: {min: -1.808, max: -0.549}
      ft_range_rad: {min: -1.556, max: 1.556}
    middle:
      walk_backward: false   # i = 0
      bc_bias_deg: 10
      cf_bias_deg: -35
      ft_bias_deg: -5
      bc_amplitude: 0.4
      cf_amplitude: 0.6
      ft_amplitude: 0.7
      bc_range_rad: {min: -0.212, max: 0.371}
      cf_range_rad: {min: -1.556, max: -0.015}
      ft_range_rad: {min: -1.556, max: 1.556}
    hind:
      walk_backward: false
      bc_bias_deg: 0
      cf_bias_deg: -35
      ft_bias_deg: 0
      bc_amplitude: 0.4
      cf_amplitude: 0.55
      ft_amplitude: 0.6
      bc_range_rad: {min: -1.286, max: 0.157}
      cf_range_rad: {min: -1.556, max: -0.015}
      ft_range_rad: {min: -1.556, max: 1.556}
  roc:
    imu_filter_alpha: 0.3    # weight of a new IMU sample
    roll_reference_deg: 0    # phi_r
    roll_deadband_deg: 10    # b (Eq. 3-4)
    k_cf_rad_per_deg: 0.03   # k_CF (Eq. 5-6)
    k_ft_rad_per_deg: 0.06   # k_FT
    pitch_reference_deg: 0   # theta_r; a trial sets it from the settled posture
    pitch_range_deg: 10      # delta (Eq. 8-9)
    pitch_alpha: 0.5         # alpha (Eq. 8-9)
