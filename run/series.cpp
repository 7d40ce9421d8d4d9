#include "run/series.hpp"

#include <algorithm>
#include <cmath>

namespace thicken::run {

void Series::add(const io::TimeSample& s) {
  const Stress total = s.stress.total();
  strain.push_back(s.strain);
  time.push_back(s.time);
  eta_r.push_back(s.eta_r);
  sxz.push_back(total[XZ]);
  n1.push_back(total[XX] - total[ZZ]);
  n2.push_back(total[ZZ] - total[YY]);
  overlap.push_back(s.max_overlap);
  contacts.push_back(s.mean_contacts);
  rate.push_back(s.rate);
  count_in_window(by_time_ ? s.time : s.strain, s.eta_r);
}

void Series::resume(io::SeriesRows rows) {
  static_cast<io::SeriesRows&>(*this) = std::move(rows);
  eta_sum_ = 0, eta_count_ = 0;
  for (std::size_t i = 0; i < strain.size(); ++i) count_in_window(by_time_ ? time[i] : strain[i], eta_r[i]);
}

void Series::count_in_window(double s, double eta) {
  if (eta_r_defined_ && s > strain_min_) eta_sum_ += eta, ++eta_count_;
}

std::vector<double> Series::late(const std::vector<double>& v) const {
  const std::vector<double>& at = by_time_ ? time : strain;
  std::vector<double> w;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (at[i] > strain_min_) w.push_back(v[i]);
  return w;
}

double Series::max_overlap() const {
  double m = 0;
  for (double v : overlap) m = std::max(m, v);
  return m;
}

double Series::running_eta_r() const { return eta_count_ ? eta_sum_ / eta_count_ : NAN; }

}  // namespace thicken::run
