#include "core/robot_description.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "core/units.hpp"

namespace scarab {
namespace {

// The servo's position range: counts 0..4095 around the centre 2048, i.e.
// -pi .. +pi (less one count).
constexpr double kServoMinRad = -kPi;
constexpr double kServoMaxRad = kPi * 2047.0 / 2048.0;

std::string check_joint(const std::string& label, const ServoJoint& j) {
  if (j.direction != 1 && j.direction != -1) return label + ".direction: must be 1 or -1";
  if (!(j.min_rad < j.max_rad)) return label + ".min_rad: must be below max_rad";
  for (double limit : {j.min_rad, j.max_rad}) {
    const double servo = servo_angle_rad(j, limit);
    if (servo < kServoMinRad || servo > kServoMaxRad) {
      return label + ": limit " + std::to_string(limit) + " rad maps to servo angle " +
             std::to_string(servo) + " rad, outside the servo's range [-3.1416, 3.1400]";
    }
  }
  return "";
}

// XM430 e-Manual: Profile Velocity 0.229 rev/min per unit, Profile
// Acceleration 214.577 rev/min^2 per unit.
constexpr double kRevPerMinToRadPerS = 2.0 * kPi / 60.0;
constexpr double kProfileVelocityUnitRevPerMin = 0.229;
constexpr double kProfileAccelerationUnitRevPerMin2 = 214.577;

/// The legs themselves: 1..kMaxLegs of them, distinct names (not "body",
/// the body joints' key), phase groups 0, 1, .. without a gap.
std::string check_legs(const RobotDescription& r) {
  if (r.legs.empty()) return "legs: none (a robot file lists its legs)";
  std::set<std::string> names;
  std::set<int> groups;
  for (const LegSpec& leg : r.legs) {
    if (leg.name == "body") return "legs.body: 'body' names the body joints (joints.body), not a leg";
    const bool plain = !leg.name.empty() && std::all_of(leg.name.begin(), leg.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) != 0;
    });
    if (!plain) return "legs." + leg.name + ": a leg's name is letters and digits (it names joints L1_BC, columns L1.BC)";
    if (!names.insert(leg.name).second) return "legs." + leg.name + ": listed twice";
    groups.insert(leg.phase_group);
  }
  if (r.legs.size() > kMaxLegs) {
    return "legs: " + std::to_string(r.legs.size()) + " legs (allowed: 1 to " + std::to_string(kMaxLegs) + ")";
  }
  const int top = *groups.rbegin();
  if (static_cast<int>(groups.size()) != top + 1) {
    return "legs: phase groups " + std::to_string(groups.size()) + " distinct up to " + std::to_string(top) +
           " (allowed: 0, 1, .. without a gap)";
  }
  if (groups.size() > kMaxPhaseGroups) {
    return "legs: " + std::to_string(groups.size()) + " phase groups (allowed: 1 or 2: the tripod delay tau is checked "
           "to put two groups in anti-phase)";
  }
  return "";
}

/// The bodies form a tree from the first, each once, with positive mass
/// and moments; `names` and `joints` collect the bodies' and joints' names.
/// A shape's rotation is not zero and the sizes its kind uses are positive
/// (box: three half-sizes; sphere: a radius; capsule and cylinder: a radius
/// and a half-length).
std::string check_shapes(const Body& b, const std::string& label) {
  for (const Shape& shape : b.shapes) {
    const std::string where = label + ".shapes." + shape.name;
    if (norm({shape.quat[1], shape.quat[2], shape.quat[3]}) == 0.0 && shape.quat[0] == 0.0) return where + ".quat: zero";
    const std::size_t used = shape.kind == ShapeKind::Box ? 3 : shape.kind == ShapeKind::Sphere ? 1 : 2;
    for (std::size_t k = 0; k < used; ++k) {
      if (!(shape.size_m[k] > 0.0)) {
        return where + ".size_m: the first " + std::to_string(used) + " must be positive for a " +
               std::string(kShapeKindNames[static_cast<std::size_t>(shape.kind)]);
      }
    }
  }
  return "";
}

