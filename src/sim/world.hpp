#pragma once
// The simulated world: a compiled MuJoCo model and its data, with the
// robot-facing operations the trial needs (set joint targets, read the IMU,
// classify foot contacts). The loop sets ctrl, then calls mj_step; nothing
// else touches the physics: no kinematic drives, and no force applied to the
// ball (a fault may push the torso: set_torso_push).
#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/imu.hpp"
#include "core/legs.hpp"
#include "core/servo_profile.hpp"
#include "sim/model_builder.hpp"

namespace scarab::sim {

/// A model that does not load or a simulation that cannot go on.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a foot touches. The wall is not ground: a foot against it stands
/// on nothing (no stance, no ground load) and a body against it has not
/// fallen.
enum class FootContact { None = 0, Ground = 1, Ball = 2, Wall = 3 };
inline constexpr std::array<std::string_view, 4> kFootContactNames = {"none", "ground", "ball", "wall"};

/// Which of two contacts of one foot counts (the larger wins).
constexpr int foot_contact_rank(FootContact c) {
  switch (c) {
    case FootContact::None: return 0;
    case FootContact::Wall: return 1;
    case FootContact::Ground: return 2;
    case FootContact::Ball: return 3;
  }
  return 0;
}
/// What a foot that touches both `so_far` and `touched` counts as: the
/// ball wins over the ground, the ground over the wall, anything over
/// nothing (a foot in a corner stands on the ground; one pushing the ball
/// while it grazes the floor is on the ball).
constexpr FootContact foot_contact_of(FootContact so_far, FootContact touched) {
  return foot_contact_rank(touched) > foot_contact_rank(so_far) ? touched : so_far;
}

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct FeetReading {
  /// What each foot touches (the ball wins over the ground, the ground
  /// over the wall).
  PerLeg<FootContact> contact{};
  /// Normal force of each foot's contacts (ground, ball and wall), N.
  PerLeg<double> normal_force_n{};
  /// Vertical load of each foot on the ball and on the ground: the upward
  /// component (world z) of the contact force on the foot, N (Fig. 3). A
  /// foot's contact with the wall counts in normal_force_n only.
  PerLeg<double> ball_load_n{};
  PerLeg<double> ground_load_n{};
  /// Where each foot's ground load acts: the contacts' points weighted by
  /// their vertical load, m (world); the foot geom's centre if none. A
  /// tarsus touches the ground away from its centre.
  PerLeg<Vec3> ground_load_point{};
};

class World {
 public:
  /// Builds the MJCF from the parameters, compiles it and fills the uneven
  /// terrain from terrain_seed. Throws SimError with MuJoCo's message.
  World(const WorldParams& params, const RobotDescription& robot, std::uint64_t terrain_seed);
  /// Loads a saved model file (e.g. written by save_model).
  explicit World(const std::string& model_path);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return model_; }
  mjModel* model() { return model_; }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  const std::string& mjcf() const { return mjcf_; }

  /// Writes the compiled model as MJCF that loads on its own.
  void save_model(const std::string& path) const;

  /// The servos' goals. Each servo moves its position controller's set
  /// point towards its goal on its own profile (core/servo_profile.hpp,
  /// the robot's servo settings) every physics step; without a profile
  /// the set point is the goal.
  void set_joint_targets(const JointArray& targets);
  /// The goals last set, rad, in the controller's convention.
  const JointArray& servo_goals() const { return goal_; }
  /// The servos' set points now (the profile's positions), rad.
  const JointArray& servo_set_points() const { return set_point_; }
  /// Multiplies one leg servo's torque limit (a fault: 0.5 a weak servo, 0 a
  /// limp one). joint: index in a JointArray.
  void scale_servo_torque(std::size_t joint, double factor);
  /// A force on the torso's centre of mass, world frame, N, held until
  /// changed (a push; zero by default). Nothing is ever applied to the ball.
  void set_torso_push(const Vec3& force_n);
  /// Joint angles, radians, in the controller's convention.
  double joint_angle(std::size_t leg, Joint joint) const;
  /// Sets joint angles and zero velocities (initial posture); the servos'
  /// profiles start there, at rest.
  void set_joint_angles(const JointArray& angles);

