#pragma once
// Generates the MJCF of a world from its typed parameters.
#include <cstdint>
#include <string>
#include <vector>

#include "core/robot_description.hpp"
#include "sim/world_params.hpp"

namespace scarab::sim {

/// The leg setups (paper): fin-ray tarsi on the front legs (FL, FL+SM),
/// silicone pads on the hind legs (FL+SM).
constexpr bool has_tarsus(LegSetup setup, LegGroup role) { return setup != LegSetup::NL && role == LegGroup::Front; }
constexpr bool has_soft_pad(LegSetup setup, LegGroup role) { return setup == LegSetup::FLSM && role == LegGroup::Hind; }

/// Names used in the generated model (bodies, joints, actuators, geoms).
/// "L1_BC": a leg joint and its actuator (the robot file's leg name).
std::string joint_name(const std::string& leg, Joint joint);
/// "L1_foot": the geom whose contacts are the foot's.
std::string foot_geom_name(const std::string& leg);
inline constexpr const char* kTorsoBody = "torso";
inline constexpr const char* kBallBody = "ball";
inline constexpr const char* kBallGeom = "ball";
inline constexpr const char* kFloorGeom = "floor";
inline constexpr const char* kWallGeom = "wall";
inline constexpr const char* kImuSite = "imu";
inline constexpr const char* kTerrainField = "terrain";
/// Custom numeric of a generated model: the servos' profile limits, rad/s
/// and rad/s^2 (the robot's servo settings), so that a saved model moves
/// as the generated one.
inline constexpr const char* kServoProfileNumeric = "scarab_servo_profile";

/// The MJCF document of the robot file's robot in the world. The uneven
/// terrain's heightfield is declared with its size; its elevations are
/// filled after loading (World). Every leg joint's reference angle (qpos0)
/// is its drawn angle, its actuator's ctrlrange its servo's limits.
std::string build_world_mjcf(const WorldParams& params, const RobotDescription& robot);

/// Sliding friction between a robot material and a surface material (or
/// shell on shell), from the world's friction table.
double friction_between(const FrictionTable& table, Material robot, Material surface);

/// Elevations of the uneven terrain, row-major, in [0, 1] of the
/// heightfield's elevation range: Gaussian white noise blurred to the bump
/// scale and scaled to the bump height (standard deviation). The seed alone
/// decides the terrain.
std::vector<float> terrain_elevations(const TerrainParams& terrain, std::uint64_t seed);
double terrain_elevation_range_m(const TerrainParams& terrain);

/// What the leg setup adds to the robot file's robot (tarsi, silicone
/// pads), kg; the missing mass is what the total leaves after it.
double leg_setup_mass_kg(const WorldParams& params, const RobotDescription& robot);
/// The missing mass block's mass in this world, kg: the robot's total less
/// its bodies and the leg setup's additions (positive: check_scenario).
double missing_mass_kg(const WorldParams& params, const RobotDescription& robot);

}  // namespace scarab::sim