std::string check_body_tree(const RobotDescription& r, std::set<std::string>& names, std::set<std::string>& joints) {
  if (r.bodies.empty()) return "bodies: none (a robot file lists its bodies)";
  for (std::size_t k = 0; k < r.bodies.size(); ++k) {
    const Body& b = r.bodies[k];
    const std::string label = "bodies." + b.name;
    if (k == 0 && !b.parent.empty()) return label + ".parent: the first body is the root (parent \"\")";
    if (k > 0 && !names.count(b.parent)) {
      return label + ".parent: '" + b.parent + "' is no body listed before it (the bodies form a tree from the first)";
    }
    if (!names.insert(b.name).second) return label + ": listed twice";
    if (!(b.mass_kg > 0.0)) return label + ".mass_kg: must be positive";
    for (double i : b.inertia_kgm2) {
      if (!(i > 0.0)) return label + ".inertia_kgm2: every principal moment must be positive";
    }
    if (norm({b.quat[1], b.quat[2], b.quat[3]}) == 0.0 && b.quat[0] == 0.0) return label + ".quat: zero";
    if (std::string problem = check_shapes(b, label); !problem.empty()) return problem;
    if (!b.joint.empty()) {
      if (k == 0) return label + ".joint: the root has no joint";
      if (!joints.insert(b.joint).second) return label + ".joint: " + b.joint + " attaches two bodies";
      if (norm(b.joint_axis) < 1e-9) return label + ".joint_axis: zero";
    }
  }
  return "";
}

/// Every leg's three joints attach a body, and its foot hangs on the body
/// its FT joint moves.
std::string check_leg_bodies(const RobotDescription& r, const std::set<std::string>& joints) {
  for (const LegSpec& leg : r.legs) {
    for (Joint joint : kAllJoints) {
      if (!joints.count(leg_joint_name(leg, joint))) {
        return "bodies: no body is attached by the leg joint " + leg_joint_name(leg, joint);
      }
    }
    const std::string label = "legs." + leg.name + ".foot";
    const Body* foot = find_body(r, leg.foot);
    if (!foot) return label + ": '" + leg.foot + "' is no body";
    const Body* tibia = foot->parent.empty() ? nullptr : find_body(r, foot->parent);
    if (!tibia || tibia->joint != leg_joint_name(leg, Joint::FT)) {
      return label + ": '" + foot->name + "' must hang on the body the leg's FT joint moves";
    }
  }
  return "";
}

/// Each body's joint is a leg joint or a body joint a servo holds, and each
/// held body joint attaches a body.
std::string check_body_joints(const RobotDescription& r, const std::set<std::string>& joints) {
  std::set<std::string> held;
  for (const HeldJoint& h : r.body) {
    if (!h.model_joint.empty()) held.insert(h.model_joint);
  }
  for (const Body& b : r.bodies) {
    bool leg_joint = false;
    for (const LegSpec& leg : r.legs) {
      for (Joint joint : kAllJoints) leg_joint |= b.joint == leg_joint_name(leg, joint);
    }
    if (!b.joint.empty() && !leg_joint && !held.count(b.joint)) {
      return "bodies." + b.name + ".joint: '" + b.joint +
             "' is neither a leg joint (<leg>_BC, _CF, _FT of robot.legs) nor a body joint a servo holds "
             "(joints.body.*.model_joint)";
    }
  }
  for (std::size_t k = 0; k < kBodyJointCount; ++k) {
    const std::string& j = r.body[k].model_joint;
    if (!j.empty() && !joints.count(j)) {
      return "joints.body." + std::string(kBodyJointNames[k]) + ".model_joint: no body is attached by '" + j + "'";
    }
  }
  return "";
}

std::string check_bodies(const RobotDescription& r) {
  std::set<std::string> names, joints;
  if (std::string problem = check_body_tree(r, names, joints); !problem.empty()) return problem;
  if (std::string problem = check_leg_bodies(r, joints); !problem.empty()) return problem;
  if (std::string problem = check_body_joints(r, joints); !problem.empty()) return problem;
  if (!names.count(r.missing_mass.body)) return "missing_mass.body: '" + r.missing_mass.body + "' is no body";
  if (!(r.total_mass_kg > bodies_mass_kg(r))) {
    return "total_mass_kg: " + std::to_string(r.total_mass_kg) + " kg is not more than the bodies' " +
           std::to_string(bodies_mass_kg(r)) + " kg (the missing mass must be positive)";
  }
  return "";
}

}  // namespace

double profile_velocity_radps(const ServoSettings& s) {
  return s.profile_velocity * kProfileVelocityUnitRevPerMin * kRevPerMinToRadPerS;
}

double profile_acceleration_radps2(const ServoSettings& s) {
  return s.profile_acceleration * kProfileAccelerationUnitRevPerMin2 * kRevPerMinToRadPerS / 60.0;
}

double bodies_mass_kg(const RobotDescription& robot) {
  double sum = 0.0;
  for (const Body& b : robot.bodies) sum += b.mass_kg;
  return sum;
}

