#pragma once
// One ball-rolling trial: place the robot in the rolling posture, then the
// one control loop (runtime::ControlLoop) on the simulated ALPHA: the ramp
// into the posture (a settling), the hold that measures theta_r, the gait at
// the control rate on the simulated IMU while the physics steps at its own
// rate; monitors end the trial on success or on a failure of the paper's
// kinds (Fig. 2F).
#include <algorithm>
#include <array>
#include <deque>
#include <memory>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/controller.hpp"
#include "core/gait.hpp"
#include "core/clock.hpp"
#include "core/plant.hpp"
#include "trial/failure.hpp"
#include "trial/measures.hpp"
#include "trial/scenario.hpp"
#include "trial/stroke.hpp"
#include "trial/wall.hpp"
#include "runtime/control_loop.hpp"
#include "runtime/plant_faults.hpp"
#include "sim/mujoco_robot.hpp"
#include "sim/world.hpp"

namespace scarab::experiments {

struct SupportPatterns {
  double tripod = 0.0;
  double atypical_tripod = 0.0;
  double other = 0.0;
};

/// A wall trial's outcome (paper Fig. 6; wall.hpp).
struct WallResult {
  /// Yaw relative to the wall's direction at the end, degrees (0 = parallel).
  double final_yaw_to_wall_deg = 0.0;
  /// The rule (the trial's success): the heading averaged over window_s
  /// after the ball met the wall within tolerance_deg; when, s.
  bool parallel = false;
  std::optional<double> parallel_time_s;
  /// The old rule (within the tolerance without a break for hold_s).
  bool parallel_by_hold = false;
  std::optional<double> parallel_by_hold_time_s;
  std::optional<double> contact_time_s;  ///< when the ball met the wall, s
  double window_s = 0.0;
  double hold_s = 0.0;
  double tolerance_deg = 0.0;
  double max_spread_deg = 0.0;
  /// The heading over the last whole window after the contact: axial mean
  /// and spread, degrees (absent before a whole window has passed).
  std::optional<double> last_window_mean_deg;
  std::optional<double> last_window_spread_deg;
  /// Yaw relative to the wall every trace_period_s of the trial, degrees.
  std::vector<double> yaw_to_wall_trace_deg;
  double trace_period_s = 0.0;
  /// ROC activity before and after the ball met the wall (activity_around).
  std::optional<ActivitySplit> activity;
};

struct TrialResult {
  bool success = false;
  Failure failure = Failure::None;
  std::string failure_detail;  // e.g. which MuJoCo warning
  /// The monitor that ended the trial (time_limit: none did). Running,
  /// written as null: an outcome asked for before the end, or a run of the
  /// real robot that ended otherwise than on its lost IMU (its
  /// failure_detail says how).
  TrialEnd ended_by = TrialEnd::Running;
  /// What the failure was classified by (failure.hpp).
  FailureSignals failure_signals;
  /// Rolling: how far the ball rolled from its start at the gait's
  /// beginning, m (horizontal). Walking: 0 (no ball).
  double ball_distance_m = 0.0;
  /// How far the torso travelled forward, along its heading at the gait's
  /// beginning, m (walking's distance; also measured while rolling).
  double body_distance_m = 0.0;
  /// The task's distance (the ball's rolling, the body's walking) over the
  /// trial's duration.
  double mean_speed_mps = 0.0;
  double mean_speed_leg_lengths_per_s = 0.0;
  double duration_s = 0.0;
  double cost_of_transport = 0.0;
  double froude = 0.0;
  SupportPatterns support;
  double roll_activation = 0.0;   // fraction of control steps
  double pitch_activation = 0.0;
  double robot_mass_kg = 0.0;
  double ball_mass_kg = 0.0;
  double leg_length_m = 0.0;
  /// Fig. 4: ball diameter and mass over leg length and robot mass; the
  /// ground's typical height difference over the leg length.
  double size_ratio = 0.0;
  double weight_ratio = 0.0;
  double terrain_roughness_ratio = 0.0;
  double pitch_reference_deg = 0.0;
  /// Control steps the gait was held for a silent IMU (imu_status).
  long imu_hold_steps = 0;
  /// The robot file's legs, in its order: the keys of every per-leg value.
  std::vector<LegSpec> legs;
  PerLeg<double> duty_factor{};
  /// Per leg, the realised stroke (RealizedStrokeMeter): the foot's travel
  /// relative to the torso along the rolling direction while in stance, and
  /// its slip over the ground or the ball, each per second of trial, m/s.
  PerLeg<double> stance_speed_mps{};
  PerLeg<double> slip_speed_mps{};
  /// Mean vertical loads per foot on the ball and the ground, and the share
  /// of steps the body leans on the ball (mean_loads).
  LoadShares loads;
  /// The torso's roll and pitch distributions (orientation_histogram).
  OrientationHistogram orientation;
  /// Wall scenario only.
  std::optional<WallResult> wall;
};

using FootContacts = PerLeg<sim::FootContact>;

/// What each leg stands on in stance: rolling, as the paper counts it
/// (Fig. 1E), the ground for a front leg and the ball for a middle or hind
/// leg; walking, the ground for every leg.
FootContacts supports_of(TaskKind task, const LegLayout& legs);
/// The legs whose support is the ground.
PerLeg<bool> ground_legs(const FootContacts& supports);
/// Stance: each foot on its support.
StanceFlags stance_of(const FootContacts& contacts, const FootContacts& supports);
/// The one definition of "on the ball": a middle or hind foot on it (the
/// body leaning on the ball is logged, not counted).
bool robot_on_ball(const FootContacts& contacts, const LegLayout& legs);
/// A middle or hind foot (a leg that walks on the ball) on the ground or
/// the wall, the world and not the ball: with robot_on_ball, what
/// OffBallWindow counts.
bool ball_legs_on_ground(const FootContacts& contacts, const LegLayout& legs);
/// trial.lost_ball_time_s in whole control steps (at least one): the
/// window of OffBallWindow and the steps without a foot on the ball after
/// which the robot has lost it.
std::size_t off_ball_window_steps(const Scenario& s);

/// One row per control step.
struct TrialSample {
  double time_s;
  sim::Vec3 ball;
  std::array<double, 4> ball_quat;  // w x y z
  sim::Vec3 body;
  double roll_deg, pitch_deg, yaw_deg;
  JointArray joint_angles;
  JointArray targets;
  FootContacts contacts;
  double m_left, m_right, sf_front, sf_back;
  /// Per leg: CPG outputs o0, o1 and the PSN's BC and lift drives (P11, P12).
  PerLeg<std::array<double, 4>> neural;
  /// Per leg: the controller commands swing (its "swing" signal, the PC
  /// neuron that lifts the leg is high).
  PerLeg<bool> commanded_swing;
  bool roll_inhibition;
  /// roll_control_active() / pitch_control_active() of this step.
  bool roll_active, pitch_active;
  /// The robot's body (thorax, head, abdomen) touches the ball: part of the
  /// paper's strategy, logged so that it can be measured.
  bool body_on_ball;
  /// The body (any of its segments, the thorax too) touches the ground
  /// (the floor or the terrain, not the wall).
  bool body_on_ground;
  /// Normal force of each foot's contacts (ground, ball and wall), N.
  PerLeg<double> foot_normal_force_n;
  /// Vertical load of each foot on the ball and on the ground, N.
  PerLeg<double> ball_load_n;
  PerLeg<double> ground_load_n;
  /// Each foot's centre, world frame, m (NaN on the robot).
  PerLeg<sim::Vec3> feet;
  double ball_distance_m;
  /// The torso's travel along its heading at the gait's beginning, m.
  double body_distance_m;
};

/// The controller's part of a sample (ROC signals, CPG and PSN outputs),
/// the same for a simulated trial and a run on the robot.
void record_controller(TrialSample& sample, const BallRollingController& controller);

struct TrialOutcome {
  TrialResult result;
  std::vector<TrialSample> samples;
  /// The scenario as run (with the measured pitch reference).
  Scenario resolved;
};

/// Called after every control step with the world and the step's sample
/// (e.g. to render video frames). Must not change the world.
using StepObserver = std::function<void(const sim::World&, const TrialSample&)>;

/// A trial one control step at a time (for viewers and tools); run_trial
/// drives it to the end. The constructor places the robot and runs the
/// loop's phases before the gait (the ramp, the pitch reference).
class TrialRunner {
 public:
  explicit TrialRunner(const Scenario& scenario);
  ~TrialRunner();
  TrialRunner(const TrialRunner&) = delete;
  TrialRunner& operator=(const TrialRunner&) = delete;

