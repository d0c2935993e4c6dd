#pragma once
// A scenario: everything a trial needs, so that (scenario, seed) -> result
// is a pure function. Saved whole beside every result (config.yaml), and
// read back by --scenario to replay a trial bit for bit.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/controller_params.hpp"
#include "config/robot_yaml.hpp"
#include "config/task_files.hpp"
#include "core/robot_description.hpp"
#include "sim/world_params.hpp"

namespace scarab::experiments {

/// What the robot does (configs/tasks/<name>.yaml): rolls the ball (the
/// paper's task; the default), or walks forward on the ground without an
/// object (the authors' walking). Names: config::kTaskNames.
enum class TaskKind { Rolling, Walking };

/// Faults beyond the paper, each off by default, so that a trial can test
/// the controller's robustness (issue "scarab paper"). IMU noise is
/// trial.imu_noise_deg.
struct FaultParams {
  /// IMU dropout: every imu_dropout_period_s of the gait the controller
  /// gets the last IMU reading again for this many control steps (0: none).
  /// The period and the push's time are our choice: 1 s, nearly two gait
  /// cycles (0.57 s each) into the gait, while the robot still rolls; on
  /// the lab's ALPHA the default condition falls at a median 1.8 s (seeds
  /// 1001-1020), so at the 5 s used until 2026-12-18 no trial still ran.
  /// A dropout must be shorter than its period; one that outlasts the
  /// robot file's safety.imu_lost_s (1 s) ends the trial as imu_lost, so
  /// it needs a period above that (e.g. 5 s and 90 steps).
  int imu_dropout_steps = 0;          ///< Range [0, 600], below the period's steps.
  double imu_dropout_period_s = 1.0;  ///< s. Range (0, 3600].
  /// Control latency: the servos get each target this many control steps
  /// late (the rolling posture until the first arrives). Range [0, 30].
  int control_latency_steps = 0;
  /// One servo weakened: "" for none, else its joint ("<leg>.<joint>" of
  /// the robot's legs: ALPHA's "L1.BC" .. "R3.FT"),
  /// whose torque limit is multiplied by servo_torque_factor (0: limp).
  std::string servo;
  double servo_torque_factor = 1.0;  ///< Range [0, 1].
  /// A lateral push on the torso along world +y (negative: -y), N, from
  /// push_time_s for push_duration_s of the gait (0: none).
  double push_force_n = 0.0;      ///< Range [-500, 500].
  double push_time_s = 1.0;       ///< s. Range [0, 3600].
  double push_duration_s = 0.2;   ///< s. Range (0, 10].
};

template <class V>
void visit_fields(V& v, FaultParams& f) {
  v.integer("imu_dropout_steps", f.imu_dropout_steps, 0, 600);
  v.number("imu_dropout_period_s", f.imu_dropout_period_s, 0.001, 3600.0);
  v.integer("control_latency_steps", f.control_latency_steps, 0, 30);
  v.text("servo", f.servo);
  v.number("servo_torque_factor", f.servo_torque_factor, 0.0, 1.0);
  v.number("push_force_n", f.push_force_n, -500.0, 500.0);
  v.number("push_time_s", f.push_time_s, 0.0, 3600.0);
  v.number("push_duration_s", f.push_duration_s, 0.001, 10.0);
}

struct TrialParams {
  /// Simulated time of gait (after the ramp and the pitch reference), s.
  /// Range (0, 3600].
  double time_limit_s = 60.0;
  /// The control loop's ramp to the posture, s (runtime::ControlLoop): the
  /// robot is placed in it with noise, so the ramp is a settling; then the
  /// posture is held runtime::kPitchReferenceHoldS for theta_r. The robot
  /// ramps over its robot file's safety.pose_duration_s from wherever it
  /// stands. Range [0, 10] (at least one control step).
  double settle_time_s = 1.5;
  /// Success: the ball rolled this far from its start, m (paper: 3.0).
  /// Range (0, 100].
  double success_distance_m = 3.0;
  /// Initial torso pitch, degrees head down, before settling: how far head
  /// down the robot is put against the ball (the paper: head down, body
  /// inclined against the ball). No source gives it: calibrated with the
  /// missing mass's position on the default condition and development
  /// seeds (scripts/calibrate.py, searched over 44-58 degrees; ARCHITECTURE.md
  /// "The lab's ALPHA: calibration"): the lab's ALPHA in its rolling pose
  /// rests against the ball from about 45 to 52 degrees; below it stands up
  /// on six legs, above it tips over its head. Range [0, 89].
  double initial_pitch_deg = 49.093;
  /// Gap left between the feet and the ball or ground when placing, m.
  double placement_gap_m = 0.003;  ///< Range [0, 0.1].
  /// Per-trial randomness (all drawn from the seed): Gaussian noise on the
  /// initial joint angles (rad), on the IMU's roll and pitch (degrees per
  /// 60 Hz sample), and a fresh uneven terrain.
  double posture_noise_rad = 0.02;  ///< Range [0, 0.5].
  double imu_noise_deg = 0.5;       ///< Range [0, 20].
  /// theta_r is the mean IMU pitch (with its noise) of the posture held for
  /// runtime::kPitchReferenceHoldS after the ramp, as the robot measures it
  /// (paper: the pitch of the static rolling posture); false keeps the
  /// controller's roc.pitch_reference_deg.
  bool measure_pitch_reference = true;
  /// Monitors. Fell sideways: |roll| beyond this, degrees. Range (0, 180].
  double sideways_roll_deg = 50.0;
  /// The robot lost the ball: no middle or hind foot has touched it for
  /// this long, or over this long its middle and hind feet stood on the
  /// ground in more control steps than on the ball (OffBallWindow), s;
  /// both counted in whole control steps (off_ball_window_steps). Range
  /// (0, 60].
  double lost_ball_time_s = 1.5;
  /// How a lost ball is classified (failure.hpp): the robot left the ball
  /// when the gap between them, along or across the rolling direction,
  /// grew by this many ball radii (one radius: the middle and hind feet,
  /// which rest on the ball's upper half, can no longer reach it; our
  /// choice). Range (0, 10].
  double fall_offset_ball_radii = 1.0;
  /// ... or the body pitched off: its pitch changed this much from the
  /// pitch reference, degrees (it stood up off the ball or tipped over its
  /// head; our choice). Range (0, 180].
  double pitch_off_deg = 30.0;
  /// Pushed in place: the ball moved less than this in the last window.
  double stall_distance_m = 0.15;  ///< Range [0, 10].
  double stall_window_s = 12.0;    ///< Range (0, 3600].
  /// Simulation sanity: a ball faster than this, m/s, means the contact
  /// solver released energy (a walking robot pushes at a few cm/s).
  double max_ball_speed_mps = 1.5;  ///< Range (0, 100].
  /// Wall scenario (paper Fig. 6; wall.hpp): after the ball has met the
  /// wall, the trial succeeds once the robot's heading averaged over
  /// parallel_window_s lies within parallel_tolerance_deg of the wall's
  /// direction (the paper judged it by eye from video: 5 s is about nine
  /// gait cycles of 0.57 s, and longer than the 4-5 s over which the
  /// heading was seen to wander +-15-20 degrees); the 3 m criterion and
  /// the pushed-in-place monitor do not apply to it (the wall stops the
  /// ball). parallel_hold_s: the rule until 2026-12-17, within the
  /// tolerance without a break this long, recorded beside it.
  double parallel_tolerance_deg = 10.0;  ///< degrees. Range (0, 90].
  double parallel_window_s = 5.0;        ///< s. Range (0, 60].
  /// ... with the heading's spread (circular standard deviation) over the
  /// window at most this, degrees: a heading that sweeps through the wall's
  /// direction is not parallel. The robot's wander at the wall, +-15-20
  /// degrees, is about 12 rms; our choice. Range (0, 90].
  double parallel_spread_deg = 20.0;
  double parallel_hold_s = 2.0;          ///< s. Range (0, 60].
  FaultParams faults;
};

/// The largest seed: 2^31 - 1, so that a seed fits every int that holds it.
inline constexpr long kMaxSeed = 2147483647L;

struct Scenario {
  /// The task. A document that names it reads its task file first
  /// (set_task), then its own values over it.
  TaskKind task = TaskKind::Rolling;
  /// Seed of every random draw of the trial. Range [0, 2^31 - 1].
  long seed = 1;
  sim::WorldParams world;
  ControllerParams controller;
  TrialParams trial;
  /// The robot file the robot was read from ("": ALPHA's, built in). A
  /// scenario file that names one reads it first, then its own robot
  /// section over it.
  std::string robot_file;
  /// The robot: its bodies and joints (the simulated model), its servos
  /// (whose limits the controller's motor neurons, the simulated joints and
  /// the real servos all use) and the hardware's safety limits.
  RobotDescription robot = alpha_robot_description();
};

/// Lists every field once (see config/yaml_io.hpp).
template <class V>
void visit_fields(V& v, sim::SurfaceFriction& f) {
  v.number("laminate", f.laminate, 0.0, 3.0);
  v.number("soil", f.soil, 0.0, 3.0);
  v.number("pvc_ball", f.pvc_ball, 0.0, 3.0);
  v.number("fibreglass_ball", f.fibreglass_ball, 0.0, 3.0);
  v.number("wall", f.wall, 0.0, 3.0);
}

template <class V>
void visit_fields(V& v, sim::BallSurfaceFriction& f) {
  v.number("laminate", f.laminate, 0.0, 3.0);
  v.number("soil", f.soil, 0.0, 3.0);
  v.number("wall", f.wall, 0.0, 3.0);
  v.number("rolling_laminate", f.rolling_laminate, 0.0, 0.5);
}

template <class V>
void visit_fields(V& v, sim::FrictionTable& t) {
  v.section("rubber", [&] { visit_fields(v, t.rubber); });
  v.section("fin_ray", [&] { visit_fields(v, t.fin_ray); });
  v.section("silicone", [&] { visit_fields(v, t.silicone); });
  v.section("shell", [&] { visit_fields(v, t.shell); });
  v.section("pvc_ball", [&] { visit_fields(v, t.pvc_ball); });
  v.section("fibreglass_ball", [&] { visit_fields(v, t.fibreglass_ball); });
  v.number("shell_shell", t.shell_shell, 0.0, 3.0);
  v.number("soil_rolling_added", t.soil_rolling_added, 0.0, 0.5);
}

template <class V>
void visit_fields(V& v, sim::BallParams& b) {
  v.number("diameter_m", b.diameter_m, 0.05, 3.0);
  v.number("mass_kg", b.mass_kg, 0.01, 100.0);
  v.number("contact_timeconst_s", b.contact_timeconst_s, 0.002, 1.0);
  v.number("contact_dampratio", b.contact_dampratio, 0.05, 5.0);
  v.number("contact_impedance", b.contact_impedance, 0.5, 0.9999);
}

template <class V>
void visit_fields(V& v, sim::TerrainParams& t) {
  v.number("bump_height_m", t.bump_height_m, 0.0, 0.2);
  v.number("bump_scale_m", t.bump_scale_m, 0.01, 5.0);
  v.number("field_size_m", t.field_size_m, 1.0, 100.0);
  v.integer("field_cells", t.field_cells, 16, 2048);
  v.number("wall_distance_m", t.wall_distance_m, 0.35, 20.0);
  v.number("wall_angle_deg", t.wall_angle_deg, -80.0, 80.0);
  v.choice("sphere_contacts", t.sphere_contacts, sim::kHeightfieldContactsNames);
}

template <class V>
void visit_fields(V& v, sim::FeetParams& f) {
  v.number("tarsus_length_m", f.tarsus_length_m, 0.005, 0.3);
  v.number("tarsus_pad_width_m", f.tarsus_pad_width_m, 0.005, 0.3);
  v.number("tarsus_stiffness_nm_per_rad", f.tarsus_stiffness_nm_per_rad, 0.001, 100.0);
  v.number("tarsus_damping_nms_per_rad", f.tarsus_damping_nms_per_rad, 0.0, 10.0);
  v.number("tarsus_range_deg", f.tarsus_range_deg, 1.0, 90.0);
  v.number("tarsus_mass_kg", f.tarsus_mass_kg, 0.001, 1.0);
  v.number("soft_pad_radius_m", f.soft_pad_radius_m, 0.003, 0.1);
  v.number("soft_pad_timeconst_s", f.soft_pad_timeconst_s, 0.002, 1.0);
  v.number("soft_pad_mass_kg", f.soft_pad_mass_kg, 0.0, 1.0);
}

template <class V>
void visit_fields(V& v, sim::SolverParams& s) {
  v.choice("jacobian", s.jacobian, sim::kConstraintJacobianNames);
  v.integer("iterations", s.iterations, 1, 1000);
  v.number("tolerance", s.tolerance, 1e-12, 1e-3);
}

template <class V>
void visit_fields(V& v, sim::WorldParams& w) {
  v.text("model_file", w.model_file);
  v.choice("object", w.object, sim::kObjectKindNames);
  v.number("cylinder_length_m", w.cylinder_length_m, 0.05, 3.0);
  v.choice("ball", w.ball_kind, sim::kBallKindNames);
  v.choice("terrain", w.terrain_kind, sim::kTerrainKindNames);
  v.choice("legs", w.leg_setup, sim::kLegSetupNames);
  v.number("timestep_s", w.timestep_s, 0.0001, 0.002);
  // Positive: the cost of transport and the load shares divide by the weight.
  v.number("gravity_mps2", w.gravity_mps2, 0.01, 100.0);
  v.section("solver", [&] { visit_fields(v, w.solver); });
  v.section("ball_params", [&] { visit_fields(v, w.ball); });
  v.section("terrain_params", [&] { visit_fields(v, w.terrain); });
  v.section("feet", [&] { visit_fields(v, w.feet); });
  v.section("friction", [&] { visit_fields(v, w.friction); });
}

template <class V>
void visit_fields(V& v, TrialParams& t) {
  v.number("time_limit_s", t.time_limit_s, 0.001, 3600.0);
  v.number("settle_time_s", t.settle_time_s, 0.0, 10.0);
  v.number("success_distance_m", t.success_distance_m, 0.001, 100.0);
  v.number("initial_pitch_deg", t.initial_pitch_deg, 0.0, 89.0);
  v.number("placement_gap_m", t.placement_gap_m, 0.0, 0.1);
  v.number("posture_noise_rad", t.posture_noise_rad, 0.0, 0.5);
  v.number("imu_noise_deg", t.imu_noise_deg, 0.0, 20.0);
  v.boolean("measure_pitch_reference", t.measure_pitch_reference);
  v.number("sideways_roll_deg", t.sideways_roll_deg, 0.001, 180.0);
  v.number("lost_ball_time_s", t.lost_ball_time_s, 0.001, 60.0);
  v.number("fall_offset_ball_radii", t.fall_offset_ball_radii, 0.001, 10.0);
  v.number("pitch_off_deg", t.pitch_off_deg, 0.001, 180.0);
  v.number("stall_distance_m", t.stall_distance_m, 0.0, 10.0);
  v.number("stall_window_s", t.stall_window_s, 0.001, 3600.0);
  v.number("max_ball_speed_mps", t.max_ball_speed_mps, 0.001, 100.0);
  v.number("parallel_tolerance_deg", t.parallel_tolerance_deg, 0.001, 90.0);
  v.number("parallel_window_s", t.parallel_window_s, 0.001, 60.0);
  v.number("parallel_spread_deg", t.parallel_spread_deg, 0.001, 90.0);
  v.number("parallel_hold_s", t.parallel_hold_s, 0.001, 60.0);
  v.section("faults", [&] { visit_fields(v, t.faults); });
}

template <class V>
void visit_fields(V& v, Scenario& s) {
  v.choice("task", s.task, config::kTaskNames);
  v.integer("seed", s.seed, 0L, kMaxSeed);
  v.section("world", [&] { visit_fields(v, s.world); });
  v.section("controller", [&] { visit_fields(v, s.controller); });
  v.section("trial", [&] { visit_fields(v, s.trial); });
  v.text("robot_file", s.robot_file);
  v.section("robot", [&] { visit_fields(v, s.robot); });
}

/// The default scenario: soft ball, flat floor, FL legs, LCPG+ROC, seed 1.
Scenario default_scenario();

/// The joint index of trial.faults.servo ("<leg>.<joint>"), none if it is
/// empty or unknown.
std::optional<std::size_t> faulty_servo_index(const FaultParams& f, const RobotDescription& robot);

/// The push's window in whole control steps of the gait, [first, end): its
/// edges each rounded to the nearest step.
struct StepWindow {
  long first = 0, end = 0;
};
StepWindow push_window_steps(const FaultParams& f, double control_rate_hz);

/// Reads a scenario file: the named ball's preset first, then every value
/// the file gives. Throws config::ConfigError naming file, key and range.
Scenario load_scenario(const std::string& path);
/// The same over s (e.g. after a task's preset): a robot file or task the
/// file names is read first, then its values.
void read_scenario_file(Scenario& s, const std::string& path);
/// A scenario from a document's text (config.yaml's), over the defaults;
/// ConfigError naming `source` and the field.
Scenario scenario_from_yaml(const std::string& text, const std::string& source);

/// Sets the ball kind and its preset values.
void set_ball(Scenario& s, sim::BallKind kind);

/// Sets the task and its preset: the controller back to its defaults (the
/// rolling one), the object a ball, the body joints at the robot file's
/// angles, then the task file's values (configs/tasks/<name>.yaml, built
/// in) over them.
void set_task(Scenario& s, TaskKind kind);

/// Sets the robot from a robot file ("" for ALPHA's, built in), then the
/// current task file's robot values over it (walking: the body pose);
/// throws config::ConfigError naming the file and key.
void set_robot_file(Scenario& s, const std::string& path);

/// Applies "KEY=VALUE" (KEY a dotted path such as trial.time_limit_s or
/// controller.cpg.modulatory_input) with the same checks as a file.
void apply_override(Scenario& s, const std::string& assignment);

/// Cross-field checks (controller consistency, ball physics); throws.
void check_scenario(const Scenario& s, const std::string& source);

std::string scenario_to_yaml(const Scenario& s);

}  // namespace scarab::experiments
