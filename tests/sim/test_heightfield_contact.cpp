// A sphere on the heightfield gets one contact per patch of touching
// surface, so the soft ball is as compliant on the uneven ground as on the
// plane; MuJoCo's own function, still selectable, gives one per prism.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sim/heightfield_contact.hpp"
#include "sim/world.hpp"

namespace scarab::sim {
namespace {

constexpr double kBallRadiusM = 0.3;
constexpr int kFieldCells = 41;          // 5 cm cells over 2 m, as the trials' 240 over 12 m
constexpr double kFieldHalfM = 1.0;
constexpr double kFieldTopM = 0.1;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

/// A ball with the soft ball's contact (2 kg, T = 0.06 s, d = 0.9) above
/// either a heightfield (its elevations in [0, 1] from `elevation`) or a
/// plane. `patch`: the model asks for one contact per patch.
struct Scene {
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;

  Scene(bool heightfield, bool patch, const std::function<double(double, double)>& elevation = {}) {
    install_mujoco_handlers();
    std::string xml = "<mujoco><option timestep=\"0.002\" cone=\"elliptic\"/>";
    if (heightfield) {
      xml += "<asset><hfield name=\"f\" nrow=\"" + std::to_string(kFieldCells) + "\" ncol=\"" +
             std::to_string(kFieldCells) + "\" size=\"1 1 0.1 0.1\"/></asset>";
      xml += std::string("<custom><numeric name=\"") + kPatchContactsNumeric + "\" data=\"" + (patch ? "1" : "0") +
             "\"/></custom>";
    }
    xml += "<worldbody>";
    xml += heightfield ? "<geom name=\"ground\" type=\"hfield\" hfield=\"f\" contype=\"0\" conaffinity=\"0\"/>"
                       : "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"0\"/>";
    xml +=
        "<body name=\"ball\" pos=\"0 0 0.5\"><freejoint/><geom name=\"ball\" type=\"sphere\" size=\"0.3\" "
        "mass=\"2\" contype=\"0\" conaffinity=\"0\"/></body></worldbody>"
        "<contact><pair geom1=\"ground\" geom2=\"ball\" condim=\"6\" solref=\"0.06 1\" "
        "solimp=\"0.9 0.9 0.001 0.5 2\" friction=\"0.6 0.6 0.005 0.015 0.015\"/></contact></mujoco>";
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], xml.data(), xml.size());
    char error[512] = "";
    model.reset(mj_loadXML("scene.xml", vfs.get(), error, sizeof(error)));
    mj_deleteVFS(vfs.get());
    if (!model) throw std::runtime_error(error);
    if (heightfield && elevation) {
      const double cell = 2.0 * kFieldHalfM / (kFieldCells - 1);
      for (int r = 0; r < kFieldCells; ++r) {
        for (int c = 0; c < kFieldCells; ++c) {
          model->hfield_data[r * kFieldCells + c] =
              static_cast<float>(elevation(c * cell - kFieldHalfM, r * cell - kFieldHalfM) / kFieldTopM);
        }
      }
    }
    data.reset(mj_makeData(model.get()));
  }

  /// Places the ball's centre and computes the contacts.
  int contacts_at(double x, double y, double z) {
    data->qpos[0] = x;
    data->qpos[1] = y;
    data->qpos[2] = z;
    mj_forward(model.get(), data.get());
    return data->ncon;
  }

  /// Drops the ball at (x, y) onto the surface at height `surface_z` and
  /// returns how far it has sunk after 2 s, m.
  double sag_m(double x, double y, double surface_z) {
    contacts_at(x, y, surface_z + kBallRadiusM + 0.002);
    for (int k = 0; k < 1000; ++k) mj_step(model.get(), data.get());
    for (int k = 0; k < mjNWARNING; ++k) EXPECT_EQ(data->warning[k].number, 0) << "MuJoCo warning " << k;
    return surface_z + kBallRadiusM - data->qpos[2];
  }
};

