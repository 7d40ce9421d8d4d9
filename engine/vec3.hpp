#pragma once
// Three doubles and the few operations the pair laws need (engine/*_law.hpp, pair_noise.hpp). Each
// is written out component by component in one fixed order: with FMA contraction off
// (CMakeLists.txt) every caller gets the same bits, and once inlined GCC keeps the components in
// registers, so that the vectorised pair loop stays vectorised.
namespace thicken {

struct Vec3 {
  double x, y, z;
};

inline __attribute__((always_inline)) Vec3 operator+(Vec3 u, Vec3 v) { return {u.x + v.x, u.y + v.y, u.z + v.z}; }
inline __attribute__((always_inline)) Vec3 operator-(Vec3 u, Vec3 v) { return {u.x - v.x, u.y - v.y, u.z - v.z}; }
inline __attribute__((always_inline)) Vec3 operator*(double s, Vec3 v) { return {s * v.x, s * v.y, s * v.z}; }
inline __attribute__((always_inline)) double dot(Vec3 u, Vec3 v) { return u.x * v.x + u.y * v.y + u.z * v.z; }
inline __attribute__((always_inline)) Vec3 cross(Vec3 u, Vec3 v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

// v - (v . n) n: the part of v in the plane normal to the unit vector n.
inline __attribute__((always_inline)) Vec3 tangential(Vec3 v, Vec3 n) {
  const double vn = dot(v, n);
  return {v.x - vn * n.x, v.y - vn * n.y, v.z - vn * n.z};
}

// The torque a n x f of a force f on a sphere of radius a at its surface point a n. For a pair force
// at the contact point it is the same on both spheres (j's point is -a n, its force -f).
inline __attribute__((always_inline)) Vec3 surface_torque(double a, Vec3 n, Vec3 f) { return a * cross(n, f); }

}  // namespace thicken