  /// True on success, on a failure, or at the time limit.
  bool finished() const;
  /// One control step: the plant's reading (IMU, joints), the control step
  /// (controller, safety), the plant's physics until the next control
  /// instant, logging, monitors.
  const TrialSample& step();
  /// Metrics over the samples so far.
  TrialOutcome outcome() const;
  /// The action on top of the controller from the next step on (the
  /// Python environment's; ControlStep::set_action).
  void set_action(const GaitAction& action) { loop_->set_action(action); }
  /// What the control loop's last tick did: its phase, the plant's reading
  /// as the controller got it (the simulated IMU), the IMU's status. The
  /// action acted on that tick only in the gait with a fresh IMU.
  const runtime::Tick& last_tick() const { return loop_->last_tick(); }
  /// The samples so far, one per control step.
  const std::vector<TrialSample>& samples() const { return samples_; }
  /// Ended by a monitor (success or a failure), not by the time limit.
  bool ended_by_monitor() const { return end_ != TrialEnd::Running; }
  /// The task's distance so far: the ball's (rolling) or the body's
  /// forward travel (walking), m.
  double task_distance_m() const;

  const sim::World& world() const { return *world_; }
  sim::World& world() { return *world_; }
  const Scenario& resolved() const { return scenario_; }

 private:
  /// The pushed-in-place (rolling) or stalled (walking) monitor: the task's
  /// distance grew less than stall_distance_m in the last stall_window_s
  /// (keeps the window's progress).
  bool stalled(double time_s, double distance_m);
  /// The task's monitors on this step's sample (the trial ends on them).
  void rolling_monitors(const TrialSample& sample);
  void walking_monitors(const TrialSample& sample);
  /// The simulated ALPHA behind the decorators of trial.faults.
  void make_plant();
  /// Places the robot, makes the plant and the loop, and runs the ramp to
  /// the posture and the pitch reference's hold; a MuJoCo error on the way,
  /// named with its stage, or empty.
  std::string place_and_settle();
  /// theta_r taken, the faults armed, the gait's starting figures kept.
  void begin_gait();
  /// The failure signals of the samples so far (the ball's NaN in walking).
  FailureSignals task_signals() const;
  /// Ends the trial as `how`: success, or the failure its signals give.
  void end(TrialEnd how);
  WallResult wall_result() const;

