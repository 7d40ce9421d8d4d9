#pragma once
// Finite-size-scaling collapse (model.md §8): with x = (rho - rho_c) L^(1/nu) and y = L^(-a) A, the
// curves A(rho; L) of every size fall on one master curve. The quality of a collapse is Houdayer &
// Hartmann's (PRB 70, 014418 (2004)): every point is compared with the master curve estimated from
// the bracketing points of the *other* sizes by a weighted linear fit,
//   Q = (1/N) sum (y - Y)^2 / (dy^2 + dY^2),
// about 1 at a good collapse. (rho_c, nu, a) minimise Q by Nelder-Mead; parameters can be held
// fixed (R: a = 0; then P, S, S_max at the rho_c and nu of R). The errors are the study's
// (fss_study.hpp): the measurements resampled (fss_points.hpp) and refitted from their own start.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace thicken::analysis {

struct FssCurve {
  double L = 0;                    // system size (box edge)
  std::vector<double> rho, A, dA;  // control parameter, observable, its standard error
};

struct FssParams {
  double rho_c = 0, nu = 1, a = 0;  // a: the exponent ratio of y = L^(-a) A
};

struct FssOptions {
  std::array<bool, 3> fit = {true, true, false};  // which of rho_c, nu, a are free
  double rho_min = -1e300, rho_max = 1e300;       // the fitting window (in rho)
};

struct FssResult {
  FssParams p;              // the optimum
  double quality = 0;       // Q at the optimum
  std::int64_t points = 0;  // points that entered Q
  bool converged = false;
};

// Q and the number of points that entered it; Q is +inf when fewer than 3 points overlap.
double collapse_quality(const std::vector<FssCurve>& data, const FssParams& p, double rho_min, double rho_max,
                        std::int64_t* points = nullptr);

// Nelder-Mead from `start` with initial steps `step` over the free parameters.
FssResult fit_collapse(const std::vector<FssCurve>& data, const FssParams& start, const FssParams& step,
                       const FssOptions& o);

// Minimises f over x by Nelder-Mead (a standard simplex: reflection 1, expansion 2, contraction 1/2,
// shrink 1/2) until the simplex's values differ by less than ftol; returns the best point.
std::vector<double> nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                                const std::vector<double>& step, double ftol = 1e-8, int max_iter = 4000,
                                bool* converged = nullptr);

}  // namespace thicken::analysis