const Body* find_body(const RobotDescription& robot, const std::string& name) {
  for (const Body& b : robot.bodies) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

std::string leg_joint_name(const LegSpec& leg, Joint joint) { return leg.name + "_" + std::string(name(joint)); }

std::string leg_joint_label(const RobotDescription& robot, std::size_t k) {
  return robot.legs.at(k / kJointsPerLeg).name + "." + std::string(name(kAllJoints[k % kJointsPerLeg]));
}

int LegLayout::phase_group_count() const {
  int groups = 0;
  for (std::size_t leg = 0; leg < count; ++leg) groups = std::max(groups, phase_group[leg] + 1);
  return groups;
}

std::size_t LegLayout::find(std::string_view leg_name) const {
  for (std::size_t leg = 0; leg < count; ++leg) {
    if (name[leg] == leg_name) return leg;
  }
  return count;
}

LegLayout leg_layout(const RobotDescription& robot) {
  LegLayout layout;
  layout.count = std::min(robot.legs.size(), kMaxLegs);
  for (std::size_t leg = 0; leg < layout.count; ++leg) {
    layout.name[leg] = robot.legs[leg].name;
    layout.side[leg] = robot.legs[leg].side;
    layout.role[leg] = robot.legs[leg].role;
    layout.phase_group[leg] = robot.legs[leg].phase_group;
  }
  layout.joints = robot.leg_servos;
  return layout;
}

const ServoJoint* find_servo_joint(const RobotDescription& robot, int id, std::string* label) {
  for (std::size_t k = 0; k < robot.leg_joint_count(); ++k) {
    if (robot.leg_servos[k].id == id) {
      if (label) *label = leg_joint_label(robot, k);
      return &robot.leg_servos[k];
    }
  }
  for (std::size_t k = 0; k < kBodyJointCount; ++k) {
    if (robot.body[k].servo.id == id) {
      if (label) *label = "body." + std::string(kBodyJointNames[k]);
      return &robot.body[k].servo;
    }
  }
  return nullptr;
}

double servo_angle_rad(const ServoJoint& joint, double joint_rad) {
  return joint.direction * joint_rad + joint.zero_offset_rad;
}

double joint_angle_rad(const ServoJoint& joint, double servo_rad) {
  return (servo_rad - joint.zero_offset_rad) * joint.direction;
}

double clamp_to_limits(const ServoJoint& joint, double joint_rad) {
  if (!std::isfinite(joint_rad)) return std::clamp(0.0, joint.min_rad, joint.max_rad);
  return std::clamp(joint_rad, joint.min_rad, joint.max_rad);
}

std::string validate_legs(const RobotDescription& r) { return check_legs(r); }

std::string validate(const RobotDescription& r) {
  std::map<int, std::string> owner;
  auto claim = [&](int id, const std::string& label) -> std::string {
    auto [it, fresh] = owner.emplace(id, label);
    return fresh ? "" : label + ".id: " + std::to_string(id) + " is also " + it->second + "'s servo";
  };
  if (auto p = validate_legs(r); !p.empty()) return p;
  if (auto p = validate(r.imu); !p.empty()) return p;
  for (std::size_t k = 0; k < r.leg_joint_count(); ++k) {
    const std::string label = "joints." + leg_joint_label(r, k);
    if (auto p = check_joint(label, r.leg_servos[k]); !p.empty()) return p;
    if (auto p = claim(r.leg_servos[k].id, label); !p.empty()) return p;
  }
  for (std::size_t k = 0; k < kBodyJointCount; ++k) {
    const std::string label = "joints.body." + std::string(kBodyJointNames[k]);
    const HeldJoint& b = r.body[k];
    if (auto p = check_joint(label, b.servo); !p.empty()) return p;
    if (auto p = claim(b.servo.id, label); !p.empty()) return p;
    if (!(b.servo.min_rad <= b.hold_rad && b.hold_rad <= b.servo.max_rad)) {  // NaN too
      return label + ".hold_rad: outside [" + std::to_string(b.servo.min_rad) + ", " +
             std::to_string(b.servo.max_rad) + "]";
    }
  }
  if (!(r.safety.min_voltage_v < r.safety.max_voltage_v)) {
    return "safety.min_voltage_v: must be below max_voltage_v";
  }
  if (!(r.safety.imu_silence_s < r.safety.imu_lost_s)) {
    return "safety.imu_silence_s: must be below imu_lost_s";
  }
  for (std::size_t k = 0; k < r.leg_joint_count(); ++k) {
    const ServoJoint& j = r.leg_servos[k];
    if (!(j.min_rad <= j.drawn_rad && j.drawn_rad <= j.max_rad)) {  // NaN too
      return "joints." + leg_joint_label(r, k) + ".drawn_rad: outside [" + std::to_string(j.min_rad) + ", " +
             std::to_string(j.max_rad) + "]";
    }
  }
  return check_bodies(r);
}

}  // namespace scarab