  /// Resets the world (the ball back where the model puts it) and puts the
  /// robot upright (level, facing +x) at x_m, its lowest point kStandGapM
  /// above z = 0 (the mean ground) and then clear of the ground's bumps,
  /// every joint at `angles` and its servo holding them. Then MuJoCo's
  /// forward pass (step() lets it settle).
  void stand_on_ground(const JointArray& angles, double x_m);
  static constexpr double kStandGapM = 0.002;

  /// Which contacts must start clear: the ground's (standing) or all but
  /// the robot's with itself, which raising cannot clear (the rolling
  /// placement: the ground's, the ball's and the wall's).
  enum class ClearOf { Ground, Everything };
  /// Raises the robot in steps of kRaiseStepM (at most kMaxRaiseSteps) until
  /// no contact of `what` is deeper than kStartPenetrationM, so that nothing
  /// starts inside the uneven ground's bumps (or the ball); then MuJoCo's
  /// forward pass. SimError if it is not clear within the steps.
  void raise_until_clear(ClearOf what);
  static constexpr double kRaiseStepM = 0.002;
  static constexpr int kMaxRaiseSteps = 200;
  static constexpr double kStartPenetrationM = 1e-4;

  /// One physics step: the servos' profiles, then MuJoCo's step.
  void step();
  double time() const { return data_->time; }

  /// Torso orientation, degrees: roll > 0 right side down, pitch > 0 head
  /// up (x head, y left, z up; roll about x, pitch the elevation of the body
  /// axis): what the records, the monitors and the failure rules read.
  void torso_roll_pitch_deg(double& roll, double& pitch) const;
  /// The robot's roll and pitch as its IMU gives them, at the robot file's
  /// mount (core/imu.hpp; the torso's own angles for a sensor along its
  /// axes): what the simulated plant reports to the controller.
  ImuAngles imu_angles_deg() const;
  /// The IMU's mount, for a world loaded from a model file (which has none:
  /// the robot file's).
  /// Throws SimError for a mount validate() refuses.
  void set_imu_mount(const ImuMount& mount);
  double torso_yaw_deg() const;

  Vec3 ball_position() const;
  /// The ball's orientation quaternion (w x y z).
  std::array<double, 4> ball_quat() const;
  /// Speed of the ball's centre over the ground, m/s.
  double ball_horizontal_speed_mps() const;
  /// Velocity of the ball's centre, world frame, m/s (NaN without a ball).
  Vec3 ball_velocity_mps() const;
  /// The ball's angular velocity, world frame, rad/s (NaN without a ball).
  Vec3 ball_angular_velocity_radps() const;
  /// The torso's position: the centre of mass of the torso body itself
  /// (ALPHA's rear body, base_link), world frame, m. Not the body's frame
  /// origin: in the lab's model that lies at floor level, 0.35 m below the
  /// body, and swings with every tilt.
  Vec3 torso_position() const;
  /// The robot's centre of mass (every body under the torso), world frame,
  /// m, as of the last forward pass.
  Vec3 robot_com() const;
  double ball_radius() const;
  /// Masses of the robot (every body under the torso) and of the ball, kg.
  double robot_mass_kg() const;
  double ball_mass_kg() const;
  /// Physics time step, s.
  double timestep_s() const { return model_->opt.timestep; }
  /// False if any position coordinate is NaN or infinite.
  bool state_is_finite() const;

  /// Where the feet would be (world frame, m) with the leg joints at each of
  /// these angle sets and everything else as it is now: forward kinematics on
  /// a scratch copy of the state, so the world itself is not changed.
  std::vector<PerLeg<Vec3>> foot_positions_at(const std::vector<JointArray>& angle_sets) const;
  /// Where the feet are now (the foot geoms' centres, world frame, m).
  PerLeg<Vec3> foot_positions() const;

