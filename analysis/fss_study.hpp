#pragma once
// The finite-size-scaling study of a sweep (`thicken fss`, model.md §8) on the collapse of fss.hpp:
// the sweep's points as one curve per system size, rate_c and nu from the collapse of R, the
// exponent ratios of P, S and S_max at them, the errors of all from one parametric bootstrap, the
// exponents, and how rate_c and nu move with a narrower window and without the smallest size.
#include <optional>
#include <string>
#include <vector>

#include "analysis/fss.hpp"

namespace thicken::analysis {

// One column A (with its errors dA) of a sweep's points against the rate, every vector one value
// per point: a curve per system size (box edge L) of the points whose status is "ok" and whose
// values are finite, the repeats of a rate (seeds) combined into one point, and sizes with fewer
// than 3 rates left out.
std::vector<FssCurve> size_curves(const std::vector<double>& rate, const std::vector<double>& L,
                                  const std::vector<double>& A, const std::vector<double>& dA,
                                  const std::vector<std::string>& status);

// "" when at least two sizes' R takes values on both sides of 1/2; else why there is no rate_c.
std::string crossing_refusal(const std::vector<FssCurve>& R);

// An exponent ratio: y = L^(-a) A collapses at R's rate_c and nu.
struct FssRatio {
  std::string column;  // its column of the sweep table without k: "P_", "S_", "S_max_"
  std::string name;    // "beta/nu", "gamma/nu", "1/(sigma nu)"
  double sign = 1;     // the ratio is sign * a
  std::vector<FssCurve> data;
  FssResult fit;  // a, with its bootstrap error
};

// P, S and S_max in that order (the study's exponents depend on it), without data.
std::vector<FssRatio> fss_ratios();

struct FssStudy {
  struct Exponent {
    double value = 0, error = 0;
  };
  FssResult R;  // rate_c and nu, with their bootstrap errors
  std::vector<FssRatio> ratios;
  Exponent nu, beta, gamma, sigma;  // errors combine nu's and the ratio's
  // R refitted in a narrower window (the outermost rate on each side dropped; 5 rates or more) and
  // without the smallest size (3 sizes or more).
  std::optional<FssResult> narrower, without_smallest;
  double narrower_min = 0, narrower_max = 0;
  // Not empty: no result. The column (without k) and why.
  std::string refused_column, refusal;
};

// R: size_curves of R (crossing_refusal ""); ratios: fss_ratios() with their data; bootstrap: the
// refits for the errors.
FssStudy study_fss(const std::vector<FssCurve>& R, std::vector<FssRatio> ratios, int bootstrap);

}  // namespace thicken::analysis
