#pragma once
// The robot as data: its bodies (masses, inertias, shapes), the joints that
// attach them, its servos (IDs, directions, limits, their settings and
// physics), the body joints held while rolling and the safety limits. One
// file per robot (configs/robots/*.yaml, config/robot_yaml); the simulation
// builds its model from it and the hardware path drives the same servos.
// Plain data, no I/O: the files are read in src/config.
#include <array>
#include <string>
#include <vector>

#include "core/imu.hpp"
#include "core/legs.hpp"
#include "core/vec3.hpp"

namespace scarab {

struct ServoJoint {
  int id = 1;                    // Dynamixel ID, 0..252
  int direction = 1;             // +1: servo angle = joint angle; -1: mirrored
  double zero_offset_rad = 0.0;  // servo angle (rad from 2048) at joint angle 0
  double min_rad = -1.5;         // joint limits (joint frame)
  double max_rad = 1.5;
  /// The joint angle at which the robot file's bodies are drawn (the model's
  /// zero configuration), rad. The simulated joint turns about its axis
  /// by (angle - drawn_rad) from the drawn pose.
  double drawn_rad = 0.0;
};

/// The three body joints (held while rolling: the paper fixes the
/// thorax-abdomen joint).
enum class BodyJoint : std::size_t { Longitudinal = 0, Transversal, Head };
inline constexpr std::size_t kBodyJointCount = 3;
inline constexpr std::array<std::string_view, kBodyJointCount> kBodyJointNames = {
    "longitudinal", "transversal", "head"};

struct HeldJoint {
  ServoJoint servo;
  double hold_rad = 0.0;  // angle held while rolling
  /// The robot file's joint this servo turns ("" if the bodies do not
  /// model it: the simulation leaves it out).
  std::string model_joint;
};

using Quatd = std::array<double, 4>;  // w, x, y, z

enum class ShapeKind { Box, Sphere, Capsule, Cylinder };
inline constexpr std::array<std::string_view, 4> kShapeKindNames = {"box", "sphere", "capsule", "cylinder"};
/// What a shape's surface is made of (the friction table has each).
enum class ShapeMaterial { Shell, Rubber };
inline constexpr std::array<std::string_view, 2> kShapeMaterialNames = {"shell", "rubber"};

/// A primitive of a body, in the body's frame. size_m: a box's half
/// extents; a sphere's radius; a capsule's or cylinder's radius and half
/// length (along its z axis). Shapes that do not collide are drawn only.
struct Shape {
  std::string name;
  ShapeKind kind = ShapeKind::Box;
  Vec3d size_m{};
  Vec3d pos_m{};
  Quatd quat{1.0, 0.0, 0.0, 0.0};
  bool collides = false;
  ShapeMaterial material = ShapeMaterial::Shell;
};

/// A rigid body of the robot. Its frame is given in its parent's frame with
/// every joint at its drawn angle; a body without a joint is welded to its
/// parent. The root (parent "") floats.
struct Body {
  std::string name;
  std::string parent;
  Vec3d pos_m{};
  Quatd quat{1.0, 0.0, 0.0, 0.0};
  double mass_kg = 0.0;
  Vec3d com_m{};             // in the body's frame
  Vec3d inertia_kgm2{};      // principal moments about the centre of mass, body axes
  std::string joint;         // the hinge to the parent: "L1_BC" .. "R3_FT", a body joint, or ""
  Vec3d joint_pos_m{};       // the hinge's point, this body's frame
  Vec3d joint_axis{1.0, 0.0, 0.0};  // its axis (positive turning), this body's frame
  std::vector<Shape> shapes;
};

/// The mass a model of the robot lacks (battery, electronics, IMU), as one
/// box fixed to a body: total_mass_kg less every body's mass (and what a
/// leg setup adds). Its place is an assumption of the robot file.
struct MissingMass {
  std::string body;
  Vec3d pos_m{};        // its centre, the body's frame
  Vec3d half_size_m{0.05, 0.04, 0.02};
};

/// The servo's physics (simulation): a DC servo's torque falls linearly
/// with speed, tau <= tau_stall (1 - w / w0); MuJoCo gets that from an
/// actuator force saturated at the stall torque plus a joint damping of
/// tau_stall / w0 (the motor's back-EMF).
struct ActuatorParams {
  double torque_limit_nm = 4.1;       // stall torque
  double no_load_speed_radps = 4.8;   // w0
  double kp_nm_per_rad = 21.1;        // position controller's gain
  double armature_kgm2 = 0.045;       // reflected rotor inertia
  double frictionloss_nm = 0.03;      // dry friction of the gear train
};

/// What the bus writes to every servo before torque on (and reads back),
/// in the control table's own units; and what the simulated servo does
/// with the profile. Profile Velocity 0 means no profile (a goal is a step).
struct ServoSettings {
  int operating_mode = 5;           // 3 position, 4 extended position, 5 current-based position
  int profile_velocity = 200;       // 0.229 rev/min per unit
  int profile_acceleration = 50;    // 214.577 rev/min^2 per unit
  int return_delay_time = 0;        // 2 us per unit
};

/// The profile's limits in SI units: velocity rad/s, acceleration rad/s^2
/// (XM430 e-Manual: 0.229 rev/min and 214.577 rev/min^2 per unit).
double profile_velocity_radps(const ServoSettings& s);
double profile_acceleration_radps2(const ServoSettings& s);

struct SafetyLimits {
  double max_step_rad = 0.9;        // largest goal change per control step (rate limit)
  double pose_duration_s = 3.0;     // ramp from the present positions to the posture
  double temperature_limit_c = 70;  // below the XM430's own 80 degC shutdown
  double min_voltage_v = 10.0;      // XM430 operating range 10.0-14.8 V
  double max_voltage_v = 14.8;
  double imu_silence_s = 0.1;       // stop the gait and hold after this long without a sample
  double imu_lost_s = 1.0;          // exit 3 if the IMU is silent this long
  int health_every_steps = 30;      // temperatures, voltages, errors every N control steps (0.5 s)
};

struct RobotDescription {
  std::string name;
  /// The paper's leg length L, m (the 0.60 m ball is 1.7 of them): the
  /// length the speed in leg lengths per second and the Froude number use.
  double leg_length_m = 0.35;
  /// The robot's mass, kg (the paper's 4.7 kg for ALPHA).
  double total_mass_kg = 4.7;
  MissingMass missing_mass;
  std::string port = "/dev/ttyUSB0";
  long baud = 4000000;
  double reply_timeout_ms = 5.0;
  ServoSettings servo_settings;
  ActuatorParams actuator;
  /// The legs, in the order of the controller's modules and of every
  /// per-leg output; at most kMaxLegs.
  std::vector<LegSpec> legs;
  /// Each leg's three servos, joint_index(leg, joint) (the file's
  /// joints.<leg>.BC ..).
  std::array<ServoJoint, kMaxJoints> leg_servos{};
  std::array<HeldJoint, kBodyJointCount> body{};
  SafetyLimits safety;
  /// The IMU's mount on the torso (core/imu.hpp): the simulated IMU reads
  /// the robot's roll and pitch as a sensor mounted so would give them, and
  /// the real robot's feed (that sensor's getRPY) is mapped by it.
  ImuMount imu;
  std::vector<Body> bodies;  // root first, every parent before its children