Point3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Point3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

TEST(ClosestPointOnTriangle, FindsTheFaceTheEdgeAndTheVertex) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const ClosestPoint face = closest_point_on_triangle({0.2, 0.3, 0.5}, a, b, c);
  EXPECT_EQ(face.feature, TriangleFeature::Face);
  EXPECT_LT(norm(sub(face.point, {0.2, 0.3, 0.0})), 1e-12);
  const ClosestPoint edge = closest_point_on_triangle({0.5, -0.4, 0.1}, a, b, c);
  EXPECT_EQ(edge.feature, TriangleFeature::Edge);
  EXPECT_LT(norm(sub(edge.point, {0.5, 0.0, 0.0})), 1e-12);
  const ClosestPoint hypotenuse = closest_point_on_triangle({1.0, 1.0, 0.0}, a, b, c);
  EXPECT_EQ(hypotenuse.feature, TriangleFeature::Edge);
  EXPECT_LT(norm(sub(hypotenuse.point, {0.5, 0.5, 0.0})), 1e-12);
  const ClosestPoint vertex = closest_point_on_triangle({-1.0, -2.0, 3.0}, a, b, c);
  EXPECT_EQ(vertex.feature, TriangleFeature::Vertex);
  EXPECT_LT(norm(sub(vertex.point, a)), 1e-12);
}

TEST(HeightfieldContacts, OnAFlatFieldTheBallTouchesAtOnePointWhereverItLies) {
  Scene patch(true, true);
  // Inside a triangle, on a cell's diagonal, on a cell's edge, on a vertex.
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0.013, 0.031}, {0.02, 0.02}, {0.0, 0.02}, {0.0, 0.0}}) {
    SCOPED_TRACE(std::to_string(x) + ", " + std::to_string(y));
    ASSERT_EQ(patch.contacts_at(x, y, kBallRadiusM - 0.004), 1);
    const mjContact& c = patch.data->contact[0];
    EXPECT_NEAR(c.dist, -0.004, 1e-12);
    EXPECT_NEAR(c.frame[2], 1.0, 1e-12);
    EXPECT_NEAR(c.pos[0], x, 1e-12);
    EXPECT_NEAR(c.pos[1], y, 1e-12);
    EXPECT_NEAR(c.pos[2], -0.002, 1e-12);  // midway through the overlap, as MuJoCo's plane
  }
  // MuJoCo's prisms: one contact for each prism under the flattened ball.
  Scene prisms(true, false);
  EXPECT_GT(prisms.contacts_at(0.0, 0.0, kBallRadiusM - 0.004), 3);
  EXPECT_EQ(patch.contacts_at(0.0, 0.0, kBallRadiusM + 0.001), 0);
}

TEST(HeightfieldContacts, TheSoftBallSagsAsMuchOnTheFieldAsOnThePlane) {
  const double plane = Scene(false, false).sag_m(0.0, 0.0, 0.0);
  EXPECT_NEAR(plane, 0.0035, 0.0003);  // BallParams: about 3.5 mm under its own weight
  EXPECT_NEAR(Scene(true, true).sag_m(0.013, 0.031, 0.0), plane, 0.01 * plane);
  EXPECT_NEAR(Scene(true, true).sag_m(0.0, 0.0, 0.0), plane, 0.01 * plane);
  // Why the default changed: MuJoCo's contacts per prism act in parallel.
  EXPECT_LT(Scene(true, false).sag_m(0.013, 0.031, 0.0), 0.6 * plane);
}

