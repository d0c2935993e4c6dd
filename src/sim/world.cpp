#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <limits>
#include <malloc.h>
#include <memory>
#include <mutex>
#include <vector>

#include "core/units.hpp"
#include "sim/heightfield_contact.hpp"

namespace scarab::sim {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string one_line(std::string text);
void throw_on_error(const char* message) { throw SimError("MuJoCo error: " + one_line(message)); }
/// MuJoCo's warnings through mju_warning, this thread's: those of mj_warning
/// (also counted in mjData::warning) and any the engine raises directly,
/// which no per-data counter holds. A World counts those its own physics
/// steps raise (World::step), on whatever thread it steps.
struct UserWarnings {
  long count = 0;
  std::string last;
};
thread_local UserWarnings t_user_warnings;

void count_warning(const char* message) {
  ++t_user_warnings.count;
  t_user_warnings.last = one_line(message);
}

/// MuJoCo's messages may span lines; ours are one line.
std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

int require_id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw SimError("model has no " + std::string(mju_type2Str(type)) + " named '" + name + "'");
  return id;
}

mjModel* compile(const std::string& mjcf) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "scarab_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(mjcf.size())) != 0) {
    throw SimError("cannot create the in-memory model file");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], mjcf.data(), mjcf.size());
  char error[1024] = "";
  mjModel* model = mj_loadXML(file, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model) throw SimError("generated model does not compile: " + one_line(error));
  return model;
}

/// Compiled models of the last documents, so that the trials of one
/// condition (the same document; the terrain's elevations and the posture
/// come after) compile once per process: mj_loadXML takes 5-10 ms and holds
/// a process-wide lock, a copy 0.2 ms. A copy equals the compiled model.
constexpr std::size_t kCompiledModelsKept = 8;

mjModel* compiled_copy(const std::string& mjcf) {
  static std::mutex mutex;
  static std::deque<std::pair<std::string, std::unique_ptr<mjModel, void (*)(mjModel*)>>> kept;
  std::lock_guard<std::mutex> lock(mutex);
  auto found = std::find_if(kept.begin(), kept.end(), [&](const auto& entry) { return entry.first == mjcf; });
  if (found == kept.end()) {
    kept.emplace_back(mjcf, std::unique_ptr<mjModel, void (*)(mjModel*)>(compile(mjcf), &mj_deleteModel));
    if (kept.size() > kCompiledModelsKept) kept.pop_front();
    found = std::prev(kept.end());
  }
  mjModel* copy = mj_copyModel(nullptr, found->second.get());
  if (!copy) throw SimError("cannot copy the compiled model");
  return copy;
}

/// glibc serves blocks of 128 KB or more with mmap and gives freed memory
/// above its trim threshold back to the kernel, so every trial's mjData (a
/// 4 MB stack) and mjModel were faulted in again page by page: 24 of the 30
/// ms a trial's setup took without the settling (perf: page faults and
/// memset under mj_makeData and mj_copyModel; ARCHITECTURE, Performance).
/// Kept in the heap, the next trial reuses them.
constexpr int kLargestHeapBlockBytes = 32 << 20;  // glibc's maximum mmap threshold
constexpr int kFreedHeapKeptBytes = 256 << 20;

void keep_freed_memory_in_the_heap() {
  mallopt(M_MMAP_THRESHOLD, kLargestHeapBlockBytes);
  mallopt(M_TRIM_THRESHOLD, kFreedHeapKeptBytes);
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_on_error;
    mju_user_warning = count_warning;
    keep_freed_memory_in_the_heap();
  });
  install_heightfield_contacts();
}

World::World(const WorldParams& params, const RobotDescription& robot, std::uint64_t terrain_seed) {
  set_imu_mount(robot.imu);
  install_mujoco_handlers();
  mjcf_ = build_world_mjcf(params, robot);
  model_ = compiled_copy(mjcf_);
  if (params.terrain_kind == TerrainKind::Uneven) {
    const std::vector<float> h = terrain_elevations(params.terrain, terrain_seed);
    const int field = require_id(model_, mjOBJ_HFIELD, kTerrainField);
    std::memcpy(model_->hfield_data + model_->hfield_adr[field], h.data(), h.size() * sizeof(float));
  }
  std::vector<std::string> legs;
  for (const LegSpec& leg : robot.legs) legs.push_back(leg.name);
  bind(legs);
}