  std::size_t leg_count() const { return legs.size(); }
  std::size_t leg_joint_count() const { return legs.size() * kJointsPerLeg; }
};

/// The legs as the control step sees them: fixed capacity, copied once at
/// construction, so the step allocates nothing whatever the robot.
struct LegLayout {
  std::size_t count = 0;
  PerLeg<std::string> name{};
  PerLeg<Side> side{};
  PerLeg<LegGroup> role{};
  PerLeg<int> phase_group{};
  std::array<ServoJoint, kMaxJoints> joints{};  // the legs' servos: limits, IDs
  std::size_t joint_count() const { return count * kJointsPerLeg; }
  /// 1 + the highest phase group (0 without legs).
  int phase_group_count() const;
  /// The leg named `leg_name`, or count if none.
  std::size_t find(std::string_view leg_name) const;
};

/// The robot file's legs as a LegLayout (at most kMaxLegs: validate()).
LegLayout leg_layout(const RobotDescription& robot);

/// Cross-field problems ("" if none): no legs or more than kMaxLegs, a leg
/// name twice or "body", phase groups with a gap, duplicate IDs, min >= max, limits
/// that map outside the servo's 0..4095 range, a hold outside its limits;
/// bodies that do not form a tree from one root, a leg joint missing or
/// twice, a zero axis or quaternion, a foot or the missing mass on no body,
/// a total mass the bodies outweigh.
std::string validate(const RobotDescription& robot);
/// The legs' part of validate(), first in it: 1..kMaxLegs legs, names of
/// letters and digits, once each and not "body", phase groups 0, 1, ..
/// without a gap, at most kMaxPhaseGroups.
std::string validate_legs(const RobotDescription& robot);

/// Sum of the bodies' masses, kg.
double bodies_mass_kg(const RobotDescription& robot);
/// The body named `name`, or nullptr.
const Body* find_body(const RobotDescription& robot, const std::string& name);
/// "L1_BC": the name a leg joint has in the robot file's bodies and the model.
std::string leg_joint_name(const LegSpec& leg, Joint joint);

/// "L1.BC" for leg joint k (the flat index of joint_index()).
std::string leg_joint_label(const RobotDescription& robot, std::size_t k);
/// The joint a servo ID drives, with its label ("R2.FT", "body.head");
/// nullptr (label untouched) if no joint has that servo.
const ServoJoint* find_servo_joint(const RobotDescription& robot, int id, std::string* label);

/// Joint angle -> servo angle (rad from the servo's centre) and back.
double servo_angle_rad(const ServoJoint& joint, double joint_rad);
double joint_angle_rad(const ServoJoint& joint, double servo_rad);
double clamp_to_limits(const ServoJoint& joint, double joint_rad);

template <class V>
void visit_fields(V& v, ServoJoint& j) {
  v.integer("id", j.id, 0, 252);
  v.integer("direction", j.direction, -1, 1);
  v.number("zero_offset_rad", j.zero_offset_rad, -3.1416, 3.1416);
  v.number("min_rad", j.min_rad, -3.1416, 3.1416);
  v.number("max_rad", j.max_rad, -3.1416, 3.1416);
  v.number("drawn_rad", j.drawn_rad, -3.1416, 3.1416);
}

template <class V>
void visit_fields(V& v, LegSpec& leg) {
  v.choice("side", leg.side, kSideNames);
  v.choice("role", leg.role, kLegGroupNames);
  v.integer("phase_group", leg.phase_group, 0, static_cast<int>(kMaxLegs) - 1);
  v.text("foot", leg.foot);
}

template <class V>
void visit_fields(V& v, Shape& s) {
  v.choice("kind", s.kind, kShapeKindNames);
  v.vector("size_m", s.size_m, 0.0, 1.0);
  v.vector("pos_m", s.pos_m, -2.0, 2.0);
  v.vector("quat", s.quat, -1.0, 1.0);
  v.boolean("collides", s.collides);
  v.choice("material", s.material, kShapeMaterialNames);
}

template <class V>
void visit_fields(V& v, Body& b) {
  v.text("parent", b.parent);
  v.vector("pos_m", b.pos_m, -2.0, 2.0);
  v.vector("quat", b.quat, -1.0, 1.0);
  v.number("mass_kg", b.mass_kg, 0.0, 100.0);
  v.vector("com_m", b.com_m, -2.0, 2.0);
  v.vector("inertia_kgm2", b.inertia_kgm2, 0.0, 100.0);
  v.text("joint", b.joint);
  v.vector("joint_pos_m", b.joint_pos_m, -2.0, 2.0);
  v.vector("joint_axis", b.joint_axis, -1.0, 1.0);
  v.entries("shapes", b.shapes);
}

template <class V>
void visit_fields(V& v, MissingMass& m) {
  v.text("body", m.body);
  v.vector("pos_m", m.pos_m, -2.0, 2.0);
  v.vector("half_size_m", m.half_size_m, 0.001, 1.0);
}

template <class V>
void visit_fields(V& v, ActuatorParams& a) {
  v.number("torque_limit_nm", a.torque_limit_nm, 0.001, 100.0);
  v.number("no_load_speed_radps", a.no_load_speed_radps, 0.1, 50.0);
  v.number("kp_nm_per_rad", a.kp_nm_per_rad, 0.001, 200.0);
  v.number("armature_kgm2", a.armature_kgm2, 0.0, 1.0);
  v.number("frictionloss_nm", a.frictionloss_nm, 0.0, 1.0);
}

template <class V>
void visit_fields(V& v, ServoSettings& s) {
  // The XM430's modes that follow Goal Position (3, 4, 5); the others
  // (0 current, 1 velocity, 16 PWM) would ignore every goal scarab sends.
  v.integer("operating_mode", s.operating_mode, 3, 5);
  v.integer("profile_velocity", s.profile_velocity, 0, 32767);
  v.integer("profile_acceleration", s.profile_acceleration, 0, 32767);
  v.integer("return_delay_time", s.return_delay_time, 0, 254);
}

template <class V>
void visit_fields(V& v, SafetyLimits& s) {
  v.number("max_step_rad", s.max_step_rad, 0.001, 2.0);
  v.number("pose_duration_s", s.pose_duration_s, 2.0, 60.0);
  v.number("temperature_limit_c", s.temperature_limit_c, 20.0, 80.0);
  v.number("min_voltage_v", s.min_voltage_v, 9.5, 16.0);
  v.number("max_voltage_v", s.max_voltage_v, 9.5, 16.0);
  v.number("imu_silence_s", s.imu_silence_s, 0.01, 1.0);
  v.number("imu_lost_s", s.imu_lost_s, 0.05, 10.0);
  v.integer("health_every_steps", s.health_every_steps, 1, 600);
}

template <class V>
void visit_fields(V& v, ImuMount& m) {
  v.integer("mount_yaw_deg", m.yaw_deg, -90, 180);  // quarter turns: validate()
}

template <class V>
void visit_fields(V& v, RobotDescription& r) {
  v.text("name", r.name);
  v.number("leg_length_m", r.leg_length_m, 0.01, 10.0);
  v.number("total_mass_kg", r.total_mass_kg, 0.01, 1000.0);
  v.section("missing_mass", [&] { visit_fields(v, r.missing_mass); });
  v.text("port", r.port);
  v.integer("baud", r.baud, 57600L, 4000000L);
  v.number("reply_timeout_ms", r.reply_timeout_ms, 0.1, 1000.0);
  v.section("servo_settings", [&] { visit_fields(v, r.servo_settings); });
  v.section("actuator", [&] { visit_fields(v, r.actuator); });
  // The legs before their joints: joints.<leg> is keyed by their names.
  v.entries("legs", r.legs);
  v.section("joints", [&] {
    // Every leg's, so that a file with too many legs or a leg named "body"
    // reaches validate()'s message (a leg beyond the capacity is read into
    // a scratch servo; "body" is the body joints' key).
    ServoJoint beyond_capacity;
    for (std::size_t leg = 0; leg < r.legs.size(); ++leg) {
      if (r.legs[leg].name == "body") continue;
      v.section(r.legs[leg].name, [&] {
        for (Joint joint : kAllJoints) {
          ServoJoint& servo = leg < kMaxLegs ? r.leg_servos[joint_index(leg, joint)] : beyond_capacity;
          v.section(name(joint), [&] { visit_fields(v, servo); });
        }
      });
    }
    v.section("body", [&] {
      for (std::size_t k = 0; k < kBodyJointCount; ++k) {
        v.section(kBodyJointNames[k], [&] {
          visit_fields(v, r.body[k].servo);
          v.number("hold_rad", r.body[k].hold_rad, -3.1416, 3.1416);
          v.text("model_joint", r.body[k].model_joint);
        });
      }
    });
  });
  v.section("safety", [&] { visit_fields(v, r.safety); });
  v.section("imu", [&] { visit_fields(v, r.imu); });
  v.entries("bodies", r.bodies);
}

}  // namespace scarab