TEST(HeightfieldContacts, ABallInAFoldTouchesBothFlanks) {
  // A V-shaped trough along y, flanks rising 4 cm per metre.
  constexpr double kSlope = 0.04;
  Scene fold(true, true, [](double x, double) { return 0.05 + kSlope * std::abs(x); });
  const double centre_z = 0.05 + (kBallRadiusM - 0.003) * std::sqrt(1.0 + kSlope * kSlope);
  ASSERT_EQ(fold.contacts_at(0.0, 0.013, centre_z), 2);
  const mjContact* c = fold.data->contact;
  // (Elevations are stored as floats: 1e-6.)
  EXPECT_NEAR(c[0].dist, -0.003, 1e-6);
  EXPECT_NEAR(c[1].dist, -0.003, 1e-6);
  EXPECT_NEAR(c[0].frame[0], -c[1].frame[0], 1e-6);  // mirror-image normals
  EXPECT_NEAR(std::abs(c[0].frame[0]), std::sin(std::atan(kSlope)), 1e-6);
}

/// The field's triangles as MuJoCo makes them (two per cell, split along
/// the diagonal from (row, col) to (row + 1, col + 1)).
std::vector<std::array<Point3, 3>> field_triangles(const mjModel* m) {
  const double cell = 2.0 * kFieldHalfM / (kFieldCells - 1);
  const auto vertex = [&](int r, int c) {
    return Point3{c * cell - kFieldHalfM, r * cell - kFieldHalfM, m->hfield_data[r * kFieldCells + c] * kFieldTopM};
  };
  std::vector<std::array<Point3, 3>> out;
  for (int r = 0; r + 1 < kFieldCells; ++r) {
    for (int c = 0; c + 1 < kFieldCells; ++c) {
      out.push_back({vertex(r + 1, c), vertex(r, c), vertex(r + 1, c + 1)});
      out.push_back({vertex(r, c), vertex(r + 1, c + 1), vertex(r, c + 1)});
    }
  }
  return out;
}

/// Whether the surface point of every contact is a local minimum of the
/// distance to the sphere's centre: no triangle that contains the point
/// is nearer to the centre than the contact's own distance.
void expect_local_minima(const mjModel* m, const mjData* d, const Point3& centre) {
  const auto triangles = field_triangles(m);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const Point3 surface = {c.pos[0] - 0.5 * c.dist * c.frame[0], c.pos[1] - 0.5 * c.dist * c.frame[1],
                            c.pos[2] - 0.5 * c.dist * c.frame[2]};
    const double own = norm(sub(centre, surface));
    for (const auto& t : triangles) {
      if (norm(sub(closest_point_on_triangle(surface, t[0], t[1], t[2]).point, surface)) > 1e-7) continue;
      EXPECT_GE(norm(sub(centre, closest_point_on_triangle(centre, t[0], t[1], t[2]).point)), own - 1e-7)
          << "contact " << i << " is not a local minimum";
    }
  }
}

/// Whether no patch is missed (the cells searched are only those the sphere
/// can reach): the deepest point of the whole field is a contact, and so is
/// every touching triangle's face point nearest the centre (a face's
/// nearest interior point is always a local minimum). Brute force over
/// every triangle of the field.
void expect_every_patch(const mjModel* m, const mjData* d, const Point3& centre) {
  const auto has_contact_at = [&](const Point3& q) {
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      const Point3 surface = {c.pos[0] - 0.5 * c.dist * c.frame[0], c.pos[1] - 0.5 * c.dist * c.frame[1],
                              c.pos[2] - 0.5 * c.dist * c.frame[2]};
      if (norm(sub(surface, q)) < 1e-7) return true;
    }
    return false;
  };
  double deepest = kBallRadiusM;
  Point3 deepest_point{};
  for (const auto& t : field_triangles(m)) {
    const ClosestPoint p = closest_point_on_triangle(centre, t[0], t[1], t[2]);
    const double dist = norm(sub(centre, p.point));
    if (dist < deepest) {
      deepest = dist;
      deepest_point = p.point;
    }
    if (p.feature == TriangleFeature::Face && dist < kBallRadiusM) {
      EXPECT_TRUE(has_contact_at(p.point)) << "a face the ball touches has no contact";
    }
  }
  ASSERT_LT(deepest, kBallRadiusM);
  EXPECT_TRUE(has_contact_at(deepest_point)) << "the deepest point of the field is not a contact";
}