World::World(const std::string& model_path) {
  install_mujoco_handlers();
  char error[1024] = "";
  if (!std::ifstream(model_path)) throw SimError(model_path + ": cannot open the model file");
  model_ = mj_loadXML(model_path.c_str(), nullptr, error, sizeof(error));
  if (!model_) throw SimError(model_path + ": malformed model: " + one_line(error));
  // Saving needs the document: keep the file's text.
  std::ifstream in(model_path);
  mjcf_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  // The legs, in the order of their actuators: "<leg>_BC" starts one.
  std::vector<std::string> legs;
  std::string bc_suffix(1, '_');  // built in two steps: GCC 12 warns falsely (-Wrestrict) on "_" + string
  bc_suffix += name(Joint::BC);
  for (int a = 0; a < model_->nu; ++a) {
    const std::string n = mj_id2name(model_, mjOBJ_ACTUATOR, a) ? mj_id2name(model_, mjOBJ_ACTUATOR, a) : "";
    if (n.size() > bc_suffix.size() && n.compare(n.size() - bc_suffix.size(), bc_suffix.size(), bc_suffix) == 0) {
      legs.push_back(n.substr(0, n.size() - bc_suffix.size()));
    }
  }
  if (legs.empty() || legs.size() > kMaxLegs) {
    throw SimError(model_path + ": " + std::to_string(legs.size()) + " legs (actuators named <leg>_BC; allowed: 1 to " +
                   std::to_string(kMaxLegs) + ")");
  }
  bind(legs);
}

World::~World() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void World::bind(const std::vector<std::string>& leg_names) {
  const mjModel* m = model_;
  leg_count_ = leg_names.size();
  leg_names_ = leg_names;
  for (std::size_t leg = 0; leg < leg_count_; ++leg) {
    for (Joint j : kAllJoints) {
      const std::size_t k = joint_index(leg, j);
      const std::string n = joint_name(leg_names[leg], j);
      actuator_[k] = require_id(m, mjOBJ_ACTUATOR, n);
      const int joint = require_id(m, mjOBJ_JOINT, n);
      joint_qpos_[k] = m->jnt_qposadr[joint];
      joint_dof_[k] = m->jnt_dofadr[joint];
    }
    foot_geom_[leg] = require_id(m, mjOBJ_GEOM, foot_geom_name(leg_names[leg]));
  }
  torso_body_ = require_id(m, mjOBJ_BODY, kTorsoBody);
  // MuJoCo lists a parent before its children: a body is a segment if its
  // parent is one and no joint moves it against that parent.
  body_segment_.assign(static_cast<std::size_t>(m->nbody), false);
  body_segment_[static_cast<std::size_t>(torso_body_)] = true;
  for (int b = torso_body_ + 1; b < m->nbody; ++b) {
    body_segment_[static_cast<std::size_t>(b)] =
        body_segment_[static_cast<std::size_t>(m->body_parentid[b])] && m->body_jntnum[b] == 0;
  }
  // A world without a ball (the walking task) has neither: -1.
  ball_body_ = mj_name2id(m, mjOBJ_BODY, kBallBody);
  ball_geom_ = ball_body_ >= 0 ? require_id(m, mjOBJ_GEOM, kBallGeom) : -1;
  floor_geom_ = require_id(m, mjOBJ_GEOM, kFloorGeom);
  wall_geom_ = mj_name2id(m, mjOBJ_GEOM, kWallGeom);  // -1: no wall in this world
  const int profile = mj_name2id(m, mjOBJ_NUMERIC, kServoProfileNumeric);
  if (profile >= 0 && m->numeric_size[profile] == 2) {
    profile_velocity_radps_ = m->numeric_data[m->numeric_adr[profile]];
    profile_acceleration_radps2_ = m->numeric_data[m->numeric_adr[profile] + 1];
  }
  torso_qpos_ = m->jnt_qposadr[m->body_jntadr[torso_body_]];
  ball_qpos_ = ball_body_ >= 0 ? m->jnt_qposadr[m->body_jntadr[ball_body_]] : -1;
  data_ = mj_makeData(model_);
  if (!data_) throw SimError("cannot allocate MuJoCo data");
  mj_forward(model_, data_);
}

void World::save_model(const std::string& path) const {
  // mj_saveLastXML writes the last XML this process parsed; rebuild from our
  // own document so that it is this world's model.
  if (!mjcf_.empty()) mj_deleteModel(compile(mjcf_));
  char error[1024] = "";
  if (!mj_saveLastXML(path.c_str(), model_, error, sizeof(error))) {
    throw SimError(path + ": cannot save the model: " + error);
  }
}

