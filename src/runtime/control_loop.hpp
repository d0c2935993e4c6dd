#pragma once
// The one control loop of scarab. Simulation, hardware and
// hardware-in-the-loop are three configurations of it: which Plant it
// drives (sim::MujocoRobot, hw::DynamixelRobot, either behind the fault
// decorators of runtime/plant_faults.hpp) and which Clock it waits on
// (simulated: waiting moves the time; hw::WallClock: it sleeps to absolute
// deadlines). It runs one phase machine:
//   to the posture   a straight ramp from the measured angles (legs and
//                    body joints) to the rolling posture over ramp_s;
//   pitch reference  the posture held for pitch_reference_s, theta_r the
//                    mean IMU pitch of its fresh samples (paper, Eq. 7: the
//                    pitch of the static rolling posture);
//   gait             the controller on the IMU, through the TargetGuard;
//                    the silent-IMU rule (imu_status): a silent IMU holds
//                    the posture, a lost one ends the gait with the fault;
//   back to the posture  a ramp from the last goals to the posture over
//                    ramp_s, then done (after the gait's steps, a stop(),
//                    or a fault).
// What a task monitors (the ball, contacts, the robot's health) is the
// caller's: it reads the Tick each call returns. The loop itself allocates
// nothing in tick() (tests/core/test_allocation.cpp); the robot's plant
// still does, in its bus (DynamixelRobot::send_goals, the replies).
#include <array>
#include <limits>
#include <string_view>

#include "core/clock.hpp"
#include "core/controller_params.hpp"
#include "core/plant.hpp"
#include "core/robot_description.hpp"

namespace scarab::runtime {

/// How long the posture is held, after the ramp to it, to measure theta_r,
/// s: our choice (ARCHITECTURE.md "One control loop"); 60 samples at 60 Hz
/// average the IMU's noise down by a factor of about 8.
inline constexpr double kPitchReferenceHoldS = 1.0;

enum class Phase { ToPosture, PitchReference, Gait, BackToPosture, Done };

/// "to the posture", "pitch reference", "gait", "back to the posture", "done".
std::string_view name(Phase phase);

/// Why the loop left its gait early.
enum class LoopFault {
  None,
  /// The IMU older than the robot file's safety.imu_lost_s during the gait.
  ImuLost,
  /// Not one fresh IMU sample while the pitch reference was measured.
  NoImuForPitchReference,
  /// The hold's mean roll beyond the plan's max_reference_roll_deg, or its
  /// mean pitch head up beyond max_reference_head_up_deg: the robot is
  /// tilted in its posture, or its IMU is not mounted as the robot file
  /// says.
  TiltedForPitchReference,
};

struct LoopPlan {
  double control_rate_hz = 60.0;
  /// The ramp to the posture and the one back, s (at least one tick). On the
  /// robot the robot file's safety.pose_duration_s; in a simulated trial,
  /// whose robot is placed in the posture, trial.settle_time_s.
  double ramp_s = 3.0;
  /// The hold that measures theta_r, s; 0 keeps the controller's
  /// roc.pitch_reference_deg.
  double pitch_reference_s = 1.0;
  /// The largest |mean roll| of that hold with which the gait may begin,
  /// deg; beyond it the loop refuses the gait (TiltedForPitchReference) and
  /// ramps back to the posture. On the robot core's kLevelLimitDeg: a robot
  /// placed in its posture stands within it, unless it is tilted or the
  /// robot file's robot.imu.mount_yaw_deg is a quarter turn off the
  /// sensor's (which reads the posture's head-down pitch as a roll). A
  /// simulated trial's IMU is mounted as its robot file says by
  /// construction, so its plan leaves the check off (infinity, where not
  /// even a NaN roll refuses).
  double max_reference_roll_deg = std::numeric_limits<double>::infinity();
  /// The largest mean pitch head up (pitch > 0) of that hold with which the
  /// gait may begin, deg; beyond it, as above. Every posture is level or
  /// head down (the rolling posture on the ball 40-50 degrees), so on the
  /// robot core's kLevelLimitDeg: a mount half a turn off reads the rolling
  /// posture as head up (a level posture reads level at any mount, so only
  /// `scarab robot imu` tells a half turn there). Off (infinity) in
  /// simulation, as above.
  double max_reference_head_up_deg = std::numeric_limits<double>::infinity();
  /// Control steps of gait; negative: until stop() (or the caller stops
  /// ticking, as a simulated trial does when its monitors end it).
  long gait_steps = -1;
  /// After the planned gait, back to the posture; false: done as soon as the
  /// gait's steps are (with gait_steps 0: once the posture is reached, the
  /// robot's pose task). A stop or a fault always ramps back.
  bool return_after_gait = true;
};

/// What one tick did.
struct Tick {
  Phase phase = Phase::ToPosture;  ///< the phase this tick ran in
  long step = 0;                   ///< its index in that phase, from 0
  double start_s = 0.0;            ///< the clock when the tick began (after its wait)
  PlantReading reading;
  JointArray goals{};
  ImuStatus imu = ImuStatus::Fresh;
};

class ControlLoop {
 public:
  ControlLoop(const ControllerParams& params, const RobotDescription& robot, const LoopPlan& plan);