TEST(HeightfieldContacts, ABallAgainstASteepRidgeTouchesItsEdgeFarToTheSide) {
  // A ridge 10 cm high rising over one cell (x from 0.20 to 0.25 m). The
  // ball hangs 1 cm above the floor and leans on the ridge's top edge,
  // about 21 cm to the side of its centre: the cells searched must reach
  // that far.
  constexpr double kRidgeM = 0.1;
  Scene ridge(true, true, [](double x, double) { return kRidgeM * std::clamp((x - 0.2) / 0.05, 0.0, 1.0); });
  const double z = kBallRadiusM + 0.01;
  double x = 0.0;
  while (ridge.contacts_at(x, 0.013, z) == 0) x += 0.0005;
  x += 0.002;
  ASSERT_EQ(ridge.contacts_at(x, 0.013, z), 1);
  // The nearest point is on the edge (x = 0.25 m, z = 0.1 m): the normal
  // points from it to the centre, tilted about 45 degrees away from the ridge.
  const mjContact& c = ridge.data->contact[0];
  const Point3 from_edge = {x - 0.25, 0.0, z - kRidgeM};
  const double dist = norm(from_edge);
  EXPECT_NEAR(c.frame[0], from_edge[0] / dist, 1e-9);
  EXPECT_NEAR(c.frame[2], from_edge[2] / dist, 1e-9);
  EXPECT_NEAR(c.dist, dist - kBallRadiusM, 1e-9);
  EXPECT_GT(c.pos[0] - x, 0.2);
  expect_local_minima(ridge.model.get(), ridge.data.get(), {x, 0.013, z});
  expect_every_patch(ridge.model.get(), ridge.data.get(), {x, 0.013, z});
}

TEST(HeightfieldContacts, OnBumpsTheDeepestContactIsMuJoCosDeepestWithFewerContacts) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> phase(0.0, 6.283185307179586);
  const double px = phase(rng), py = phase(rng);
  auto bumps = [&](double x, double y) { return 0.05 + 0.012 * std::sin(6.0 * x + px) * std::cos(5.0 * y + py); };
  Scene patch(true, true, bumps), prisms(true, false, bumps);
  std::uniform_real_distribution<double> where(-0.3, 0.3);
  int patch_total = 0, prism_total = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double x = where(rng), y = where(rng);
    // Lower the ball until MuJoCo's prisms report a 3 mm overlap.
    double z = 0.5, deepest_prism = 0.0;
    int n_prism = 0;
    while (deepest_prism > -0.003) {
      z -= 0.0005;
      n_prism = prisms.contacts_at(x, y, z);
      for (int i = 0; i < n_prism; ++i) deepest_prism = std::min(deepest_prism, prisms.data->contact[i].dist);
    }
    const int n_patch = patch.contacts_at(x, y, z);
    ASSERT_GE(n_patch, 1);
    expect_local_minima(patch.model.get(), patch.data.get(), {x, y, z});
    expect_every_patch(patch.model.get(), patch.data.get(), {x, y, z});
    double deepest_patch = 0.0;
    for (int i = 0; i < n_patch; ++i) {
      deepest_patch = std::min(deepest_patch, patch.data->contact[i].dist);
      EXPECT_GT(patch.data->contact[i].frame[2], 0.8);  // normals point out of the ground
    }
    EXPECT_NEAR(deepest_patch, deepest_prism, 2e-4);  // MPR's own tolerance on prism walls
    EXPECT_LE(n_patch, n_prism);
    patch_total += n_patch;
    prism_total += n_prism;
  }
  EXPECT_LT(patch_total * 2, prism_total);
}

}  // namespace
}  // namespace scarab::sim