void World::set_joint_targets(const JointArray& targets) {
  goal_ = targets;
  if (profile_velocity_radps_ > 0.0) return;  // the profile takes the set points there
  set_point_ = targets;
  for (std::size_t k = 0; k < leg_count_ * kJointsPerLeg; ++k) data_->ctrl[actuator_[k]] = targets[k];
}

void World::step() {
  if (profile_velocity_radps_ > 0.0) {
    const double dt = model_->opt.timestep;
    for (std::size_t k = 0; k < leg_count_ * kJointsPerLeg; ++k) {
      profile_step(profile_[k], goal_[k], profile_velocity_radps_, profile_acceleration_radps2_, dt);
      set_point_[k] = profile_[k].position;
      data_->ctrl[actuator_[k]] = set_point_[k];
    }
  }
  const long before = t_user_warnings.count;
  mj_step(model_, data_);
  if (t_user_warnings.count != before) {
    direct_warnings_ += t_user_warnings.count - before;
    last_direct_warning_ = t_user_warnings.last;
  }
}

void World::scale_servo_torque(std::size_t joint, double factor) {
  const int a = actuator_[joint];
  model_->actuator_forcerange[2 * a] *= factor;
  model_->actuator_forcerange[2 * a + 1] *= factor;
}

void World::set_torso_push(const Vec3& force_n) {
  mjtNum* f = data_->xfrc_applied + 6 * torso_body_;
  f[0] = force_n.x;
  f[1] = force_n.y;
  f[2] = force_n.z;
}

double World::joint_angle(std::size_t leg, Joint joint) const {
  return data_->qpos[joint_qpos_[joint_index(leg, joint)]];
}

void World::set_joint_angles(const JointArray& angles) {
  for (std::size_t k = 0; k < leg_count_ * kJointsPerLeg; ++k) {
    data_->qpos[joint_qpos_[k]] = angles[k];
    data_->qvel[joint_dof_[k]] = 0.0;
    profile_[k] = {angles[k], 0.0};
  }
}

namespace {

/// The lowest z of a geom's surface (spheres, capsules, boxes, cylinders as
/// capsules; others by their bounding sphere), m.
double lowest_point_z(const mjModel* m, const mjData* d, int g) {
  const mjtNum* p = d->geom_xpos + 3 * g;
  const mjtNum* R = d->geom_xmat + 9 * g;  // row-major: R[6..8] the local axes' z components
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      return p[2] - size[0];
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER:
      return p[2] - std::fabs(R[8]) * size[1] - size[0];
    case mjGEOM_BOX:
      return p[2] - std::fabs(R[6]) * size[0] - std::fabs(R[7]) * size[1] - std::fabs(R[8]) * size[2];
    default:
      return p[2] - m->geom_rbound[g];
  }
}

}  // namespace

void World::stand_on_ground(const JointArray& angles, double x_m) {
  mj_resetData(model_, data_);
  set_joint_angles(angles);
  set_joint_targets(angles);
  mjtNum* torso = data_->qpos + torso_qpos_;
  torso[0] = x_m;
  torso[1] = 0.0;
  torso[3] = 1.0;  // level, facing +x
  torso[4] = torso[5] = torso[6] = 0.0;
  mj_kinematics(model_, data_);
  double lowest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < model_->ngeom; ++g) {
    if (model_->body_rootid[model_->geom_bodyid[g]] == torso_body_) lowest = std::min(lowest, lowest_point_z(model_, data_, g));
  }
  torso[2] += kStandGapM - lowest;
  // On uneven ground the mean surface is z = 0 and bumps stand above it.
  raise_until_clear(ClearOf::Ground);
}

void World::raise_until_clear(ClearOf what) {
  mjtNum* torso = data_->qpos + torso_qpos_;
  const auto in_robot = [this](int geom) { return model_->body_rootid[model_->geom_bodyid[geom]] == torso_body_; };
  for (int iter = 0; iter < kMaxRaiseSteps; ++iter) {
    mj_forward(model_, data_);
    double deepest = 0.0;
    for (int c = 0; c < data_->ncon; ++c) {
      const mjContact& con = data_->contact[c];
      // The robot's own contacts move with it: raising clears none of them.
      const bool with_itself = in_robot(con.geom1) && in_robot(con.geom2);
      const bool counts = what == ClearOf::Everything ? !with_itself
                                                      : con.geom1 == floor_geom_ || con.geom2 == floor_geom_;
      if (counts) deepest = std::min(deepest, con.dist);
    }
    if (deepest > -kStartPenetrationM) {
      mj_forward(model_, data_);
      return;
    }
    torso[2] += kRaiseStepM;
  }
  throw SimError("the robot cannot be raised clear of " +
                 std::string(what == ClearOf::Everything ? "the ground and the object" : "the ground") + " within " +
                 std::to_string(kRaiseStepM * kMaxRaiseSteps) + " m");
}

