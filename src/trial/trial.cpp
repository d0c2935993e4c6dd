#include "trial/trial.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

#include "config/yaml_io.hpp"
#include "core/units.hpp"
#include "sim/placement.hpp"

namespace scarab::experiments {
namespace {

/// Below this distance, m, the cost of transport is not defined (reported 0).
constexpr double kMinTransportDistanceM = 1e-6;

double horizontal_distance(const sim::Vec3& a, const sim::Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

/// b's offset from a along the horizontal heading (yaw, rad), m.
double distance_along(const sim::Vec3& a, const sim::Vec3& b, double heading_rad) {
  return (b.x - a.x) * std::cos(heading_rad) + (b.y - a.y) * std::sin(heading_rad);
}

}  // namespace

std::uint64_t stream_seed(long seed, std::uint64_t stream) {
  std::uint64_t z = static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ULL + stream * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void record_controller(TrialSample& sample, const BallRollingController& controller) {
  sample.m_left = controller.signal_by_index(kMLeftSignal);
  sample.m_right = controller.signal_by_index(kMRightSignal);
  sample.sf_front = controller.signal_by_index(kSfFrontSignal);
  sample.sf_back = controller.signal_by_index(kSfBackSignal);
  sample.roll_inhibition = controller.signal_by_index(kRollInhibitionSignal) > 0.0;
  sample.roll_active = controller.signal_by_index(kRollActiveSignal) > 0.0;
  sample.pitch_active = controller.signal_by_index(kPitchActiveSignal) > 0.0;
  const ControllerState& st = controller.state();
  for (std::size_t l = 0; l < controller.legs().count; ++l) {
    sample.neural[l] = {st.cpg[l].output[0], st.cpg[l].output[1], st.pfn[l].psn[10], st.pfn[l].psn[11]};
    sample.commanded_swing[l] = controller.signal_by_index(leg_signal_index(l, kSwingLegSignal)) > 0.0;
  }
}

FootContacts supports_of(TaskKind task, const LegLayout& legs) {
  // Unused entries (beyond the robot's legs) stay None: no stance.
  FootContacts supports{};
  for (std::size_t l = 0; l < legs.count; ++l) {
    const bool on_ball = task == TaskKind::Rolling && legs.role[l] != LegGroup::Front;
    supports[l] = on_ball ? sim::FootContact::Ball : sim::FootContact::Ground;
  }
  return supports;
}

PerLeg<bool> ground_legs(const FootContacts& supports) {
  PerLeg<bool> ground{};
  for (std::size_t l = 0; l < kMaxLegs; ++l) ground[l] = supports[l] == sim::FootContact::Ground;
  return ground;
}

StanceFlags stance_of(const FootContacts& contacts, const FootContacts& supports) {
  StanceFlags stance{};
  for (std::size_t l = 0; l < kMaxLegs; ++l) {
    stance[l] = supports[l] != sim::FootContact::None && contacts[l] == supports[l];
  }
  return stance;
}

/// A leg that walks on the ball (every leg but the front ones) touches a
/// surface for which `counts(contact)` holds.
template <typename Counts>
static bool ball_legs_touch(const FootContacts& contacts, const LegLayout& legs, Counts counts) {
  for (std::size_t l = 0; l < legs.count; ++l) {
    if (legs.role[l] != LegGroup::Front && counts(contacts[l])) return true;
  }
  return false;
}

bool robot_on_ball(const FootContacts& contacts, const LegLayout& legs) {
  return ball_legs_touch(contacts, legs, [](sim::FootContact c) { return c == sim::FootContact::Ball; });
}

bool ball_legs_on_ground(const FootContacts& contacts, const LegLayout& legs) {
  return ball_legs_touch(contacts, legs,
                         [](sim::FootContact c) { return c == sim::FootContact::Ground || c == sim::FootContact::Wall; });
}

std::size_t off_ball_window_steps(const Scenario& s) {
  const long steps = std::lround(s.trial.lost_ball_time_s * s.controller.control_rate_hz);
  return static_cast<std::size_t>(std::max(1L, steps));
}

void place_robot(sim::World& world, const Scenario& s, const JointArray& posture) {
  const PerLeg<bool> ground = ground_legs(supports_of(TaskKind::Rolling, leg_layout(s.robot)));
  sim::place_robot(world, posture, {s.trial.initial_pitch_deg, s.trial.placement_gap_m}, ground);
}

JointArray trial_start_posture(const Scenario& s) {
  JointArray noisy = rolling_posture(s.controller, leg_layout(s.robot));
  std::mt19937_64 posture_rng(stream_seed(s.seed, 2));
  std::normal_distribution<double> posture_noise(0.0, 1.0);
  // Only the robot's joints: the draws, in joint order, are part of the replay.
  for (std::size_t k = 0; k < s.robot.leg_joint_count(); ++k) {
    noisy[k] += s.trial.posture_noise_rad * posture_noise(posture_rng);
  }
  return noisy;
}

runtime::LoopPlan trial_loop_plan(const Scenario& s) {
  runtime::LoopPlan plan;
  plan.control_rate_hz = s.controller.control_rate_hz;
  plan.ramp_s = s.trial.settle_time_s;
  plan.pitch_reference_s = s.trial.measure_pitch_reference ? runtime::kPitchReferenceHoldS : 0.0;
  plan.gait_steps = -1;  // the trial's monitors end it
  return plan;
}

std::unique_ptr<sim::World> make_world(const Scenario& s) {
  if (s.world.model_file.empty()) return std::make_unique<sim::World>(s.world, s.robot, stream_seed(s.seed, 1));
  auto world = std::make_unique<sim::World>(s.world.model_file);
  // The controller drives the robot file's legs in its order: the model
  // must have those legs, in that order.
  std::string model_legs, file_legs;
  for (std::size_t l = 0; l < world->leg_count(); ++l) model_legs += (l ? " " : "") + world->leg_name(l);
  for (std::size_t l = 0; l < s.robot.leg_count(); ++l) file_legs += (l ? " " : "") + s.robot.legs[l].name;
  if (model_legs != file_legs) {
    throw config::ConfigError(s.world.model_file + ": world.model_file: its legs (" + model_legs +
                              ") are not the robot file's (" + file_legs + ")");
  }
  world->set_imu_mount(s.robot.imu);
  return world;
}

TrialRunner::TrialRunner(const Scenario& scenario)
    : scenario_(scenario),
      world_(make_world(scenario_)),
      legs_(leg_layout(scenario_.robot)),
      supports_(supports_of(scenario_.task, legs_)),
      off_ball_(off_ball_window_steps(scenario)),
      gait_(legs_),
      strokes_(ground_legs(supports_), legs_.count),
      wall_(WallRule{scenario.trial.parallel_tolerance_deg, scenario.trial.parallel_window_s,
                     scenario.trial.parallel_hold_s, scenario.trial.parallel_spread_deg}) {
  if (const std::string sim_error = place_and_settle(); !sim_error.empty()) {
    end(TrialEnd::Unstable);
    result_.failure_detail = sim_error;
    return;
  }
  begin_gait();
}

std::string TrialRunner::place_and_settle() {
  const Scenario& s = scenario_;
  // A MuJoCo error (its solver's stack outgrown, ...) while placing or
  // settling ends the trial as unstable with its record, as a warning does,
  // so that a sweep goes on (its message: "MuJoCo error: ...").
  std::string sim_error;
  try {
    place_for_task(*world_, s);
  } catch (const sim::SimError& e) {
    sim_error = std::string(e.what()) + " while placing the robot";
  }
  make_plant();
  loop_ = std::make_unique<runtime::ControlLoop>(s.controller, s.robot, trial_loop_plan(s));
  BodyGoals body{};  // fixed in the model at their hold angles
  for (std::size_t j = 0; j < kBodyJointCount; ++j) body[j] = s.robot.body[j].hold_rad;
  loop_->start(plant_->joint_angles(), body, clock_.now_s());
  // As on the robot: the ramp to the posture (from the placed one, so a
  // settling) and the hold that measures theta_r, through the plant.
  try {
    while (sim_error.empty() &&
           (loop_->phase() == runtime::Phase::ToPosture || loop_->phase() == runtime::Phase::PitchReference)) {
      loop_->tick(*imu_dropout_, clock_);
    }
  } catch (const sim::SimError& e) {
    sim_error = std::string(e.what()) + " while settling";
  }
  return sim_error;
}

void TrialRunner::begin_gait() {
  Scenario& s = scenario_;
  s.controller.roc.pitch_reference_deg = result_.pitch_reference_deg = loop_->pitch_reference_deg();
  if (const auto servo = faulty_servo_index(s.trial.faults, s.robot)) {
    world_->scale_servo_torque(*servo, s.trial.faults.servo_torque_factor);
  }
  // The gait begins: its faults are timed from here.
  imu_dropout_->arm();
  latency_->arm();
  push_->arm();
  gait_start_s_ = world_->time();
  work_at_gait_start_j_ = plant_->positive_work_j();
  ball_start_ = world_->ball_position();
  body_start_ = world_->torso_position();
  heading_start_rad_ = deg_to_rad(world_->torso_yaw_deg());
  max_steps_ = static_cast<long>(std::ceil(s.trial.time_limit_s * s.controller.control_rate_hz));
  warnings_after_settle_ = world_->warning_count();
  if (warnings_after_settle_ > 0) {
    end(TrialEnd::Unstable);
    result_.failure_detail = world_->first_warning() + " while settling";
  }
}

void place_for_task(sim::World& world, const Scenario& s) {
  const JointArray posture = trial_start_posture(s);
  if (s.task == TaskKind::Walking) {
    world.stand_on_ground(posture, 0.0);
  } else {
    place_robot(world, s, posture);
  }
}

void TrialRunner::make_plant() {
  const Scenario& s = scenario_;
  const FaultParams& f = s.trial.faults;
  const double rate = s.controller.control_rate_hz;
  plant_ = std::make_unique<sim::MujocoRobot>(*world_, rate, s.trial.imu_noise_deg,
                                              stream_seed(s.seed, kImuNoiseStream));
  const StepWindow push = push_window_steps(f, rate);
  push_ = std::make_unique<sim::TorsoPush>(*plant_, *world_, f.push_force_n, push.first, push.end);
  latency_ = std::make_unique<runtime::ControlLatency>(*push_, f.control_latency_steps);
  imu_dropout_ = std::make_unique<runtime::ImuDropout>(*latency_, f.imu_dropout_steps,
                                                       std::lround(f.imu_dropout_period_s * rate), rate);
}

TrialRunner::~TrialRunner() = default;

namespace {
/// The task's distance: the ball's (rolling), the body's forward travel (walking).
double task_distance(TaskKind task, double ball_m, double body_m) { return task == TaskKind::Walking ? body_m : ball_m; }
}  // namespace

double TrialRunner::task_distance_m() const {
  if (samples_.empty()) return 0.0;
  return task_distance(scenario_.task, samples_.back().ball_distance_m, samples_.back().body_distance_m);
}

bool TrialRunner::finished() const {
  return end_ != TrialEnd::Running || steps_ >= max_steps_ || loop_->done();
}

const TrialSample& TrialRunner::step() {
  const Scenario& s = scenario_;
  sim::World& world = *world_;
  std::string sim_error;  // a MuJoCo error in this step's physics
  try {
    loop_->tick(*imu_dropout_, clock_);
  } catch (const sim::SimError& e) {
    sim_error = e.what();
  }
  const runtime::Tick& tick = loop_->last_tick();
  const bool imu_lost = loop_->fault() == runtime::LoopFault::ImuLost;
  result_.imu_hold_steps = loop_->imu_hold_steps();
  const JointArray& targets = tick.goals;
  const BallRollingController& controller = loop_->control().controller();
  ++steps_;

  TrialSample sample;
  sample.time_s = world.time() - gait_start_s_;
  sample.ball = world.ball_position();
  sample.ball_quat = world.ball_quat();
  sample.body = world.torso_position();
  world.torso_roll_pitch_deg(sample.roll_deg, sample.pitch_deg);
  sample.yaw_deg = world.torso_yaw_deg();
  sample.joint_angles = plant_->joint_angles();  // after the physics step
  sample.targets = targets;
  const sim::FeetReading feet = world.feet();
  sample.contacts = feet.contact;
  record_controller(sample, controller);
  sample.body_on_ball = world.body_touches_ball();
  sample.body_on_ground = world.body_touches_ground();
  sample.foot_normal_force_n = feet.normal_force_n;
  sample.ball_load_n = feet.ball_load_n;
  sample.ground_load_n = feet.ground_load_n;
  sample.ball_distance_m = world.has_ball() ? horizontal_distance(sample.ball, ball_start_) : 0.0;
  sample.body_distance_m = distance_along(body_start_, sample.body, heading_start_rad_);

  const StanceFlags stance = stance_of(sample.contacts, supports_);
  gait_.add(stance, sample.roll_active, sample.pitch_active);
  sample.feet = world.foot_positions();
  if (s.world.object == sim::ObjectKind::Ball) strokes_.add(sample.ball, sample.ball_quat, sample.body, sample.feet, stance);
  samples_.push_back(sample);

  // Monitors: the simulation's sanity and the loop's faults, then the task's.
  const bool finite = std::isfinite(sample.body.x) && world.state_is_finite();
  if (!sim_error.empty()) {
    end(TrialEnd::Unstable);
    result_.failure_detail = sim_error;
  } else if (!finite || world.warning_count() > warnings_after_settle_) {
    end(TrialEnd::Unstable);
    result_.failure_detail = finite ? world.first_warning() : "non-finite state";
  } else if (world.ball_horizontal_speed_mps() > s.trial.max_ball_speed_mps) {
    // A legged robot cannot throw a ball this fast: the contact solver has
    // released energy (e.g. deep penetration). Count it as unstable.
    end(TrialEnd::Unstable);
    result_.failure_detail = "implausible ball speed";
  } else if (imu_lost) {
    // The robot exits 3 on this tick, the first of its ramp back to the
    // posture (the same loop); the trial ends with the fault here.
    end(TrialEnd::ImuLost);
    result_.failure_detail = "IMU silent for " + std::to_string(loop_->lost_imu_age_s()) + " s";
  } else if (s.task == TaskKind::Walking) {
    walking_monitors(sample);
  } else {
    rolling_monitors(sample);
  }
  return samples_.back();
}

void TrialRunner::rolling_monitors(const TrialSample& sample) {
  const Scenario& s = scenario_;
  // Both lost-ball rules count control steps (off_ball_window_steps), so
  // that neither depends on how a step's time rounds.
  off_ball_.add(robot_on_ball(sample.contacts, legs_), ball_legs_on_ground(sample.contacts, legs_));
  if (std::abs(sample.roll_deg) > s.trial.sideways_roll_deg) {
    end(TrialEnd::RollBeyondLimit);
  } else if (off_ball_.off_ball_longer_than_window()) {
    end(TrialEnd::LostBall);
  } else if (off_ball_.stands_on_ground()) {
    end(TrialEnd::OnGround);
  } else if (sample.body_on_ground) {
    end(TrialEnd::BodyOnGround);
  } else if (s.world.terrain_kind == sim::TerrainKind::Wall) {
    wall_.add(sample.time_s, yaw_to_wall_deg(sample.yaw_deg, s.world.terrain.wall_angle_deg),
              world_->ball_touches_wall());
    // Before the ball meets the wall, the trial can still stall.
    if (wall_.parallel()) end(TrialEnd::Success);
    else if (!wall_.contact_time_s() && stalled(sample.time_s, sample.ball_distance_m)) end(TrialEnd::Stalled);
  } else if (sample.ball_distance_m >= s.trial.success_distance_m) {
    end(TrialEnd::Success);
  } else if (stalled(sample.time_s, sample.ball_distance_m)) {
    end(TrialEnd::Stalled);
  }
}

void TrialRunner::walking_monitors(const TrialSample& sample) {
  const TrialParams& t = scenario_.trial;
  // Fell: tipped over sideways or end over end (its pitch that far from the
  // standing pitch measured before the gait), or the body down on the ground.
  const bool tipped = std::abs(sample.roll_deg) > t.sideways_roll_deg ||
                      std::abs(sample.pitch_deg - result_.pitch_reference_deg) > t.pitch_off_deg;
  if (tipped || sample.body_on_ground) {
    end(TrialEnd::Fell);
  } else if (sample.body_distance_m >= t.success_distance_m) {
    end(TrialEnd::Success);
  } else if (stalled(sample.time_s, sample.body_distance_m)) {
    end(TrialEnd::Stalled);
  }
}

static std::vector<FailureSample> failure_samples(const std::vector<TrialSample>& samples, const LegLayout& legs) {
  std::vector<FailureSample> out;
  out.reserve(samples.size());
  for (const TrialSample& s : samples) {
    out.push_back({s.time_s, s.ball.x, s.ball.y, s.body.x, s.body.y, s.roll_deg, s.pitch_deg,
                   robot_on_ball(s.contacts, legs), ball_legs_on_ground(s.contacts, legs), s.body_on_ground});
  }
  return out;
}

FailureSignals TrialRunner::task_signals() const {
  FailureSignals f = failure_signals(failure_samples(samples_, legs_), result_.pitch_reference_deg,
                                     off_ball_.window_steps());
  if (scenario_.task == TaskKind::Walking) {
    // No ball: what is measured against it is not defined.
    f.ball_ahead_m = f.ball_aside_m = f.time_off_ball_s = std::nan("");
    f.ball_legs_on_ground_share = f.ball_legs_on_ball_share = std::nan("");
  }
  return f;
}

void TrialRunner::end(TrialEnd how) {
  end_ = how;
  const Scenario& s = scenario_;
  result_.ended_by = how;
  result_.success = how == TrialEnd::Success;
  result_.failure_signals = task_signals();
  const FailureThresholds thresholds{s.trial.sideways_roll_deg, 0.5 * s.world.ball.diameter_m,
                                     s.trial.fall_offset_ball_radii, s.trial.pitch_off_deg};
  // The rule of the signals that named the kind (none for an end its
  // monitor names); an end on a MuJoCo warning or a silent IMU writes its
  // own detail after this.
  result_.failure = classify_failure(how, result_.failure_signals, thresholds, &result_.failure_detail);
  // Walking has no ball to push in place: no progress is a stall.
  if (s.task == TaskKind::Walking && result_.failure == Failure::PushedInPlace) result_.failure = Failure::Stalled;
}

bool TrialRunner::stalled(double time_s, double distance_m) {
  const TrialParams& t = scenario_.trial;
  progress_.emplace_back(time_s, distance_m);
  while (progress_.front().first < time_s - t.stall_window_s) progress_.pop_front();
  return time_s >= t.stall_window_s && distance_m - progress_.front().second < t.stall_distance_m;
}

WallResult TrialRunner::wall_result() const {
  const Scenario& s = scenario_;
  const double wall_angle = s.world.terrain.wall_angle_deg;
  WallResult w;
  const std::size_t every = static_cast<std::size_t>(std::lround(kWallTracePeriodS * s.controller.control_rate_hz));
  for (std::size_t k = 0; k < samples_.size(); k += std::max<std::size_t>(1, every)) {
    w.yaw_to_wall_trace_deg.push_back(yaw_to_wall_deg(samples_[k].yaw_deg, wall_angle));
  }
  w.trace_period_s = kWallTracePeriodS;
  w.final_yaw_to_wall_deg = samples_.empty() ? 0.0 : yaw_to_wall_deg(samples_.back().yaw_deg, wall_angle);
  w.parallel = wall_.parallel();
  w.parallel_time_s = wall_.parallel_time_s();
  w.parallel_by_hold = wall_.parallel_by_hold_time_s().has_value();
  w.parallel_by_hold_time_s = wall_.parallel_by_hold_time_s();
  w.contact_time_s = wall_.contact_time_s();
  w.window_s = s.trial.parallel_window_s;
  w.hold_s = s.trial.parallel_hold_s;
  w.tolerance_deg = s.trial.parallel_tolerance_deg;
  w.max_spread_deg = s.trial.parallel_spread_deg;
  if (const auto last = wall_.last_window()) {
    w.last_window_mean_deg = last->mean_deg;
    w.last_window_spread_deg = last->spread_deg;
  }
  if (w.contact_time_s) w.activity = activity_around(samples_, *w.contact_time_s);
  return w;
}

TrialOutcome TrialRunner::outcome() const {
  const Scenario& s = scenario_;
  TrialOutcome out;
  out.resolved = s;
  out.samples = samples_;
  TrialResult& res = out.result;
  res = result_;
  if (end_ == TrialEnd::Running) {
    // Ran to its time limit (or was asked for its outcome before the end).
    res.failure_signals = task_signals();
    res.failure = Failure::Timeout;
    res.ended_by = finished() ? TrialEnd::TimeLimit : TrialEnd::Running;
  }
  const double g = s.world.gravity_mps2;
  res.duration_s = samples_.empty() ? 0.0 : samples_.back().time_s;
  res.ball_distance_m = samples_.empty() ? 0.0 : samples_.back().ball_distance_m;
  res.body_distance_m = samples_.empty() ? 0.0 : samples_.back().body_distance_m;
  const bool walking = s.task == TaskKind::Walking;
  // The task's distance: the ball's, or the body's forward travel.
  const double distance_m = task_distance(s.task, res.ball_distance_m, res.body_distance_m);
  res.mean_speed_mps = res.duration_s > 0.0 ? distance_m / res.duration_s : 0.0;
  res.robot_mass_kg = world_->robot_mass_kg();
  res.ball_mass_kg = world_->ball_mass_kg();
  res.leg_length_m = s.robot.leg_length_m;
  res.mean_speed_leg_lengths_per_s = res.mean_speed_mps / res.leg_length_m;
  res.size_ratio = walking ? 0.0 : s.world.ball.diameter_m / res.leg_length_m;
  res.weight_ratio = res.ball_mass_kg / res.robot_mass_kg;
  res.terrain_roughness_ratio = s.world.terrain_kind == sim::TerrainKind::Uneven
                                    ? sim::kBumpPeakToValleySigmas * s.world.terrain.bump_height_m / res.leg_length_m
                                    : 0.0;
  const double work_j = plant_->positive_work_j() - work_at_gait_start_j_;
  res.cost_of_transport = distance_m > kMinTransportDistanceM ? work_j / (res.robot_mass_kg * g * distance_m) : 0.0;
  res.froude = g > 0.0 ? res.mean_speed_mps * res.mean_speed_mps / (g * res.leg_length_m) : 0.0;
  res.support = {gait_.share(SupportPattern::Tripod), gait_.share(SupportPattern::AtypicalTripod),
                 gait_.share(SupportPattern::Other)};
  res.roll_activation = gait_.roll_activity();
  res.pitch_activation = gait_.pitch_activity();
  res.legs = s.robot.legs;
  for (std::size_t l = 0; l < legs_.count; ++l) res.duty_factor[l] = gait_.duty_factor(l);
  if (walking || s.world.object == sim::ObjectKind::Cylinder) {
    // The stroke is measured against a sphere's surface: none without the ball.
    res.stance_speed_mps.fill(std::nan(""));
    res.slip_speed_mps.fill(std::nan(""));
  } else {
    res.stance_speed_mps = strokes_.stance_speed_mps(res.duration_s);
    res.slip_speed_mps = strokes_.slip_speed_mps(res.duration_s);
  }
  res.loads = mean_loads(samples_, supports_, legs_.count);
  res.orientation = orientation_histogram(samples_);
  if (!walking && s.world.terrain_kind == sim::TerrainKind::Wall && !samples_.empty()) res.wall = wall_result();
  return out;
}

TrialOutcome run_trial(const Scenario& scenario, const StepObserver& observer) {
  TrialRunner runner(scenario);
  while (!runner.finished()) {
    const TrialSample& sample = runner.step();
    if (observer) observer(runner.world(), sample);
  }
  return runner.outcome();
}

}  // namespace scarab::experiments
