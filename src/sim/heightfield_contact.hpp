#pragma once
// Contacts of a sphere (the ball; the middle and hind feet) with the uneven
// ground's heightfield: one contact where the sphere touches the surface,
// as on the plane, instead of one per triangle under it.
//
// Why: MuJoCo 2.2.2 collides a heightfield with a sphere prism by prism
// (two triangular prisms per cell, libccd's MPR for each) and returns one
// contact for every prism the sphere overlaps. The soft ball's flattening
// spreads over about six cells (its 7 cm patch on 5 cm cells), so it gets
// six soft contacts in parallel where the plane gives it one: it sank
// 1.3 mm into a flat heightfield against 3.5 mm into the plane (the sag its
// material gave, BallParams, at the contact time constant of 2026-12-15;
// 7.95 mm on the plane at today's), i.e. it was 2.7 times stiffer on the
// uneven ground than on the flat. Here every contact is a local minimum of the
// distance from the sphere's centre to the same triangulated surface (the
// closest point of a triangle that no nearer triangle shares), so a flat
// patch gives one contact, a sphere in a fold two, and the soft ball's
// compliance is the same on both grounds. It is also exact and cheap
// (closest points, no iterative MPR). ARCHITECTURE, "Contacts with the
// heightfield", has the measurements.
//
// MuJoCo picks a collision function per pair of geom types from its global
// table mjCOLLISIONFUNC; install_heightfield_contacts() puts this one in the
// (heightfield, sphere) slot once per process. It acts on models that carry
// the custom numeric kPatchContactsNumeric = 1 (the generated uneven world,
// HeightfieldContacts::OnePerPatch); any other model, e.g. a saved one
// without it or one made with OnePerPrism, keeps MuJoCo's own function.

#include <array>
#include <string_view>

#include <mujoco/mujoco.h>

namespace scarab::sim {

enum class HeightfieldContacts { OnePerPatch, OnePerPrism };
inline constexpr std::array<std::string_view, 2> kHeightfieldContactsNames = {"one_per_patch",
                                                                              "one_per_prism"};

/// The model's custom numeric that selects one contact per patch (value 1).
inline constexpr const char* kPatchContactsNumeric = "scarab_heightfield_patch_contacts";

using Point3 = std::array<double, 3>;

/// Which part of a triangle its closest point to a query point lies on.
enum class TriangleFeature { Face, Edge, Vertex };

struct ClosestPoint {
  Point3 point;
  TriangleFeature feature;
};

/// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time
/// Collision Detection, 5.1.5) and the feature it lies on.
ClosestPoint closest_point_on_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c);

/// MuJoCo collision function (mjfCollision) for geom1 a heightfield and
/// geom2 a sphere: one contact per local minimum of the distance from the
/// sphere's centre to the heightfield's triangles, within `margin`.
int heightfield_sphere_patch_contacts(const mjModel* m, const mjData* d, mjContact* con, int field_geom,
                                      int sphere_geom, mjtNum margin);

/// Puts heightfield_sphere_patch_contacts in MuJoCo's collision table (once;
/// thread-safe). Models without kPatchContactsNumeric = 1 still get
/// MuJoCo's function.
void install_heightfield_contacts();

}  // namespace scarab::sim
