#pragma once
// Initial packings of monodisperse unit-diameter spheres in a periodic cube, without overlaps
// (model.md section 7 item 2, method (a)+(c): random positions, inflated diameters, FIRE relaxation).
#include <cstdint>
#include <vector>

namespace thicken {

// The densest random packing the generator reaches (monodisperse random close packing).
inline constexpr double kRandomClosePacking = 0.64;

struct Packing {
  std::vector<double> x, y, z;  // centres, wrapped into [0, L)
  double L = 0.0;               // cubic box edge
};

struct PackingOptions {
  double min_distance_tolerance = 1e-3;  // accept min centre distance >= 1 - tolerance (in d)
  double inflate = 0.01;                 // relax with diameters 1 + inflate, so that gaps remain
  int max_iterations = 200000;           // FIRE iterations before giving up (InputError)
  int threads = 0;                       // OpenMP threads at most (0 = omp_get_max_threads()); one per 16384 particles
};

// What the relaxation did; for logs and benchmarks.
struct PackingReport {
  std::int64_t iterations = 0;   // FIRE iterations (force evaluations - 1)
  std::int64_t list_builds = 0;  // neighbour-list rebuilds (each re-sorts into cell order)
  double final_inflate = 0.0;    // inflation in use at convergence (shrinks when it stalls)
  double min_distance = 0.0;     // min_pair_distance of the result, cutoff 1 + inflate
};

// Random packing of N unit-diameter spheres in a periodic cube of edge L (phi = N pi/6 / L^3),
// min centre distance >= 1 - tolerance. Deterministic for a given seed, whatever the thread count.
// Particle i of the result is the i-th random draw (Philox keyed by the seed, counter i), moved.
// Throws InputError for N < 1, phi > 0.64 (random close packing), a box smaller than 2 (1 + inflate)
// or bad options, and when the relaxation does not converge (naming phi and a lower one to try).
Packing make_packing(std::int64_t N, double L, std::uint64_t seed, const PackingOptions& = {});
Packing make_packing(std::int64_t N, double L, std::uint64_t seed, const PackingOptions& opts, PackingReport& report);

// Box edge giving volume fraction phi for N unit spheres: L = (N pi / (6 phi))^(1/3).
double packing_box_length(std::int64_t N, double phi);

// Smallest periodic (minimum-image) centre distance, exact when it is below `cutoff` (cell list,
// O(N)); returns `cutoff` when no pair is closer. For checking packings and imported configurations.
double min_pair_distance(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                         double L, double cutoff = 1.0, int threads = 0);

}  // namespace thicken