  Scenario scenario_;
  std::unique_ptr<sim::World> world_;
  SimulatedClock clock_;
  std::unique_ptr<sim::MujocoRobot> plant_;
  std::unique_ptr<sim::TorsoPush> push_;
  std::unique_ptr<runtime::ControlLatency> latency_;
  std::unique_ptr<runtime::ImuDropout> imu_dropout_;  // the outermost: what the loop drives
  std::unique_ptr<runtime::ControlLoop> loop_;
  double gait_start_s_ = 0.0;         // world time as the gait began, s
  double work_at_gait_start_j_ = 0.0;  // the actuators' positive work before the gait, J
  TrialResult result_;
  TrialEnd end_ = TrialEnd::Running;
  std::vector<TrialSample> samples_;
  sim::Vec3 ball_start_;
  sim::Vec3 body_start_{};
  double heading_start_rad_ = 0.0;  // the torso's yaw as the gait begins
  LegLayout legs_;
  FootContacts supports_{};
  long steps_ = 0, max_steps_ = 0;
  int warnings_after_settle_ = 0;
  OffBallWindow off_ball_;  // both lost-ball rules, over off_ball_window_steps
  GaitCounter gait_;
  RealizedStrokeMeter strokes_;
  WallMonitor wall_;
  std::deque<std::pair<double, double>> progress_;  // (time, distance)
};

TrialOutcome run_trial(const Scenario& scenario, const StepObserver& observer = {});

/// The trial's independent random streams, derived from its seed
/// (splitmix64): 1 the terrain, 2 the posture noise, 3 the IMU noise.
std::uint64_t stream_seed(long seed, std::uint64_t stream);
inline constexpr std::uint64_t kImuNoiseStream = 3;

/// The scenario's world: generated from its parameters (the uneven terrain
/// from the seed's terrain stream), or loaded from world.model_file.
std::unique_ptr<sim::World> make_world(const Scenario& scenario);

/// Places the robot in the rolling posture against the ball (no settling).
void place_robot(sim::World& world, const Scenario& scenario, const JointArray& posture);
/// Places the robot as the task starts it, in trial_start_posture: against
/// the ball (rolling), standing on the ground (walking). No settling.
void place_for_task(sim::World& world, const Scenario& scenario);
/// The rolling posture with the seed's noise (its stream 2,
/// trial.posture_noise_rad): where a trial places the robot.
JointArray trial_start_posture(const Scenario& scenario);
/// A simulated trial's configuration of the control loop: the ramp over
/// trial.settle_time_s from the placed posture (a settling), theta_r
/// measured over runtime::kPitchReferenceHoldS (unless
/// trial.measure_pitch_reference is false), the gait until the monitors end
/// the trial.
runtime::LoopPlan trial_loop_plan(const Scenario& scenario);

}  // namespace scarab::experiments
