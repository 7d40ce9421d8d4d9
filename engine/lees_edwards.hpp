#pragma once
// Periodic box with Lees-Edwards sliding images (model.md §4): x flow, z gradient, y vorticity.
// The image above (z + Lz) is shifted by +offset in x and moves with +rate*Lz in x.
#include <cmath>

namespace thicken {

struct Box {
  double L[3] = {1, 1, 1};
  double offset = 0.0;          // LE offset in [0, Lx)
  double rate = 0.0;            // shear rate; the velocity jump across z is rate * Lz
  double inv_L[3] = {1, 1, 1};  // kept by set_lengths: pair loops multiply, never divide

  void set_lengths(double lx, double ly, double lz) {
    L[0] = lx, L[1] = ly, L[2] = lz;
    for (int d = 0; d < 3; ++d) inv_L[d] = 1.0 / L[d];
  }

  double volume() const { return L[0] * L[1] * L[2]; }
  double velocity_jump() const { return rate * L[2]; }

  // Sets the offset for the accumulated strain (rate * t): offset = strain * Lz mod Lx. Computed
  // from the strain rather than accumulated, so it never drifts.
  void set_strain(double strain) {
    offset = std::fmod(strain * L[2], L[0]);
    if (offset < 0) offset += L[0];
  }

  // Minimum image of dr = x_j - x_i under LE (LF-DEM periodizeDiff). Returns s in {-1, 0, +1}: the
  // image of j used is s boxes up in z, and j's velocity there is v_j + s * rate * Lz x_hat.
  int minimum_image(double& dx, double& dy, double& dz) const {
    int a, b;
    return minimum_image(dx, dy, dz, a, b);
  }
  // The same, also giving the image's place in the lattice: the separation returned is to
  // x_j + a Lx x_hat + b Ly y_hat + c (offset x_hat + Lz z_hat), c the value returned. The lattice
  // translations add, which is what lets the analyses' union-find carry image offsets (winding).
  // Requires |dr| < L per axis on entry (wrapped positions).
  int minimum_image(double& dx, double& dy, double& dz, int& a, int& b) const {
    int c = 0;
    if (dz > 0.5 * L[2]) {
      dz -= L[2];
      dx -= offset;
      c = -1;
    } else if (dz < -0.5 * L[2]) {
      dz += L[2];
      dx += offset;
      c = 1;
    }
    const double na = std::nearbyint(dx * inv_L[0]), nb = std::nearbyint(dy * inv_L[1]);
    dx -= L[0] * na;
    dy -= L[1] * nb;
    a = -static_cast<int>(na);
    b = -static_cast<int>(nb);
    return c;
  }

  // The same minimum image written with selects instead of branches, so that pair loops over many
  // pairs vectorise; identical results. Returns s as a double.
  double minimum_image_select(double& dx, double& dy, double& dz) const {
    const bool up = dz > 0.5 * L[2], down = dz < -0.5 * L[2];
    dz = up ? dz - L[2] : down ? dz + L[2] : dz;
    dx = up ? dx - offset : down ? dx + offset : dx;
    dx -= L[0] * std::nearbyint(dx * inv_L[0]);
    dy -= L[1] * std::nearbyint(dy * inv_L[1]);
    return up ? -1.0 : down ? 1.0 : 0.0;
  }

  // wrap() written with selects instead of branches, so that particle loops vectorise; identical
  // results. z_top = std::nextafter(L[2], 0.0), computed once outside the loop.
  void wrap_select(double& x, double& y, double& z, double& vx, double z_top) const {
    const bool up = z >= L[2], down = z < 0;
    const double jump = velocity_jump();
    z = up ? z - L[2] : down ? z + L[2] : z;
    x = up ? x - offset : down ? x + offset : x;
    vx = up ? vx - jump : down ? vx + jump : vx;
    z = down && z >= L[2] ? z_top : z;
    x -= L[0] * floor_select(x / L[0]);
    y -= L[1] * floor_select(y / L[1]);
    x = x >= L[0] ? x - L[0] : x;
    y = y >= L[1] ? y - L[1] : y;
  }
  // std::floor from nearbyint (round to nearest) and a select: the same value for every input, and
  // GCC vectorises it (it does not vectorise floor itself without -fno-trapping-math).
  static double floor_select(double v) {
    const double r = std::nearbyint(v);
    return r > v ? r - 1.0 : r;
  }

  // Wraps a position any number of boxes away into [0, L) by the same rule as wrap() (z first,
  // moving x by the offset per crossing): for snapshots read from files, which need not be wrapped.
  void wrap_position(double& x, double& y, double& z) const {
    const double crossings = std::floor(z / L[2]);
    z -= crossings * L[2];
    x -= crossings * offset;
    if (z < 0) {  // the quotient rounded up to an integer: one crossing fewer
      z += L[2];
      x += offset;
    }
    if (z >= L[2]) z = std::nextafter(L[2], 0.0);  // a tiny negative z rounded up: stay in this image
    x -= L[0] * std::floor(x / L[0]);
    y -= L[1] * std::floor(y / L[1]);
    if (x >= L[0]) x -= L[0];
    if (y >= L[1]) y -= L[1];
  }

  // Wraps a particle into [0, L) (LF-DEM periodize): crossing z shifts x by the offset and v_x by
  // the velocity jump, so the peculiar velocity v - rate z x_hat is unchanged. Returns the z crossing.
  int wrap(double& x, double& y, double& z, double& vx) const {
    int crossed = 0;
    if (z >= L[2]) {
      z -= L[2];
      x -= offset;
      vx -= velocity_jump();
      crossed = 1;
    } else if (z < 0) {
      z += L[2];
      x += offset;
      vx += velocity_jump();
      crossed = -1;
      // z just below 0 can round up to exactly Lz: stay in this image (the shifts are applied).
      if (z >= L[2]) z = std::nextafter(L[2], 0.0);
    }
    x -= L[0] * std::floor(x / L[0]);
    y -= L[1] * std::floor(y / L[1]);
    // floor can return L for tiny negative inputs; keep the half-open interval.
    if (x >= L[0]) x -= L[0];
    if (y >= L[1]) y -= L[1];
    return crossed;
  }
};

}  // namespace thicken
