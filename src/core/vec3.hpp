#pragma once
// Vectors of three doubles (positions, m; directions; axes) and the few
// operations the model builder, the robot file's checks and the terrain's
// contacts need, defined once.
#include <array>
#include <cmath>

namespace scarab {

using Vec3d = std::array<double, 3>;

inline Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3d scale(const Vec3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
/// a + s v.
inline Vec3d add_scaled(const Vec3d& a, const Vec3d& v, double s) {
  return {a[0] + s * v[0], a[1] + s * v[1], a[2] + s * v[2]};
}
inline double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }
inline Vec3d unit(const Vec3d& a) { return scale(a, 1.0 / norm(a)); }

}  // namespace scarab
