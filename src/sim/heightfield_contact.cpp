#include "sim/heightfield_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

#include "core/vec3.hpp"

namespace scarab::sim {
namespace {

/// Two closest points closer than this are the same point of the surface
/// (shared edges and vertices), m: far below the 5 cm cells, far above the
/// rounding of coordinates of a few metres.
constexpr double kSamePointM = 1e-9;
/// A triangle is nearer than another only by more than this, m.
constexpr double kNearerByM = 1e-12;


using Triangle = std::array<Point3, 3>;

/// One triangle the sphere reaches: its closest point, the contact normal
/// (from the surface towards the sphere's centre) and the signed distance of
/// the sphere's surface (negative: penetration), m.
struct Candidate {
  Triangle triangle;
  ClosestPoint closest;
  Point3 normal;
  double depth_m;
};

/// The heightfield as MuJoCo triangulates it (engine_collision_convex.c,
/// mjc_ConvexHField): vertex (row, col) at x = col dx - sx, y = row dy - sy,
/// z = elevation * top; cell (row, col) split along its diagonal from
/// (row, col) to (row + 1, col + 1).
struct Field {
  const mjtNum* size;  // x and y half-extents, top elevation, base depth
  int nrow;
  int ncol;
  const float* data;
  double dx;
  double dy;

  Field(const mjModel* m, int geom) {
    const int id = m->geom_dataid[geom];
    size = m->hfield_size + 4 * id;
    nrow = m->hfield_nrow[id];
    ncol = m->hfield_ncol[id];
    data = m->hfield_data + m->hfield_adr[id];
    dx = 2.0 * size[0] / (ncol - 1);
    dy = 2.0 * size[1] / (nrow - 1);
  }
  Point3 vertex(int row, int col) const {
    return {dx * col - size[0], dy * row - size[1], data[row * ncol + col] * size[2]};
  }
  Triangle triangle(int row, int col, int half) const {
    if (half == 0) return {vertex(row + 1, col), vertex(row, col), vertex(row + 1, col + 1)};
    return {vertex(row, col), vertex(row + 1, col + 1), vertex(row, col + 1)};
  }
};

/// False when the triangle's bounding box lies farther than `reach` from p.
bool box_within_reach(const Triangle& t, const Point3& p, double reach) {
  double gap2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({t[0][k], t[1][k], t[2][k]});
    const double hi = std::max({t[0][k], t[1][k], t[2][k]});
    const double gap = std::max({0.0, lo - p[k], p[k] - hi});
    gap2 += gap * gap;
  }
  return gap2 <= reach * reach;
}

/// The triangle's unit normal, pointing up (out of the ground).
Point3 upward_normal(const Triangle& t) {
  Point3 n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
  const double len = std::sqrt(dot(n, n));
  for (double& x : n) x /= len;
  if (n[2] < 0.0) {
    for (double& x : n) x = -x;
  }
  return n;
}

/// The sphere (centre p, radius r) against one triangle. The face's normal
/// is needed only when the centre is under the face or on the triangle.
Candidate touch(const Triangle& t, const Point3& p, double radius) {
  Candidate c{t, closest_point_on_triangle(p, t[0], t[1], t[2]), {}, 0.0};
  const Point3 offset = sub(p, c.closest.point);
  const double dist = std::sqrt(dot(offset, offset));
  if (c.closest.feature == TriangleFeature::Face) {
    const Point3 face = upward_normal(t);
    const double above = dot(sub(p, t[0]), face);
    if (above < 0.0) {
      // The centre is under the face: push out along the face's normal.
      c.normal = face;
      c.depth_m = above - radius;
      return c;
    }
  }
  if (dist < kSamePointM) {
    c.normal = upward_normal(t);
    c.depth_m = -radius;
  } else {
    for (int k = 0; k < 3; ++k) c.normal[k] = offset[k] / dist;
    c.depth_m = dist - radius;
  }
  return c;
}

bool lies_on(const Point3& q, const Triangle& t) {
  const Point3 gap = sub(q, closest_point_on_triangle(q, t[0], t[1], t[2]).point);
  return dot(gap, gap) < kSamePointM * kSamePointM;
}

/// Whether candidate i's closest point is a local minimum of the distance
/// over the surface: a point on a triangle's edge or vertex that a nearer
/// triangle also contains is not. `candidates` is sorted deepest first.
bool is_local_minimum(const std::vector<Candidate>& candidates, std::size_t i) {
  const Candidate& c = candidates[i];
  if (c.closest.feature == TriangleFeature::Face) return true;
  for (std::size_t j = 0; j < i; ++j) {
    if (candidates[j].depth_m < c.depth_m - kNearerByM && lies_on(c.closest.point, candidates[j].triangle)) {
      return false;
    }
  }
  return true;
}

/// Keeps the candidates that are local minima, one of equal points.
/// `candidates` is sorted deepest first; every candidate is judged against
/// all the deeper ones, kept or not, before any is moved.
void keep_local_minima(std::vector<Candidate>& candidates) {
  thread_local std::vector<char> minimum;
  minimum.assign(candidates.size(), 0);
  for (std::size_t i = 0; i < candidates.size(); ++i) minimum[i] = is_local_minimum(candidates, i);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    bool keep = minimum[i] != 0;
    for (std::size_t j = 0; j < kept && keep; ++j) {
      const Point3 gap = sub(candidates[j].closest.point, candidates[i].closest.point);
      if (dot(gap, gap) < kSamePointM * kSamePointM) keep = false;
    }
    if (keep) candidates[kept++] = candidates[i];
  }
  candidates.resize(kept);
}

