#pragma once
// Robot orientation control (ROC), paper equations 2-11. Inputs are the IMU's
// roll phi and pitch theta in degrees; nothing else is sensed.
//
// Roll (Eq. 2-6):
//   e_phi = phi_r - phi_f                                  (Eq. 2)
//   m_L = ReLU(-e_phi - b),  m_R = ReLU(e_phi - b)         (Eq. 3, 4)
//   CF_L1 += k_CF m_L, FT_L1 += k_FT m_L                    (Eq. 5)
//   CF_R1 += k_CF m_R, FT_R1 += k_FT m_R                    (Eq. 6)
//   and, when |e_phi| > b, shunting inhibition holds the middle and hind legs
//   at their motor-neuron biases (no pushing while tilted).
// Pitch (Eq. 7-11):
//   e_theta = theta_r - theta_f                            (Eq. 7)
//   sf_F(t) = alpha * clip(1 - e_theta / delta) + (1 - alpha) sf_F(t-1)   (Eq. 8)
//   sf_B(t) = alpha * clip(1 + e_theta / delta) + (1 - alpha) sf_B(t-1)   (Eq. 9)
//   BC amplitude of the front legs *= sf_F, of middle and hind *= sf_B (Eq. 10, 11)
// clip limits to [0, 1]. The facts write the targets as min(+-e/delta + 1, 1)
// with the opposite signs, but state the behaviour as "e_theta = +10 zeroes
// sf_F, -10 zeroes sf_B"; we implement the stated behaviour (a positive error
// stops the front legs' BC swing).
//
// phi_f and theta_f are the IMU angles after a first-order low-pass filter.
// A non-finite sample is ignored: the filter holds its last value and the
// fault flag is raised for that step.
namespace scarab {

struct RocParams {
  /// Weight of a new IMU sample in the low-pass filter, dimensionless
  /// (paper-facts: 0.3 on the robot, 0.05 in the authors' simulation; we use
  /// the robot's value in both). Range (0, 1].
  double imu_filter_alpha = 0.3;
  /// phi_r, degrees: the roll to hold (level). Range [-45, 45].
  double roll_reference_deg = 0.0;
  /// b, degrees: dead band of the roll pathway and threshold of the middle /
  /// hind inhibition (paper Eq. 3-4: 10). Range [0, 45].
  double roll_deadband_deg = 10.0;
  /// k_CF, rad per degree of m: front CF raise per degree of roll beyond the
  /// dead band. Our choice (the facts give 0.1 in an unnormalised unit):
  /// 0.03 rad/deg, so 5 degrees beyond the band lift the femur 0.15 rad.
  /// Range [-0.2, 0.2].
  double k_cf_rad_per_deg = 0.03;
  /// k_FT, rad per degree: twice k_CF as in the authors' simulation (facts).
  /// Range [-0.4, 0.4].
  double k_ft_rad_per_deg = 0.06;
  /// theta_r, degrees: pitch of the static initial rolling posture (paper);
  /// a trial measures it after settling and writes it here. Range [-90, 90].
  double pitch_reference_deg = 0.0;
  /// delta, degrees: pitch error that zeroes a scale factor (facts: 10).
  /// Range (0, 90].
  double pitch_range_deg = 10.0;
  /// alpha of Eq. 8-9, weight of the new target in the scale factors' low-pass
  /// (facts: 0.5). Range (0, 1].
  double pitch_alpha = 0.5;
};

struct RocState {
  bool has_sample = false;  // a finite IMU sample has been seen since reset
  double roll_filtered_deg = 0.0;
  double pitch_filtered_deg = 0.0;
  double sf_front = 1.0;
  double sf_back = 1.0;
};

struct RocOutput {
  double roll_error_deg = 0.0;
  double pitch_error_deg = 0.0;
  double m_left = 0.0;
  double m_right = 0.0;
  bool roll_inhibition = false;
  double sf_front = 1.0;
  double sf_back = 1.0;
  bool imu_fault = false;
};

RocState roc_initial_state();

/// One ROC update. roll_enabled / pitch_enabled select the pathways (the
/// controller variants); a disabled pathway outputs its neutral values
/// (m = 0, no inhibition, sf = 1). The filter always runs so that the
/// signals can be logged. No allocation.
RocOutput roc_step(const RocParams& params, bool roll_enabled, bool pitch_enabled,
                   double roll_deg, double pitch_deg, RocState& state);

}  // namespace scarab
