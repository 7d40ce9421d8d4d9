#include "io/window_figures.hpp"

#include <fmt/format.h>

#include "engine/errors.hpp"

namespace thicken::io {

Figures read_window_figures(const h5::File& f, const analysis::StrainWindow& w) {
  const std::string& name = f.file_name();
  if (!f.exists("timeseries/eta_r") || !f.exists("timeseries/strain"))
    throw InputError(
        fmt::format("{}: /timeseries/eta_r: none: a strain window needs a run's time series (an "
                    "analyze output has one only with --stress-log)",
                    name));
  if (f.exists("summary") && f.open_group("summary").has_attr("averages_over") &&
      f.open_group("summary").attr_string("averages_over").find("time") != std::string::npos)
    throw InputError(fmt::format("{}: a run without shear averages over time: no strain window", name));
  const auto strain = f.read<double>("timeseries/strain"), eta = f.read<double>("timeseries/eta_r");
  if (strain.size() != eta.size())
    throw InputError(fmt::format("{}: /timeseries: strain and eta_r disagree on the number of samples", name));
  const analysis::MeanEstimate e = analysis::estimate_window(strain, eta, w);
  if (e.n == 0)
    throw InputError(fmt::format(
        "{}: the window {:g} < strain <= {:g} keeps no sample: its {} samples have strain "
        "{:g} to {:g}",
        name, w.lo, w.hi, strain.size(), strain.empty() ? 0.0 : strain.front(), strain.empty() ? 0.0 : strain.back()));
  Figures r = {{"eta_r", e.mean},
               {"eta_r_error", e.error},
               {"eta_r_n_eff", e.n_eff},
               {"eta_r_converged", e.converged ? 1.0 : 0.0}};
  if (f.exists("timeseries/mean_contacts")) {
    const auto c = f.read<double>("timeseries/mean_contacts");
    if (c.size() != strain.size())
      throw InputError(
          fmt::format("{}: /timeseries: strain and mean_contacts disagree on the number of samples", name));
    const analysis::MeanEstimate m = analysis::estimate_window(strain, c, w);
    r.insert(r.end(), {{"mean_contacts", m.mean}, {"mean_contacts_error", m.error}});
  }
  return r;
}

}  // namespace thicken::io