/// Cells [row_lo, row_hi) x [col_lo, col_hi) of the field.
struct CellRange {
  int row_lo, row_hi, col_lo, col_hi;
};

/// The cells under a horizontal disc of radius r around p.
CellRange cells_under_disc(const Field& field, const Point3& p, double r) {
  const mjtNum* size = field.size;
  return {std::max(0, static_cast<int>(std::floor((p[1] - r + size[1]) / field.dy))),
          std::min(field.nrow - 1, static_cast<int>(std::ceil((p[1] + r + size[1]) / field.dy))),
          std::max(0, static_cast<int>(std::floor((p[0] - r + size[0]) / field.dx))),
          std::min(field.ncol - 1, static_cast<int>(std::ceil((p[0] + r + size[0]) / field.dx)))};
}

/// The cells that can hold a triangle within `reach` of p. Under the
/// sphere's horizontal extent, only the surface no higher than the highest
/// vertex there can be reached, so a centre above that vertex reaches only
/// a disc of radius sqrt(reach^2 - (height above it)^2): for the ball
/// sagging a few millimetres into the bumps, the cells of that patch and
/// its neighbours instead of the 12 x 12 under its 0.6 m width. Every
/// triangle that box_within_reach keeps lies in these cells (its box is no
/// higher than the highest vertex), so the contacts are the same, in the
/// same order.
CellRange cells_within_reach(const Field& field, const Point3& p, double reach) {
  const CellRange under = cells_under_disc(field, p, reach);
  float highest = -std::numeric_limits<float>::infinity();
  for (int row = under.row_lo; row <= under.row_hi; ++row) {
    for (int col = under.col_lo; col <= under.col_hi; ++col) {
      highest = std::max(highest, field.data[row * field.ncol + col]);
    }
  }
  const double above = p[2] - highest * field.size[2];
  if (above <= 0.0) return under;
  if (above > reach) return {under.row_lo, under.row_lo, under.col_lo, under.col_lo};
  // kSamePointM of slack: rounding must not drop a triangle the box test keeps.
  const CellRange disc = cells_under_disc(field, p, std::sqrt(reach * reach - above * above) + kSamePointM);
  return {std::max(under.row_lo, disc.row_lo), std::min(under.row_hi, disc.row_hi),
          std::max(under.col_lo, disc.col_lo), std::min(under.col_hi, disc.col_hi)};
}

mjfCollision mujoco_heightfield_sphere = nullptr;

bool uses_patch_contacts(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, kPatchContactsNumeric);
  return id >= 0 && m->numeric_size[id] > 0 && m->numeric_data[m->numeric_adr[id]] == 1.0;
}