std::vector<PerLeg<Vec3>> World::foot_positions_at(const std::vector<JointArray>& angle_sets) const {
  std::unique_ptr<mjData, void (*)(mjData*)> scratch(mj_makeData(model_), &mj_deleteData);
  if (!scratch) throw SimError("cannot allocate MuJoCo data for forward kinematics");
  mj_copyData(scratch.get(), model_, data_);
  std::vector<PerLeg<Vec3>> feet(angle_sets.size());
  for (std::size_t s = 0; s < angle_sets.size(); ++s) {
    for (std::size_t k = 0; k < leg_count_ * kJointsPerLeg; ++k) scratch->qpos[joint_qpos_[k]] = angle_sets[s][k];
    mj_kinematics(model_, scratch.get());
    feet[s] = feet_in(scratch.get());
  }
  return feet;
}

bool World::ball_touches_wall() const {
  return wall_geom_ >= 0 && any_contact([&](int g, int other) { return g == ball_geom_ && other == wall_geom_; });
}

PerLeg<Vec3> World::feet_in(const mjData* d) const {
  PerLeg<Vec3> feet{};
  for (std::size_t leg = 0; leg < leg_count_; ++leg) {
    const mjtNum* p = d->geom_xpos + 3 * foot_geom_[leg];
    feet[leg] = {p[0], p[1], p[2]};
  }
  return feet;
}

PerLeg<Vec3> World::foot_positions() const { return feet_in(data_); }

namespace {
/// The torso's rotation (MuJoCo's xmat: row-major, columns = body axes in the world).
Rotation3 torso_rotation(const mjData* d, int torso_body) {
  Rotation3 r{};
  std::copy_n(d->xmat + 9 * torso_body, r.size(), r.begin());
  return r;
}
}  // namespace

void World::torso_roll_pitch_deg(double& roll, double& pitch) const {
  // A sensor along the torso's own axes: roll atan2(R21, R22), pitch
  // asin(R20), the height of the body's x axis (head up positive).
  const ImuAngles a = robot_angles_from_imu_deg(torso_rotation(data_, torso_body_), ImuMount{});
  roll = a.roll_deg;
  pitch = a.pitch_deg;
}

void World::set_imu_mount(const ImuMount& mount) {
  if (const std::string why = validate(mount); !why.empty()) throw SimError(why);
  imu_mount_ = mount;
}

ImuAngles World::imu_angles_deg() const {
  return robot_angles_from_imu_deg(torso_rotation(data_, torso_body_), imu_mount_);
}

double World::torso_yaw_deg() const {
  const mjtNum* R = data_->xmat + 9 * torso_body_;
  return rad_to_deg(std::atan2(R[3], R[0]));
}

Vec3 World::ball_position() const {
  if (!has_ball()) return {kNaN, kNaN, kNaN};
  const mjtNum* p = data_->xpos + 3 * ball_body_;
  return {p[0], p[1], p[2]};
}

Vec3 World::torso_position() const {
  const mjtNum* p = data_->xipos + 3 * torso_body_;
  return {p[0], p[1], p[2]};
}

Vec3 World::robot_com() const {
  const mjtNum* p = data_->subtree_com + 3 * torso_body_;
  return {p[0], p[1], p[2]};
}

double World::ball_radius() const { return has_ball() ? model_->geom_size[3 * ball_geom_] : 0.0; }

std::array<double, 4> World::ball_quat() const {
  if (!has_ball()) return {kNaN, kNaN, kNaN, kNaN};
  const mjtNum* q = data_->xquat + 4 * ball_body_;
  return {q[0], q[1], q[2], q[3]};
}

double World::ball_horizontal_speed_mps() const {
  if (!has_ball()) return 0.0;
  const Vec3 v = ball_velocity_mps();
  return std::hypot(v.x, v.y);
}

Vec3 World::ball_velocity_mps() const {
  if (!has_ball()) return {kNaN, kNaN, kNaN};
  // A free joint's first three velocities: its origin's, world frame.
  const mjtNum* v = data_->qvel + model_->jnt_dofadr[model_->body_jntadr[ball_body_]];
  return {v[0], v[1], v[2]};
}

