#pragma once
// One ball-rolling trial: place the robot in the rolling posture, let it
// settle, then run the controller at its rate on the simulated IMU while the
// physics steps at its own rate; monitors end the trial on success or on a
// failure of the paper's kinds (Fig. 2F).
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/controller.hpp"
#include "experiments/scenario.hpp"
#include "sim/world.hpp"

namespace scarab::experiments {

enum class Failure { None, FellOffPitch, FellSideways, PushedInPlace, SimUnstable, Timeout };
inline constexpr std::array<std::string_view, 6> kFailureNames = {
    "none", "fell_off_pitch", "fell_sideways", "pushed_in_place", "sim_unstable", "timeout"};

struct SupportPatterns {
  double tripod = 0.0;
  double atypical_tripod = 0.0;
  double other = 0.0;
};

struct TrialResult {
  bool success = false;
  Failure failure = Failure::None;
  std::string failure_detail;  // e.g. which MuJoCo warning
  double ball_distance_m = 0.0;
  double mean_speed_mps = 0.0;
  double duration_s = 0.0;
  double cost_of_transport = 0.0;
  double froude = 0.0;
  SupportPatterns support;
  double roll_activation = 0.0;   // fraction of control steps
  double pitch_activation = 0.0;
  double robot_mass_kg = 0.0;
  double ball_mass_kg = 0.0;
  double leg_length_m = 0.0;
  double pitch_reference_deg = 0.0;
  std::array<double, kLegCount> duty_factor{};
  /// Wall scenario: final yaw of the robot relative to the wall's direction
  /// (degrees, 0 = parallel) and whether it ended parallel.
  std::optional<double> final_wall_yaw_deg;
  std::optional<bool> parallel_to_wall;
};

/// One row per control step.
struct TrialSample {
  double time_s;
  sim::Vec3 ball;
  sim::Vec3 body;
  double roll_deg, pitch_deg, yaw_deg;
  JointArray joint_angles;
  JointArray targets;
  std::array<sim::FootContact, kLegCount> contacts;
  double m_left, m_right, sf_front, sf_back;
  bool roll_inhibition;
  double ball_distance_m;
};

struct TrialOutcome {
  TrialResult result;
  std::vector<TrialSample> samples;
  /// The scenario as run (with the measured pitch reference).
  Scenario resolved;
};

/// Called after every control step with the world and the step's sample
/// (e.g. to render video frames). Must not change the world.
using StepObserver = std::function<void(const sim::World&, const TrialSample&)>;

TrialOutcome run_trial(const Scenario& scenario, const StepObserver& observer = {});

/// Places the robot in the rolling posture against the ball (no settling).
void place_robot(sim::World& world, const Scenario& scenario, const JointArray& posture);

}  // namespace scarab::experiments