int dispatch(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2, mjtNum margin) {
  if (uses_patch_contacts(m)) return heightfield_sphere_patch_contacts(m, d, con, g1, g2, margin);
  return mujoco_heightfield_sphere(m, d, con, g1, g2, margin);
}

}  // namespace

ClosestPoint closest_point_on_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c) {
  const Point3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleFeature::Vertex};
  const Point3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleFeature::Vertex};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {add_scaled(a, ab, d1 / (d1 - d3)), TriangleFeature::Edge};
  const Point3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleFeature::Vertex};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {add_scaled(a, ac, d2 / (d2 - d6)), TriangleFeature::Edge};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return {add_scaled(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))), TriangleFeature::Edge};
  }
  const double denom = 1.0 / (va + vb + vc);
  return {add_scaled(add_scaled(a, ab, vb * denom), ac, vc * denom), TriangleFeature::Face};
}

int heightfield_sphere_patch_contacts(const mjModel* m, const mjData* d, mjContact* con, int field_geom,
                                      int sphere_geom, mjtNum margin) {
  const Field field(m, field_geom);
  const mjtNum* field_pos = d->geom_xpos + 3 * field_geom;
  const mjtNum* field_mat = d->geom_xmat + 9 * field_geom;
  const double radius = m->geom_size[3 * sphere_geom];
  const double reach = radius + margin;

  // The sphere's centre in the field's frame.
  mjtNum world_offset[3], local[3];
  mju_sub3(world_offset, d->geom_xpos + 3 * sphere_geom, field_pos);
  mju_rotVecMatT(local, world_offset, field_mat);
  const Point3 p = {local[0], local[1], local[2]};
  const mjtNum* size = field.size;
  if (p[0] - reach > size[0] || p[0] + reach < -size[0] || p[1] - reach > size[1] || p[1] + reach < -size[1] ||
      p[2] - reach > size[2] || p[2] + reach < -size[3]) {
    return 0;
  }

  const CellRange cells = cells_within_reach(field, p, reach);
  thread_local std::vector<Candidate> candidates;
  candidates.clear();
  for (int row = cells.row_lo; row < cells.row_hi; ++row) {
    for (int col = cells.col_lo; col < cells.col_hi; ++col) {
      for (int half = 0; half < 2; ++half) {
        const Triangle t = field.triangle(row, col, half);
        if (!box_within_reach(t, p, reach)) continue;
        const Candidate c = touch(t, p, radius);
        if (c.depth_m < margin) candidates.push_back(c);
      }
    }
  }
  // Deepest first; the scan order breaks ties, so the result is reproducible.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.depth_m < b.depth_m; });
  keep_local_minima(candidates);

  const int count = std::min<int>(static_cast<int>(candidates.size()), mjMAXCONPAIR);
  for (int i = 0; i < count; ++i) {
    const Candidate& c = candidates[static_cast<std::size_t>(i)];
    // MuJoCo's convention: the point midway through the overlap, the normal
    // from geom1 (the field) towards geom2 (the sphere).
    const Point3 mid = add_scaled(c.closest.point, c.normal, 0.5 * c.depth_m);
    const mjtNum mid_local[3] = {mid[0], mid[1], mid[2]};
    const mjtNum normal_local[3] = {c.normal[0], c.normal[1], c.normal[2]};
    con[i].dist = c.depth_m;
    mju_rotVecMat(con[i].pos, mid_local, field_mat);
    mju_addTo3(con[i].pos, field_pos);
    mju_rotVecMat(con[i].frame, normal_local, field_mat);
    mju_zero3(con[i].frame + 3);
  }
  return count;
}

void install_heightfield_contacts() {
  static std::once_flag once;
  std::call_once(once, [] {
    mujoco_heightfield_sphere = mjCOLLISIONFUNC[mjGEOM_HFIELD][mjGEOM_SPHERE];
    mjCOLLISIONFUNC[mjGEOM_HFIELD][mjGEOM_SPHERE] = dispatch;
  });
}

}  // namespace scarab::sim