  /// Starts the ramp at the measured angles (the guard's first goals are
  /// there) and the tick deadlines at now_s.
  void start(const JointArray& legs_present_rad, const BodyGoals& body_present_rad, double now_s);
  /// One control period: waits for its deadline on `clock` (a tick that ran
  /// past the next deadline is not caught up in a burst), reads the plant,
  /// computes the goals of the current phase, writes them.
  const Tick& tick(Plant& plant, Clock& clock);
  /// An operator's stop: the gait (or what precedes it) ends, back to the
  /// posture. Nothing once on the way back.
  void stop();
  /// After a fault the caller detected (a servo's health): back to the
  /// posture from the last goals, even if already on the way back.
  void return_after_fault();

  Phase phase() const { return phase_; }
  bool done() const { return phase_ == Phase::Done; }
  LoopFault fault() const { return fault_; }
  /// theta_r: measured, or the controller's when not measured, deg.
  double pitch_reference_deg() const { return control_.controller().params().roc.pitch_reference_deg; }
  /// Gait steps run (each stepped the controller or held for a silent IMU).
  long gait_steps() const { return gait_steps_; }
  long imu_hold_steps() const { return imu_hold_steps_; }
  /// The mean roll of the pitch reference's hold (its fresh samples), deg;
  /// NaN until the hold is over.
  double reference_roll_deg() const { return reference_roll_deg_; }
  /// The mean pitch of that hold, deg (> 0 head up); NaN until it is over.
  double reference_mean_pitch_deg() const { return reference_pitch_deg_; }
  /// Age of the reading that ended the gait on a lost IMU, s.
  double lost_imu_age_s() const { return lost_imu_age_s_; }
  const ControlStep& control() const { return control_; }
  /// What the last tick did (its phase, reading, IMU status, goals).
  const Tick& last_tick() const { return tick_; }
  /// The gait steps' action from now on (ControlStep::set_action).
  void set_action(const GaitAction& action) { control_.set_action(action); }
  const LoopPlan& plan() const { return plan_; }

 private:
  void enter(Phase phase);
  void enter_gait();
  void end_gait();
  void begin_return();
  /// After a tick: the next phase once this one's steps are done.
  void advance_phase(long ramp_steps);
  long ticks_of(double seconds) const;
  void ramp_goals(long step, long steps);
  void measure_pitch(const PlantReading& reading);
  /// Whether the hold's mean roll refuses the gait (the plan's limit).
  bool tilted_for_reference() const;
  void gait_goals();

  SafetyLimits safety_;  // the robot file's: the silent-IMU rule
  LoopPlan plan_;
  double period_s_;
  ControlStep control_;
  Phase phase_ = Phase::ToPosture;
  LoopFault fault_ = LoopFault::None;
  long step_in_phase_ = 0;
  double deadline_s_ = 0.0;
  JointArray ramp_from_{};
  BodyGoals body_from_{}, body_hold_{}, body_goals_{};
  double pitch_sum_deg_ = 0.0;
  double roll_sum_deg_ = 0.0;
  long pitch_samples_ = 0;
  double reference_roll_deg_ = std::numeric_limits<double>::quiet_NaN();
  double reference_pitch_deg_ = std::numeric_limits<double>::quiet_NaN();
  long gait_steps_ = 0, imu_hold_steps_ = 0;
  double lost_imu_age_s_ = 0.0;
  Tick tick_;
};

}  // namespace scarab::runtime
