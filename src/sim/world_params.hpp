#pragma once
// Typed description of the simulated world around the robot (the robot is
// its robot file, core/robot_description.hpp): the ball, the terrain, the
// leg setup's feet, the friction of each pair of materials and the solver.
// The MJCF is generated from these structs and the robot file
// (model_builder.hpp), so every number here is a parameter that a scenario
// file or `--set` can change, and the compiled model can be saved
// (--save-model) and loaded on its own.
//
// Sources: paper-facts (ball size and mass, the leg setups) and, where the
// facts are silent, our choices, documented here and in ARCHITECTURE.md.
#include <array>
#include <string>
#include <string_view>

#include "core/legs.hpp"
#include "sim/heightfield_contact.hpp"

namespace scarab::sim {

/// The materials that can touch (paper section 2.2 and our robot model).
enum class Material { Rubber, FinRay, Silicone, Shell, Laminate, Soil, PvcBall, FibreglassBall, Wall };

/// Sliding friction of every pair of materials that can touch, and the
/// balls' rolling resistance, each set on an explicit contact pair (never
/// MuJoCo's "larger of the two"). Values: dry friction of the material
/// classes from handbook ranges, our estimates where no measurement exists;
/// the argument for each is in ARCHITECTURE.md ("Materials").
struct SurfaceFriction {
  double laminate = 0.8;
  double soil = 0.55;
  double pvc_ball = 0.7;
  double fibreglass_ball = 0.4;
  double wall = 0.5;
};

/// One ball's contact with the grounds and the wall.
struct BallSurfaceFriction {
  double laminate = 0.6;
  double soil = 0.6;
  double wall = 0.5;
  /// The ball's own rolling resistance c_rr on hard ground (laminate),
  /// dimensionless: its shell's hysteresis as it flattens under load.
  double rolling_laminate = 0.01;
};

struct FrictionTable {
  /// Textured rubber (the lab's feet; NL, and the middle and hind feet of
  /// FL). On the PVC ball calibrated (0.88; handbook range 0.5-1.2,
  /// ARCHITECTURE.md "The lab's ALPHA: calibration").
  SurfaceFriction rubber{0.8, 0.55, 0.88271, 0.4, 0.5};
  /// Compliant fin-ray tarsus (FL front legs): its rays catch the ground,
  /// more grip than the rubber cap on every surface. On the laminate
  /// calibrated (1.06; range 0.7-1.3).
  SurfaceFriction fin_ray{1.0605, 0.75, 0.8, 0.5, 0.6};
  /// Silicone pads (FL+SM hind feet): the grippiest on smooth surfaces.
  SurfaceFriction silicone{1.1, 0.6, 1.0, 0.8, 0.7};
  /// The robot's printed shell and leg links (PLA).
  SurfaceFriction shell{0.3, 0.4, 0.4, 0.25, 0.3};
  /// The balls on the grounds and the wall: sliding friction, and rolling
  /// resistance coefficients c_rr (dimensionless; MuJoCo's rolling friction
  /// is c_rr times the radius). The stiff fibreglass shell rolls with c_rr
  /// about 0.002 on laminate. The soft ball's is calibrated (0.052; range
  /// 0.005-0.06, an inflated PVC ball about 0.01: a slack ball under load
  /// flattens and rolls harder; ARCHITECTURE.md "The lab's ALPHA: calibration").
  BallSurfaceFriction pvc_ball{0.6, 0.6, 0.5, 0.051832};
  BallSurfaceFriction fibreglass_ball{0.35, 0.5, 0.3, 0.002};
  /// What the soil with sand adds to either ball's c_rr: the ball sinks in
  /// and pushes sand ahead of it (a stiff ball on sand about 0.04, against
  /// 0.002 on laminate), whatever the ball's own hysteresis.
  double soil_rolling_added = 0.04;
  /// Shell on shell (self-collision of legs and body).
  double shell_shell = 0.3;
};

enum class BallKind { Soft, Rigid };
inline constexpr std::array<std::string_view, 2> kBallKindNames = {"soft", "rigid"};

struct BallParams {
  /// Diameter, m (paper: 0.60 for both balls). Range [0.05, 3].
  double diameter_m = 0.6;
  /// Mass, kg (paper: soft 2.0, rigid 4.6). Inertia is a thin shell's,
  /// I = 2/3 m r^2. Range (0, 100].
  double mass_kg = 2.0;
  /// Contact of the ball with anything (MuJoCo solref time constant, s, and
  /// damping ratio; solimp impedance). An inflated ball is a linear spring of
  /// k = 2 pi p R (contact area F / p, patch radius sqrt(2 R x)): p = 3 kPa
  /// gives 5.7 kN/m for the 0.6 m fitness ball, so it sinks about 3.5 mm
  /// under its own weight and about 8 mm (a patch of 7 cm radius) under the
  /// robot too. In MuJoCo the static sag is (1 - d) g / (d k_ref), k_ref =
  /// d / (d^2 T^2 zeta^2); T = 0.06 s, zeta = 1, d = 0.9 give 3.5 mm. The
  /// fibreglass shell barely deforms: T = 0.004 s (twice the step), d = 0.95.
  /// The soft ball's T calibrated: 0.090 s, a slacker ball than the 3 kPa
  /// estimate's 0.06 s (its pressure is in no source; ARCHITECTURE.md
  /// "The lab's ALPHA: calibration"). Range [0.002, 1].
  double contact_timeconst_s = 0.090013;
  double contact_dampratio = 1.0;     ///< Range [0.05, 5].
  double contact_impedance = 0.9;     ///< solimp d. Range [0.5, 0.9999].
};

/// The preset of a ball kind (paper section 2.2).
BallParams ball_preset(BallKind kind);

/// The object of the task: the ball or a cylinder (rolling), or none
/// (walking). The cylinder is the ball's kind (material, compliance,
/// friction), diameter and mass as a thin-walled tube lying across the
/// rolling direction, cylinder_length_m long (our choice: the authors'
/// quadruped rolls a cylinder in a scene that is not public).
enum class ObjectKind { Ball, None, Cylinder };
inline constexpr std::array<std::string_view, 3> kObjectKindNames = {"ball", "none", "cylinder"};

enum class TerrainKind { Flat, Uneven, Wall };
inline constexpr std::array<std::string_view, 3> kTerrainKindNames = {"flat", "uneven", "wall"};

/// The terrain roughness ratio of Fig. 4 counts a typical peak-to-valley
/// height difference: this many standard deviations of the bump height.
inline constexpr double kBumpPeakToValleySigmas = 4.0;

struct TerrainParams {
  /// Uneven hard soil with some sand: a heightfield of random bumps,
  /// generated from the trial's seed. The sand's effect is in the friction
  /// table (less grip, more rolling resistance). Roughness as the paper
  /// states it, relative to the leg length: the bumps' standard deviation is
  /// 12 mm = 3.4 % of L, their typical peak-to-valley (4 sigma) 14 % of L;
  /// with a 0.15 m correlation length the rms slope is about 6 degrees.
  /// Standard deviation of the bump height, m. Range [0, 0.2].
  double bump_height_m = 0.012;
  /// Spatial correlation length of the bumps, m (a few times a foot). Range
  /// [0.01, 5].
  double bump_scale_m = 0.15;
  /// Heightfield extent (square, centred on the start), m, and resolution.
  double field_size_m = 12.0;     ///< Range [1, 100].
  int field_cells = 240;          ///< Range [16, 2048].
  /// Wall: distance from the ball's start to the wall face along the
  /// rolling direction, m, and the angle between the wall's normal and the
  /// rolling direction, degrees (0 = head on).
  double wall_distance_m = 1.2;   ///< Range [0.35, 20].
  double wall_angle_deg = 30.0;   ///< Range [-80, 80].
  /// How a sphere (the ball; the middle and hind feet) touches the
  /// heightfield: one contact per patch of touching surface, as on the
  /// plane (the soft ball then sags as much on both grounds: 7.95 mm at the
  /// default contact time constant), or MuJoCo's one per triangular prism
  /// under it (six for the soft ball, which then sagged 1.3 mm where the
  /// plane gave 3.5, at the constant of 2026-12-15). heightfield_contact.hpp; ARCHITECTURE, "Contacts with
  /// the heightfield".
  HeightfieldContacts sphere_contacts = HeightfieldContacts::OnePerPatch;
};

enum class LegSetup { NL, FL, FLSM };
inline constexpr std::array<std::string_view, 3> kLegSetupNames = {"NL", "FL", "FL+SM"};

/// Foot mechanics of the leg setups (paper section 2.2).
struct FeetParams {
  /// NL: the robot file's feet (ALPHA: the lab's spheres of textured
  /// rubber; friction in FrictionTable).
  /// FL: a compliant fin-ray tarsus mounted on each front foot: a passive
  /// hinge with a spring at the foot's centre, its axis the FT joint's, a
  /// short tarsus along the tibia and a wide pad lying across the leg
  /// (lateral support) of grippy TPU; the pad is the foot from then on.
  double tarsus_length_m = 0.05;         ///< Range [0.005, 0.3].
  double tarsus_pad_width_m = 0.07;      ///< across the leg. Range [0.005, 0.3].
  /// In no source: calibrated (2.09 N m/rad; range 0.5-12). Range (0, 100].
  double tarsus_stiffness_nm_per_rad = 2.0854;
  double tarsus_damping_nms_per_rad = 0.05;   ///< Range [0, 10].
  double tarsus_range_deg = 35.0;        ///< passive range +-. Range [1, 90].
  double tarsus_mass_kg = 0.03;          ///< Range (0, 1].
  /// FL+SM: soft silicone on the hind feet: a sphere of this radius around
  /// the foot's centre, softer (contact time constant; friction in
  /// FrictionTable), of this mass.
  double soft_pad_radius_m = 0.025;      ///< Range [0.003, 0.1].
  double soft_pad_timeconst_s = 0.02;    ///< Range [0.002, 1].
  double soft_pad_mass_kg = 0.005;       ///< Range [0, 1].
};

/// How MuJoCo assembles and solves the contact constraints. These change
/// how fast a step is computed, not the physics: the same Newton solver
/// minimises the same convex problem with elliptic (Coulomb) friction cones.
enum class ConstraintJacobian { Dense, Sparse };
inline constexpr std::array<std::string_view, 2> kConstraintJacobianNames = {"dense", "sparse"};

struct SolverParams {
  /// Sparse: the Newton solver's Hessian is factorised and updated in
  /// MuJoCo's sparse format. With 32 degrees of freedom MuJoCo would pick
  /// dense, but the robot's kinematic tree makes the Hessian sparse, and
  /// with elliptic cones each contact in the cone's middle zone costs rank-1
  /// Cholesky updates every iteration (36-41 % of a trial's time under
  /// `perf` when dense). Sparse: the default trial 1.62 -> 1.39 s, a soft
  /// ball on uneven ground 3.43 -> 2.27 s, trajectories equal to rounding
  /// (ARCHITECTURE, Performance).
  ConstraintJacobian jacobian = ConstraintJacobian::Sparse;
  /// Newton iterations per step (MuJoCo's default). Range [1, 1000].
  int iterations = 100;
  /// Relative cost improvement that ends the iterations (MuJoCo's
  /// default). Range [1e-12, 1e-3].
  double tolerance = 1e-8;
};

struct WorldParams {
  /// An MJCF file to load instead of generating the model (e.g. one written
  /// by --save-model and edited by hand); it must name its bodies, joints,
  /// actuators and geoms as the generated one does. Empty: generate.
  std::string model_file;
  /// Physics time step, s (2 ms or finer). Range [0.0001, 0.002].
  double timestep_s = 0.002;
  double gravity_mps2 = 9.81;  ///< Range [0.01, 100].
  SolverParams solver;
  /// With none, the world has no ball (and nothing of the ball's: its
  /// contact pairs, its mass); the ball's readings are NaN.
  ObjectKind object = ObjectKind::Ball;
  /// The cylinder's length along its axis, m (world.object cylinder; ours:
  /// as long as it is wide). Range [0.05, 3].
  double cylinder_length_m = 0.6;
  BallKind ball_kind = BallKind::Soft;
  TerrainKind terrain_kind = TerrainKind::Flat;
  LegSetup leg_setup = LegSetup::FL;
  BallParams ball;
  TerrainParams terrain;
  FeetParams feet;
  FrictionTable friction;
};

}  // namespace scarab::sim