  /// Each foot's contact and normal force, from one pass over MuJoCo's
  /// contact list.
  FeetReading feet() const;
  /// True if a geom of a body segment (the torso or a segment welded to
  /// it, not a leg) touches the ground (the floor or the terrain; not the
  /// wall).
  bool body_touches_ground() const;
  /// True if a body segment (the torso or a segment welded to it, such as
  /// the thorax) touches the ball.
  bool body_touches_ball() const;
  /// True if the ball touches the wall (false in a world without one).
  bool ball_touches_wall() const;

  /// Sum over joints of max(0, torque * joint speed) this step, W.
  double actuator_positive_power_w() const;

  /// MuJoCo warnings raised so far (any is a failure of the trial), and the
  /// name of the first one: mjData's counters (but a full scene, which is
  /// the renderer's) and, where they hold none, what mju_warning was called
  /// with within this World's steps (the engine's direct warnings, which no
  /// counter holds).
  int warning_count() const;
  std::string first_warning() const;

  /// The robot's legs (the robot file's; those of a loaded model, found by
  /// their actuators' names).
  std::size_t leg_count() const { return leg_count_; }
  /// The name of leg `leg` (the robot file's; the model's actuators').
  const std::string& leg_name(std::size_t leg) const { return leg_names_.at(leg); }
  /// The geom of leg `leg`'s foot.
  int foot_geom(std::size_t leg) const { return foot_geom_[leg]; }
  int torso_body() const { return torso_body_; }
  int ball_body() const { return ball_body_; }
  /// False in a world without a ball (WorldParams::object none): its
  /// position and orientation are then NaN, its radius, mass and speed 0.
  bool has_ball() const { return ball_body_ >= 0; }
  /// qpos address of the torso's and the ball's free joints.
  int torso_qpos() const { return torso_qpos_; }
  int ball_qpos() const { return ball_qpos_; }

 private:
  /// Finds the legs' joints, actuators and feet by the names the model
  /// builder gives them (the legs in this order).
  void bind(const std::vector<std::string>& leg_names);
  /// The feet's positions in a state (data_ or a scratch copy).
  PerLeg<Vec3> feet_in(const mjData* d) const;
  /// True if some contact now satisfies touching(geom, other geom), tried
  /// both ways round.
  template <class Touching>
  bool any_contact(Touching touching) const {
    for (int c = 0; c < data_->ncon; ++c) {
      const mjContact& con = data_->contact[c];
      if (touching(con.geom1, con.geom2) || touching(con.geom2, con.geom1)) return true;
    }
    return false;
  }

  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  long direct_warnings_ = 0;         // mju_warning calls within this World's steps
  std::string last_direct_warning_;  // the last one's message
  std::string mjcf_;
  std::array<int, kMaxJoints> actuator_{};
  std::array<int, kMaxJoints> joint_qpos_{};
  std::array<int, kMaxJoints> joint_dof_{};
  PerLeg<int> foot_geom_{};
  /// The servos' profile limits (rad/s, rad/s^2; velocity 0: no profile),
  /// from the model's custom numeric kServoProfileNumeric.
  double profile_velocity_radps_ = 0.0, profile_acceleration_radps2_ = 0.0;
  JointArray goal_{};
  JointArray set_point_{};
  std::array<ProfileState, kMaxJoints> profile_{};
  int torso_body_ = -1, ball_body_ = -1, ball_geom_ = -1, floor_geom_ = -1, wall_geom_ = -1;
  ImuMount imu_mount_;  // the robot file's (a saved model file: along the torso's axes)
  /// Per MuJoCo body: one of the robot's body segments (the torso and every
  /// body fixed to it without a joint, such as a welded thorax), not a leg.
  std::vector<bool> body_segment_;
  bool is_body_segment_geom(int geom) const { return body_segment_[static_cast<std::size_t>(model_->geom_bodyid[geom])]; }
  int torso_qpos_ = -1, ball_qpos_ = -1;
  std::size_t leg_count_ = 0;
  std::vector<std::string> leg_names_;
};

/// Installs MuJoCo error and warning handlers that never wait for input:
/// errors throw SimError; warnings are counted (World::warning_count).
void install_mujoco_handlers();

}  // namespace scarab::sim
