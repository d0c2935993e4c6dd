#include "sim/model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/units.hpp"
#include "core/vec3.hpp"

namespace scarab::sim {
namespace {

// MuJoCo's buffers (MuJoCo 2.2.2 sizes them once, in mj_makeData). Left to
// MuJoCo, njmax 2400 made it reserve a 29.6 M-word (237 MB) stack that
// every trial allocated and zeroed. A trial that outgrows these gets a
// MuJoCo warning and fails as unstable; a test keeps the margins to the
// peaks measured over every condition.
constexpr int kMaxContacts = 100;
constexpr int kMaxConstraintRows = 600;
constexpr int kStackWords = 500000;  // 4 MB
// The uneven field stores elevations within this many bump deviations
// either side of the mean (beyond is clipped), plus a margin so that a flat
// field's range is not zero, m.
constexpr double kFieldHalfRangeSigmas = 4.0;
constexpr double kFieldRangeMarginM = 1e-4;
// The wall: a board 5 cm thick, 6 m wide and 0.8 m high (above the 60 cm
// ball), standing on the floor, m.
constexpr double kWallThicknessM = 0.05, kWallHalfWidthM = 3.0, kWallHalfHeightM = 0.4;

// The model's joint stops lie this far outside the joint limits, so the
// servos, not the stops, hold the legs at the ends of their ranges.
constexpr double kStopMarginRad = 0.05;
// Torsional friction of every pair, m (MuJoCo's default), and the rolling
// friction of pairs that have none (condim 3 ignores it), m.
constexpr double kTorsionalFrictionM = 0.005;
constexpr double kNoRollingFrictionM = 0.0001;
// Width of the ball contacts' impedance transition (solimp width), m.
constexpr double kBallImpedanceWidthM = 0.001;
// The tarsus' own rotor: a small armature keeps its light hinge stable at
// the 2 ms step, kg m^2.
constexpr double kTarsusArmatureKgm2 = 0.0001;
// Radii of the fin-ray's tarsus and pad capsules, m (printed TPU rays).
constexpr double kTarsusRadiusM = 0.007;
constexpr double kTarsusPadRadiusM = 0.0125;
/// Where the robot is first written into the model (the trial then places
/// it against the ball): its origin this far beyond the ball's surface and
/// this high, m.
constexpr double kDrawnClearanceM = 0.3;
constexpr double kDrawnHeightM = 0.05;
// Segments of a leg, for the pairs of robot geoms that can touch.
constexpr int kBodySegment = 0, kCoxa = 1, kFemur = 2, kTibia = 3, kFoot = 4;

using Vec = Vec3d;
using Quat = std::array<double, 4>;

Quat normalized(const Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}
Quat multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
Vec rotate(const Quat& q, const Vec& v) {
  const Vec u{q[1], q[2], q[3]};
  const Vec t = scale(cross(u, v), 2.0);
  return add(add(v, scale(t, q[0])), cross(u, t));
}
Quat axis_angle(const Vec& axis, double angle) {
  const Vec a = unit(axis);
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), a[0] * s, a[1] * s, a[2] * s};
}
/// The rotation whose x axis is `x` and whose y axis is `y` made orthogonal to it.
Quat frame_quat(const Vec& x_dir, const Vec& y_dir) {
  const Vec x = unit(x_dir);
  const Vec y = unit(sub(y_dir, scale(x, dot(x, y_dir))));
  const Vec z = cross(x, y);
  // Rotation matrix columns x, y, z -> quaternion (Shepperd).
  const double m00 = x[0], m11 = y[1], m22 = z[2];
  const double tr = m00 + m11 + m22;
  Quat q{};
  if (tr > 0) {
    const double s = 2.0 * std::sqrt(tr + 1.0);
    q = {0.25 * s, (y[2] - z[1]) / s, (z[0] - x[2]) / s, (x[1] - y[0]) / s};
  } else if (m00 > m11 && m00 > m22) {
    const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
    q = {(y[2] - z[1]) / s, 0.25 * s, (y[0] + x[1]) / s, (z[0] + x[2]) / s};
  } else if (m11 > m22) {
    const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
    q = {(z[0] - x[2]) / s, (y[0] + x[1]) / s, 0.25 * s, (z[1] + y[2]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
    q = {(x[1] - y[0]) / s, (z[0] + x[2]) / s, (z[1] + y[2]) / s, 0.25 * s};
  }
  return normalized(q);
}

std::string text(const Vec& v) {
  std::ostringstream s;
  s.precision(12);
  s << v[0] << " " << v[1] << " " << v[2];
  return s.str();
}
std::string text(const Quat& q) {
  std::ostringstream s;
  s.precision(12);
  s << q[0] << " " << q[1] << " " << q[2] << " " << q[3];
  return s.str();
}
std::string number(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

std::string friction5(double sliding, double rolling) {
  std::ostringstream s;
  s.precision(6);
  s << sliding << " " << sliding << " " << kTorsionalFrictionM << " " << rolling << " " << rolling;
  return s.str();
}

/// A robot geom that can touch the world, with its material; the contact
/// pairs are generated from this list.
struct Collider {
  std::string geom;
  Material material;
  bool on_leg;
  std::size_t leg;  // the robot file's leg index (on_leg)
  int segment;  // kBodySegment .. kFoot
  bool soft_pad = false;
};

/// Where a body sits in the robot: on which leg, which segment.
struct Part {
  bool on_leg = false;
  std::size_t leg = 0;
  int segment = kBodySegment;
};

/// Each body's leg and segment: a body attached by a leg's BC is its coxa,
/// by CF its femur, by FT its tibia; a body welded below a tibia is the
/// foot; the rest inherit their parent's.
std::map<std::string, Part> parts_of(const RobotDescription& robot) {
  std::map<std::string, Part> parts;
  for (const Body& b : robot.bodies) {
    Part p = b.parent.empty() ? Part{} : parts.at(b.parent);
    for (std::size_t leg = 0; leg < robot.leg_count(); ++leg) {
      for (Joint joint : kAllJoints) {
        if (b.joint == leg_joint_name(robot.legs[leg], joint)) p = {true, leg, kCoxa + static_cast<int>(index(joint))};
      }
    }
    if (b.joint.empty() && p.on_leg && p.segment == kTibia) p.segment = kFoot;
    parts[b.name] = p;
  }
  return parts;
}

Material material_of(ShapeMaterial m) { return m == ShapeMaterial::Rubber ? Material::Rubber : Material::Shell; }

std::string geom_type(ShapeKind kind) { return std::string(kShapeKindNames[static_cast<std::size_t>(kind)]); }

std::string geom_size(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::Box: return text(s.size_m);
    case ShapeKind::Sphere: return number(s.size_m[0]);
    default: return number(s.size_m[0]) + " " + number(s.size_m[1]);
  }
}

/// Writes the robot's bodies as nested MJCF bodies, collecting colliders.
class RobotWriter {
 public:
  RobotWriter(const WorldParams& world, const RobotDescription& robot, std::ostringstream& x)
      : world_(world), robot_(robot), parts_(parts_of(robot)), x_(x) {
    for (std::size_t leg = 0; leg < robot.leg_count(); ++leg) foot_leg_[robot.legs[leg].foot] = leg;
  }

  void write(double ball_r) {
    const Body& root = robot_.bodies.front();
    // Where the robot is first written: beside the ball, clear of it (the
    // trial places it against the ball before anything runs).
    const Vec start{ball_r + kDrawnClearanceM, 0.0, kDrawnHeightM};
    x_ << "    <body name=\"" << kTorsoBody << "\" pos=\"" << text(start) << "\" childclass=\"robot\">\n"
       << "      <freejoint name=\"torso_free\"/>\n"
       << "      <site name=\"" << kImuSite << "\" pos=\"0 0 0\" size=\"0.01\"/>\n";
    body_contents(root, "torso");
    x_ << "    </body>\n";
  }
  const std::vector<Collider>& colliders() const { return colliders_; }

 private:
  const WorldParams& world_;
  const RobotDescription& robot_;
  std::map<std::string, Part> parts_;
  std::map<std::string, std::size_t> foot_leg_;
  std::ostringstream& x_;
  std::vector<Collider> colliders_;

  bool fin_ray(std::size_t leg) const { return has_tarsus(world_.leg_setup, robot_.legs[leg].role); }
  bool silicone(std::size_t leg) const { return has_soft_pad(world_.leg_setup, robot_.legs[leg].role); }

  void body_contents(const Body& b, const std::string& mjcf_name) {
    x_ << "      <inertial pos=\"" << text(b.com_m) << "\" mass=\"" << number(b.mass_kg) << "\" diaginertia=\""
       << text(b.inertia_kgm2) << "\"/>\n";
    const Part part = parts_.at(b.name);
    const auto foot = foot_leg_.find(b.name);
    bool foot_done = false;
    for (const Shape& s : b.shapes) {
      const bool is_foot = foot != foot_leg_.end() && s.collides && s.kind == ShapeKind::Sphere && !foot_done;
      if (is_foot) {
        foot_done = true;
        write_foot(foot->second, s, part);
      } else {
        write_shape(mjcf_name + ":" + s.name, s, part, s.collides, material_of(s.material));
      }
    }
    if (b.name == robot_.missing_mass.body) write_missing_mass();
    for (const Body& child : robot_.bodies) {
      if (child.parent == b.name) write_body(child);
    }
  }

  void write_shape(const std::string& geom, const Shape& s, const Part& part, bool collides, Material m) {
    x_ << "      <geom name=\"" << geom << "\" type=\"" << geom_type(s.kind) << "\" size=\"" << geom_size(s) << "\" pos=\""
       << text(s.pos_m) << "\" quat=\"" << text(normalized(s.quat)) << "\" mass=\"0\""
       << (collides ? "" : " group=\"1\"") << (m == Material::Rubber ? " material=\"foot\"" : "") << "/>\n";
    if (collides) colliders_.push_back({geom, m, part.on_leg, part.leg, part.segment});
  }

  void write_body(const Body& b) {
    Vec pos = b.pos_m;
    Quat quat = normalized(b.quat);
    const HeldJoint* held = held_joint(b.joint);
    if (held) {
      // A body joint the robot holds while rolling: welded at the held
      // angle, turned from the drawn pose about the joint's axis and point.
      const Quat turn = axis_angle(b.joint_axis, held->hold_rad - held->servo.drawn_rad);
      pos = add(pos, rotate(quat, sub(b.joint_pos_m, rotate(turn, b.joint_pos_m))));
      quat = normalized(multiply(quat, turn));
    }
    x_ << "      <body name=\"" << b.name << "\" pos=\"" << text(pos) << "\" quat=\"" << text(quat) << "\">\n";
    if (!b.joint.empty() && !held) write_leg_joint(b);
    body_contents(b, b.name);
    x_ << "      </body>\n";
  }

  const HeldJoint* held_joint(const std::string& joint) const {
    if (joint.empty()) return nullptr;
    for (const HeldJoint& h : robot_.body) {
      if (h.model_joint == joint) return &h;
    }
    return nullptr;
  }

  void write_leg_joint(const Body& b) {
    for (std::size_t k = 0; k < robot_.leg_joint_count(); ++k) {
      const LegSpec& leg = robot_.legs[k / kJointsPerLeg];
      const Joint joint = kAllJoints[k % kJointsPerLeg];
      if (b.joint != leg_joint_name(leg, joint)) continue;
      const ServoJoint& servo = robot_.leg_servos[k];
      const ActuatorParams& a = robot_.actuator;
      // The servo in the joint: its rotor (armature), its back-EMF
      // (damping tau_stall / w0) and its gear friction.
      x_ << "      <joint name=\"" << joint_name(leg.name, joint) << "\" type=\"hinge\" pos=\"" << text(b.joint_pos_m)
         << "\" axis=\"" << text(unit(b.joint_axis)) << "\" ref=\"" << number(servo.drawn_rad) << "\" range=\""
         << number(servo.min_rad - kStopMarginRad) << " " << number(servo.max_rad + kStopMarginRad)
         << "\" armature=\"" << number(a.armature_kgm2) << "\" damping=\""
         << number(a.torque_limit_nm / a.no_load_speed_radps) << "\" frictionloss=\"" << number(a.frictionloss_nm)
         << "\"/>\n";
      return;
    }
    throw std::invalid_argument("robot: bodies." + b.name + ".joint: '" + b.joint +
                                "' is neither a leg joint nor a body joint a servo holds (model_joint)");
  }

  void write_foot(std::size_t leg, const Shape& sphere, const Part& part) {
    const std::string& n = robot_.legs[leg].name;
    if (fin_ray(leg)) {
      // The fin-ray tarsus is mounted on the foot: the sphere carries it.
      write_shape(n + "_foot_mount", sphere, part, false, Material::Rubber);
      write_tarsus(leg, sphere.pos_m);
    } else if (silicone(leg)) {
      write_shape(n + "_foot_mount", sphere, part, false, Material::Rubber);
      Shape pad = sphere;
      pad.size_m[0] = world_.feet.soft_pad_radius_m;
      const double i = 0.4 * world_.feet.soft_pad_mass_kg * pad.size_m[0] * pad.size_m[0];
      x_ << "      <body name=\"" << n << "_pad\" pos=\"" << text(sphere.pos_m) << "\">\n"
         << "      <inertial pos=\"0 0 0\" mass=\"" << number(world_.feet.soft_pad_mass_kg) << "\" diaginertia=\""
         << text(Vec{i, i, i}) << "\"/>\n";
      pad.pos_m = {0.0, 0.0, 0.0};
      write_shape(foot_geom_name(n), pad, part, true, Material::Silicone);
      colliders_.back().soft_pad = true;
      x_ << "      </body>\n";
    } else {
      write_shape(foot_geom_name(n), sphere, part, true, Material::Rubber);
    }
  }

  /// The tibia's direction and the FT axis, in the foot body's frame.
  void foot_directions(std::size_t leg, Vec& along, Vec& across) const {
    const Body* foot = find_body(robot_, robot_.legs[leg].foot);
    const Body* tibia = find_body(robot_, foot->parent);
    const Quat to_foot{foot->quat[0], -foot->quat[1], -foot->quat[2], -foot->quat[3]};
    const Quat inverse = normalized(to_foot);
    // In the tibia's frame: from the FT joint to the foot's origin.
    along = rotate(inverse, sub(foot->pos_m, tibia->joint_pos_m));
    across = rotate(inverse, tibia->joint_axis);
  }

  void write_tarsus(std::size_t leg, const Vec& centre) {
    const FeetParams& f = world_.feet;
    const std::string& n = robot_.legs[leg].name;
    Vec along{}, across{};
    foot_directions(leg, along, across);
    const double range = deg_to_rad(f.tarsus_range_deg);
    const double m = 0.5 * f.tarsus_mass_kg;  // each of the tarsus and its pad
    const double i = m * f.tarsus_length_m * f.tarsus_length_m / 3.0;
    // Tarsus frame: x along the tibia, y the FT axis (the hinge).
    x_ << "      <body name=\"" << n << "_tarsus\" pos=\"" << text(centre) << "\" quat=\""
       << text(frame_quat(along, across)) << "\">\n"
       << "      <inertial pos=\"" << text(Vec{0.5 * f.tarsus_length_m, 0, 0}) << "\" mass=\"" << number(2 * m)
       << "\" diaginertia=\"" << text(Vec{0.2 * i, i, i}) << "\"/>\n"
       << "      <joint name=\"" << n << "_tarsus_passive\" type=\"hinge\" axis=\"0 1 0\" stiffness=\""
       << number(f.tarsus_stiffness_nm_per_rad) << "\" damping=\"" << number(f.tarsus_damping_nms_per_rad)
       << "\" armature=\"" << number(kTarsusArmatureKgm2) << "\" frictionloss=\"0\" range=\"" << number(-range) << " "
       << number(range) << "\"/>\n"
       << "      <geom name=\"" << n << "_tarsus\" type=\"capsule\" fromto=\"0 0 0 " << number(f.tarsus_length_m)
       << " 0 0\" size=\"" << number(kTarsusRadiusM) << "\" mass=\"0\" material=\"tarsus\"/>\n"
       << "      <geom name=\"" << foot_geom_name(n) << "\" type=\"capsule\" fromto=\""
       << text(Vec{f.tarsus_length_m, -0.5 * f.tarsus_pad_width_m, 0}) << " "
       << text(Vec{f.tarsus_length_m, 0.5 * f.tarsus_pad_width_m, 0}) << "\" size=\"" << number(kTarsusPadRadiusM)
       << "\" mass=\"0\" material=\"tarsus\"/>\n"
       << "      </body>\n";
    colliders_.push_back({n + "_tarsus", Material::FinRay, true, leg, kFoot});
    colliders_.push_back({foot_geom_name(n), Material::FinRay, true, leg, kFoot});
  }

  void write_missing_mass() {
    const MissingMass& mm = robot_.missing_mass;
    const double mass = missing_mass_kg(world_, robot_);
    const Vec& h = mm.half_size_m;
    // A uniform box: I = m (b^2 + c^2) / 3 with half extents b, c.
    const Vec inertia{mass * (h[1] * h[1] + h[2] * h[2]) / 3.0, mass * (h[0] * h[0] + h[2] * h[2]) / 3.0,
                      mass * (h[0] * h[0] + h[1] * h[1]) / 3.0};
    x_ << "      <body name=\"missing_mass\" pos=\"" << text(mm.pos_m) << "\">\n"
       << "      <inertial pos=\"0 0 0\" mass=\"" << number(mass) << "\" diaginertia=\"" << text(inertia) << "\"/>\n"
       << "      <geom name=\"missing_mass\" type=\"box\" size=\"" << text(h) << "\" mass=\"0\" group=\"1\" "
       << "material=\"battery\"/>\n"
       << "      </body>\n";
  }
};

/// One explicit contact pair.
void pair(std::ostringstream& x, const std::string& g1, const std::string& g2, double friction,
          int condim = 3, double rolling = kNoRollingFrictionM, const std::string& solref = "",
          const std::string& solimp = "") {
  x << "    <pair geom1=\"" << g1 << "\" geom2=\"" << g2 << "\" condim=\"" << condim
    << "\" friction=\"" << friction5(friction, rolling) << "\"";
  if (!solref.empty()) x << " solref=\"" << solref << "\"";
  if (!solimp.empty()) x << " solimp=\"" << solimp << "\"";
  x << "/>\n";
}

/// Legs that can touch each other: neighbours on the same side (no leg of
/// that side has a role between theirs: front-middle and middle-hind on
/// ALPHA, front-hind on a robot without middle legs).
bool neighbours(const RobotDescription& robot, std::size_t a, std::size_t b) {
  const LegSpec& la = robot.legs[a];
  const LegSpec& lb = robot.legs[b];
  if (la.side != lb.side || la.role == lb.role) return false;
  const std::size_t lo = std::min(index(la.role), index(lb.role)), hi = std::max(index(la.role), index(lb.role));
  for (const LegSpec& other : robot.legs) {
    if (other.side == la.side && index(other.role) > lo && index(other.role) < hi) return false;
  }
  return true;
}

/// Robot geoms that can touch each other: the femur, tibia and foot of
/// neighbouring legs on one side; the tibia and foot of any leg with the
/// body. (The coxae and femora sit at the body, in contact with its
/// housings at every pose.)
void self_pairs(std::ostringstream& x, const FrictionTable& t, const RobotDescription& robot,
                const std::vector<Collider>& colliders) {
  for (const Collider& a : colliders) {
    if (!a.on_leg || a.segment < kFemur) continue;
    for (const Collider& b : colliders) {
      if (!b.on_leg) {
        if (a.segment >= kTibia) pair(x, a.geom, b.geom, t.shell_shell);
      } else if (b.segment >= kFemur && a.leg < b.leg && neighbours(robot, a.leg, b.leg)) {
        pair(x, a.geom, b.geom, t.shell_shell);
      }
    }
  }
}

/// The <contact> section: every pair of geoms that can touch, with the
/// friction of its two materials and, with the ball, the ball's compliance.
std::string contact_pairs(const WorldParams& p, const RobotDescription& robot, const std::vector<Collider>& colliders) {
  const FrictionTable& t = p.friction;
  const bool rigid = p.ball_kind == BallKind::Rigid;
  const Material ball = rigid ? Material::FibreglassBall : Material::PvcBall;
  const bool uneven = p.terrain_kind == TerrainKind::Uneven;
  const Material ground = uneven ? Material::Soil : Material::Laminate;
  std::ostringstream x;
  x.precision(9);
  std::ostringstream ball_ref, ball_imp;
  ball_ref.precision(6);
  ball_ref << p.ball.contact_timeconst_s << " " << p.ball.contact_dampratio;
  ball_imp << p.ball.contact_impedance << " " << p.ball.contact_impedance << " " << kBallImpedanceWidthM;
  // A silicone pad adds its own compliance: the slower of the two.
  std::ostringstream pad_ref;
  pad_ref << std::max(p.feet.soft_pad_timeconst_s, p.ball.contact_timeconst_s) << " 1";
  std::ostringstream pad_ground;
  pad_ground << p.feet.soft_pad_timeconst_s << " 1";
  x << "  <contact>\n";
  // The ball on the ground (rolling resistance, condim 6) and at the wall.
  const double r = 0.5 * p.ball.diameter_m;
  const BallSurfaceFriction& ball_on = rigid ? t.fibreglass_ball : t.pvc_ball;
  const double c_rr = ball_on.rolling_laminate + (uneven ? t.soil_rolling_added : 0.0);
  const double ball_ground = uneven ? ball_on.soil : ball_on.laminate;
  const bool with_ball = p.object != ObjectKind::None;  // the ball or the cylinder
  if (with_ball) pair(x, kBallGeom, kFloorGeom, ball_ground, 6, c_rr * r, ball_ref.str(), ball_imp.str());
  const bool wall = p.terrain_kind == TerrainKind::Wall;
  if (wall && with_ball) {
    pair(x, kBallGeom, kWallGeom, ball_on.wall, 3, kNoRollingFrictionM, ball_ref.str(), ball_imp.str());
  }
  for (const Collider& g : colliders) {
    pair(x, g.geom, kFloorGeom, friction_between(t, g.material, ground), 3, kNoRollingFrictionM,
         g.soft_pad ? pad_ground.str() : "");
    if (with_ball) {
      pair(x, g.geom, kBallGeom, friction_between(t, g.material, ball), 3, kNoRollingFrictionM,
           g.soft_pad ? pad_ref.str() : ball_ref.str(), ball_imp.str());
    }
    if (wall) pair(x, g.geom, kWallGeom, friction_between(t, g.material, Material::Wall));
  }
  self_pairs(x, t, robot, colliders);
  x << "  </contact>\n";
  return x.str();
}

std::string header(const WorldParams& p, const RobotDescription& robot) {
  const ActuatorParams& a = robot.actuator;
  std::ostringstream x;
  x.precision(9);
  x << "<mujoco model=\"scarab_" << (robot.name.empty() ? "robot" : robot.name) << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"" << p.timestep_s << "\" gravity=\"0 0 " << -p.gravity_mps2
    << "\" integrator=\"Euler\" cone=\"elliptic\" jacobian=\""
    << kConstraintJacobianNames[static_cast<std::size_t>(p.solver.jacobian)] << "\" iterations=\""
    << p.solver.iterations << "\" tolerance=\"" << p.solver.tolerance << "\"/>\n"
    << "  <size nconmax=\"" << kMaxContacts << "\" njmax=\"" << kMaxConstraintRows << "\" nstack=\""
    << kStackWords << "\"/>\n"
    << "  <visual><global offwidth=\"1920\" offheight=\"1080\"/>"
       "<quality shadowsize=\"1024\" offsamples=\"2\"/><map znear=\"0.01\"/></visual>\n"
    << "  <asset>\n"
    << "    <texture type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.85\" rgb2=\"0.12 0.16 0.24\" "
       "width=\"256\" height=\"256\"/>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.62 0.56 0.47\" "
       "rgb2=\"0.55 0.49 0.40\" width=\"512\" height=\"512\"/>\n"
    << "    <material name=\"floor\" texture=\"grid\" texrepeat=\"8 8\" texuniform=\"true\"/>\n"
    << "    <texture name=\"ballskin\" type=\"2d\" builtin=\"checker\" rgb1=\"0.85 0.2 0.15\" "
       "rgb2=\"0.95 0.8 0.2\" width=\"256\" height=\"256\"/>\n"
    << "    <material name=\"ball\" texture=\"ballskin\"/>\n"
    << "    <material name=\"shell\" rgba=\"0.2 0.2 0.22 1\"/>\n"
    << "    <material name=\"foot\" rgba=\"0.08 0.08 0.08 1\"/>\n"
    << "    <material name=\"tarsus\" rgba=\"0.2 0.55 0.9 1\"/>\n"
    << "    <material name=\"softpad\" rgba=\"0.9 0.5 0.1 1\"/>\n"
    << "    <material name=\"battery\" rgba=\"0.3 0.5 0.3 0.6\"/>\n";
  if (p.terrain_kind == TerrainKind::Uneven) {
    const double half = 0.5 * p.terrain.field_size_m;
    // Elevation range: data in [0, 1] times this; set generously above the bumps.
    x << "    <hfield name=\"" << kTerrainField << "\" nrow=\"" << p.terrain.field_cells
      << "\" ncol=\"" << p.terrain.field_cells << "\" size=\"" << half << " " << half << " "
      << terrain_elevation_range_m(p.terrain) << " 0.1\"/>\n";
  }
  x << "  </asset>\n";
  x << "  <custom>\n"
    << "    <numeric name=\"" << kServoProfileNumeric << "\" data=\"" << profile_velocity_radps(robot.servo_settings)
    << " " << profile_acceleration_radps2(robot.servo_settings) << "\"/>\n";
  if (p.terrain_kind == TerrainKind::Uneven) {
    const bool per_patch = p.terrain.sphere_contacts == HeightfieldContacts::OnePerPatch;
    x << "    <numeric name=\"" << kPatchContactsNumeric << "\" data=\"" << (per_patch ? 1 : 0) << "\"/>\n";
  }
  x << "  </custom>\n";
  // No contact comes from contype/conaffinity: every pair that can touch is
  // listed in <contact> with the friction of its two materials.
  x << "  <default>\n"
    << "    <geom contype=\"0\" conaffinity=\"0\" condim=\"3\"/>\n"
    << "    <position kp=\"" << a.kp_nm_per_rad << "\" forcelimited=\"true\" forcerange=\"" << -a.torque_limit_nm << " "
    << a.torque_limit_nm << "\"/>\n"
    << "    <default class=\"robot\"><geom material=\"shell\"/></default>\n"
    << "  </default>\n";
  return x.str();
}

/// The cylinder, in the ball's place and under its names (the object of
/// the rolling task): a free body whose z axis, the cylinder's, lies along
/// world y, across the rolling direction (-x). A thin-walled open tube:
/// I = m r^2 about its axis, m (r^2 / 2 + l^2 / 12) across it.
std::string cylinder_body(const WorldParams& p) {
  const double m = p.ball.mass_kg, r = 0.5 * p.ball.diameter_m, l = p.cylinder_length_m;
  const double axial = m * r * r, across = m * (0.5 * r * r + l * l / 12.0);
  std::ostringstream x;
  x.precision(9);
  x << "    <body name=\"" << kBallBody << "\" pos=\"" << text(Vec{0, 0, r}) << "\" quat=\""
    << text(axis_angle({1, 0, 0}, 0.5 * kPi)) << "\">\n"
    << "      <freejoint name=\"ball_free\"/>\n"
    << "      <inertial pos=\"0 0 0\" mass=\"" << m << "\" diaginertia=\"" << text(Vec{across, across, axial}) << "\"/>\n"
    << "      <geom name=\"" << kBallGeom << "\" type=\"cylinder\" size=\"" << r << " " << 0.5 * l
    << "\" material=\"ball\" mass=\"0\"/>\n"
    << "    </body>\n";
  return x.str();
}

std::string terrain_and_ball(const WorldParams& p) {
  const BallParams& ball = p.ball;
  const double ball_r = 0.5 * ball.diameter_m;
  std::ostringstream x;
  x.precision(9);
  x << "    <light directional=\"true\" pos=\"0 0 6\" dir=\"0.2 0.3 -1\" diffuse=\"0.8 0.8 0.8\" "
       "castshadow=\"true\"/>\n"
    << "    <light directional=\"true\" pos=\"0 0 6\" dir=\"-0.3 -0.2 -1\" diffuse=\"0.3 0.3 0.3\" "
       "castshadow=\"false\"/>\n";
  if (p.terrain_kind == TerrainKind::Uneven) {
    // Elevations are stored in [0, 1] over the field's range; lowered by
    // kFieldHalfRangeSigmas bump deviations, so the mean surface lies at
    // z = 0 but for half the range's margin (0.05 mm above it).
    x << "    <geom name=\"" << kFloorGeom << "\" type=\"hfield\" hfield=\"" << kTerrainField << "\" pos=\""
      << text(Vec{0, 0, -kFieldHalfRangeSigmas * p.terrain.bump_height_m})
      << "\" material=\"floor\" rgba=\"0.6 0.5 0.38 1\"/>\n";
  } else {
    x << "    <geom name=\"" << kFloorGeom << "\" type=\"plane\" size=\"0 0 0.05\" material=\"floor\"/>\n";
  }
  if (p.terrain_kind == TerrainKind::Wall) {
    // The pair rolls towards -x. Wall face at distance d from the ball's
    // start, its normal turned by the wall angle about z.
    const double a = deg_to_rad(p.terrain.wall_angle_deg);
    const double d = p.terrain.wall_distance_m + ball_r + 0.5 * kWallThicknessM;
    x << "    <geom name=\"" << kWallGeom << "\" type=\"box\" size=\""
      << text(Vec{0.5 * kWallThicknessM, kWallHalfWidthM, kWallHalfHeightM}) << "\" pos=\""
      << text(Vec{-d, 0.0, kWallHalfHeightM}) << "\" quat=\"" << text(axis_angle({0, 0, 1}, a))
      << "\" rgba=\"0.75 0.75 0.8 1\"/>\n";
  }
  if (p.object == ObjectKind::None) return x.str();
  if (p.object == ObjectKind::Cylinder) return x.str() + cylinder_body(p);
  // The ball: a free body with a thin shell's inertia; its compliance is set
  // on its contact pairs.
  const double shell_inertia = 2.0 / 3.0 * ball.mass_kg * ball_r * ball_r;
  x << "    <body name=\"" << kBallBody << "\" pos=\"" << text(Vec{0, 0, ball_r}) << "\">\n"
    << "      <freejoint name=\"ball_free\"/>\n"
    << "      <inertial pos=\"0 0 0\" mass=\"" << ball.mass_kg << "\" diaginertia=\""
    << text(Vec{shell_inertia, shell_inertia, shell_inertia}) << "\"/>\n"
    << "      <geom name=\"" << kBallGeom << "\" type=\"sphere\" size=\"" << ball_r
    << "\" material=\"ball\" mass=\"0\"/>\n"
    << "    </body>\n";
  return x.str();
}

std::string actuators(const RobotDescription& robot) {
  std::ostringstream x;
  x.precision(9);
  x << "  <actuator>\n";
  for (std::size_t leg = 0; leg < robot.leg_count(); ++leg) {
    for (Joint j : kAllJoints) {
      const ServoJoint& range = robot.leg_servos[joint_index(leg, j)];
      const std::string n = joint_name(robot.legs[leg].name, j);
      x << "    <position name=\"" << n << "\" joint=\"" << n
        << "\" ctrlrange=\"" << range.min_rad << " " << range.max_rad << "\"/>\n";
    }
  }
  x << "  </actuator>\n";
  return x.str();
}

}  // namespace

double terrain_elevation_range_m(const TerrainParams& t) {
  return 2.0 * kFieldHalfRangeSigmas * t.bump_height_m + kFieldRangeMarginM;
}

BallParams ball_preset(BallKind kind) {
  BallParams b;
  if (kind == BallKind::Rigid) {
    b.mass_kg = 4.6;
    b.contact_timeconst_s = 0.004;
    b.contact_dampratio = 1.0;
    b.contact_impedance = 0.95;
  }
  return b;
}

double friction_between(const FrictionTable& t, Material robot, Material surface) {
  const SurfaceFriction* f = nullptr;
  switch (robot) {
    case Material::Rubber: f = &t.rubber; break;
    case Material::FinRay: f = &t.fin_ray; break;
    case Material::Silicone: f = &t.silicone; break;
    case Material::Shell: f = &t.shell; break;
    default: throw std::invalid_argument("friction_between: not a robot material");
  }
  switch (surface) {
    case Material::Laminate: return f->laminate;
    case Material::Soil: return f->soil;
    case Material::PvcBall: return f->pvc_ball;
    case Material::FibreglassBall: return f->fibreglass_ball;
    case Material::Wall: return f->wall;
    case Material::Shell: return t.shell_shell;
    default: throw std::invalid_argument("friction_between: not a surface material");
  }
}

double leg_setup_mass_kg(const WorldParams& p, const RobotDescription& robot) {
  double added = 0.0;
  for (const LegSpec& leg : robot.legs) {
    if (has_tarsus(p.leg_setup, leg.role)) added += p.feet.tarsus_mass_kg;
    if (has_soft_pad(p.leg_setup, leg.role)) added += p.feet.soft_pad_mass_kg;
  }
  return added;
}

double missing_mass_kg(const WorldParams& p, const RobotDescription& robot) {
  return robot.total_mass_kg - bodies_mass_kg(robot) - leg_setup_mass_kg(p, robot);
}

std::vector<float> terrain_elevations(const TerrainParams& t, std::uint64_t seed) {
  const int n = t.field_cells;
  const double cell = t.field_size_m / (n - 1);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> white(0.0, 1.0);
  std::vector<double> h(static_cast<std::size_t>(n) * n);
  for (double& v : h) v = white(rng);
  // Separable Gaussian blur: correlation length bump_scale_m.
  const double sigma = std::max(0.5, t.bump_scale_m / cell);
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k) kernel[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  std::vector<double> tmp(h.size());
  auto at = [n](int r, int c) { return static_cast<std::size_t>(r) * n + c; };
  for (int pass = 0; pass < 2; ++pass) {
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        double sum = 0.0, wsum = 0.0;
        for (int k = -radius; k <= radius; ++k) {
          const int rr = pass == 0 ? r : std::clamp(r + k, 0, n - 1);
          const int cc = pass == 0 ? std::clamp(c + k, 0, n - 1) : c;
          sum += kernel[k + radius] * h[at(rr, cc)];
          wsum += kernel[k + radius];
        }
        tmp[at(r, c)] = sum / wsum;
      }
    }
    h.swap(tmp);
  }
  double mean = 0.0, var = 0.0;
  for (double v : h) mean += v;
  mean /= h.size();
  for (double v : h) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / h.size());
  const double range = terrain_elevation_range_m(t);
  std::vector<float> out(h.size());
  for (std::size_t k = 0; k < h.size(); ++k) {
    const double height = sd > 0.0 ? (h[k] - mean) / sd * t.bump_height_m : 0.0;
    out[k] = static_cast<float>(std::clamp(height / range + 0.5, 0.0, 1.0));
  }
  return out;
}

std::string joint_name(const std::string& leg, Joint joint) { return leg + "_" + std::string(name(joint)); }

std::string foot_geom_name(const std::string& leg) { return leg + "_foot"; }

std::string build_world_mjcf(const WorldParams& p, const RobotDescription& robot) {
  if (const std::string problem = validate(robot); !problem.empty()) {
    throw std::invalid_argument("robot: " + problem);
  }
  std::ostringstream x;
  x.precision(9);
  x << header(p, robot) << "  <worldbody>\n" << terrain_and_ball(p);
  RobotWriter writer(p, robot, x);
  writer.write(0.5 * p.ball.diameter_m);
  x << "  </worldbody>\n" << contact_pairs(p, robot, writer.colliders()) << actuators(robot) << "</mujoco>\n";
  return x.str();
}

}  // namespace scarab::sim