Vec3 World::ball_angular_velocity_radps() const {
  if (!has_ball()) return {kNaN, kNaN, kNaN};
  // A free joint's last three velocities are in the body's own frame:
  // rotated to the world's by the body's orientation (xmat, row-major).
  const mjtNum* local = data_->qvel + model_->jnt_dofadr[model_->body_jntadr[ball_body_]] + 3;
  mjtNum world[3];
  mju_rotVecMat(world, local, data_->xmat + 9 * ball_body_);
  return {world[0], world[1], world[2]};
}

double World::robot_mass_kg() const {
  double mass = 0.0;
  for (int b = 1; b < model_->nbody; ++b) {
    if (model_->body_rootid[b] == torso_body_) mass += model_->body_mass[b];
  }
  return mass;
}

double World::ball_mass_kg() const { return has_ball() ? model_->body_mass[ball_body_] : 0.0; }

bool World::state_is_finite() const {
  for (int k = 0; k < model_->nq; ++k) {
    if (!std::isfinite(data_->qpos[k])) return false;
  }
  return true;
}

FeetReading World::feet() const {
  FeetReading out{};
  PerLeg<Vec3> weighted{};
  mjtNum force[6];
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    for (std::size_t leg = 0; leg < leg_count_; ++leg) {
      const int foot = foot_geom_[leg];
      if (con.geom1 != foot && con.geom2 != foot) continue;
      const int other = con.geom1 == foot ? con.geom2 : con.geom1;
      mj_contactForce(model_, data_, c, force);  // force[0]: normal, contact frame
      out.normal_force_n[leg] += force[0];
      // The force on geom2 in world z (the frame's rows: normal from geom1
      // to geom2, then the tangents); the foot's share with its sign.
      const double on_geom2_z = force[0] * con.frame[2] + force[1] * con.frame[5] + force[2] * con.frame[8];
      const double up_on_foot = con.geom2 == foot ? on_geom2_z : -on_geom2_z;
      if (other == ball_geom_) {
        out.contact[leg] = foot_contact_of(out.contact[leg], FootContact::Ball);
        out.ball_load_n[leg] += up_on_foot;
      } else if (other == wall_geom_) {
        out.contact[leg] = foot_contact_of(out.contact[leg], FootContact::Wall);
      } else if (model_->geom_bodyid[other] == 0) {
        out.contact[leg] = foot_contact_of(out.contact[leg], FootContact::Ground);
        out.ground_load_n[leg] += up_on_foot;
        weighted[leg].x += up_on_foot * con.pos[0];
        weighted[leg].y += up_on_foot * con.pos[1];
        weighted[leg].z += up_on_foot * con.pos[2];
      }
    }
  }
  const PerLeg<Vec3> centres = feet_in(data_);
  for (std::size_t leg = 0; leg < leg_count_; ++leg) {
    const double load = out.ground_load_n[leg];
    out.ground_load_point[leg] = load > 0.0 ? Vec3{weighted[leg].x / load, weighted[leg].y / load, weighted[leg].z / load}
                                            : centres[leg];
  }
  return out;
}

bool World::body_touches_ground() const {
  return any_contact([&](int g, int other) {
    return is_body_segment_geom(g) && model_->geom_bodyid[other] == 0 && other != wall_geom_;
  });
}

bool World::body_touches_ball() const {
  return any_contact([&](int g, int other) { return is_body_segment_geom(g) && other == ball_geom_; });
}

double World::actuator_positive_power_w() const {
  double power = 0.0;
  for (std::size_t k = 0; k < leg_count_ * kJointsPerLeg; ++k) {
    const double p = data_->actuator_force[actuator_[k]] * data_->qvel[joint_dof_[k]];
    if (p > 0.0) power += p;
  }
  return power;
}

int World::warning_count() const {
  int n = 0;
  for (int k = 0; k < mjNWARNING; ++k) {
    // A full scene is the renderer's (mjv_updateScene on this data for a
    // video), not the physics': a trial with a video fails as one without.
    if (k != mjWARN_VGEOMFULL) n += data_->warning[k].number;
  }
  if (n == 0) n += static_cast<int>(direct_warnings_);
  return n;
}

std::string World::first_warning() const {
  static const char* names[mjNWARNING] = {"inertia", "contact list full", "constraint list full",
                                          "visual geoms full", "bad qpos", "bad qvel", "bad qacc",
                                          "bad ctrl"};
  for (int k = 0; k < mjNWARNING; ++k) {
    if (k != mjWARN_VGEOMFULL && data_->warning[k].number > 0) return std::string("MuJoCo warning: ") + names[k];
  }
  if (direct_warnings_ > 0) return "MuJoCo warning: " + last_direct_warning_;
  return {};
}

}  // namespace scarab::sim
