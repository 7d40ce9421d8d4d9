#include "io/dt_choice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "engine/errors.hpp"

namespace thicken::io {

namespace {

// The numbers of a record and of a rung, by attribute name: one table for writing and reading.
constexpr std::pair<const char*, double DtChoice::*> kChoiceReals[] = {
    {"dt", &DtChoice::dt},
    {"factor", &DtChoice::factor},
    {"dt_auto", &DtChoice::dt_auto},
    {"dt_stable", &DtChoice::dt_stable},
    {"fraction", &DtChoice::fraction},
    {"window", &DtChoice::window},
    {"eta_r", &DtChoice::eta_r},
    {"contacts", &DtChoice::contacts},
    {"eta_r_expected_error", &DtChoice::eta_r_expected_error},
    {"contacts_expected_error", &DtChoice::contacts_expected_error},
    {"eta_r_tolerance", &DtChoice::eta_r_tolerance},
    {"contacts_tolerance", &DtChoice::contacts_tolerance},
    {"wall_s", &DtChoice::wall_s}};
constexpr std::pair<const char*, double DtCandidate::*> kRungReals[] = {
    {"factor", &DtCandidate::factor},
    {"dt", &DtCandidate::dt},
    {"eta_r_bias", &DtCandidate::eta_r_bias},
    {"eta_r_bias_error", &DtCandidate::eta_r_bias_error},
    {"contacts_bias", &DtCandidate::contacts_bias},
    {"contacts_bias_error", &DtCandidate::contacts_bias_error}};

// Every attribute a record has, or InputError naming the one missing.
void require(const h5::Group& g, const char* name) {
  if (!g.has_attr(name))
    throw InputError(fmt::format("{}: {}: attribute {} is missing (not a dt choice of this thicken version)",
                                 g.file_name(), g.path(), name));
}

template <class T, std::size_t N>
void write_reals(h5::Group& g, const T& x, const std::pair<const char*, double T::*> (&table)[N]) {
  for (const auto& [name, member] : table) g.set_attr(name, x.*member);
}

template <class T, std::size_t N>
void read_reals(const h5::Group& g, T& x, const std::pair<const char*, double T::*> (&table)[N]) {
  for (const auto& [name, member] : table) {
    require(g, name);
    x.*member = g.attr_double(name);
  }
}

}  // namespace

void write_dt_choice(h5::Group g, const DtChoice& c) {
  write_reals(g, c, kChoiceReals);
  g.set_attr("segments", c.segments);
  g.set_attr("particle_steps", c.particle_steps);
  g.set_attr("status", c.status);
  for (const DtCandidate& d : c.candidates) {
    h5::Group x = g.group(fmt::format("x{:.3g}", d.factor));
    write_reals(x, d, kRungReals);
    x.set_attr("accepted", static_cast<std::int64_t>(d.accepted));
    x.set_attr("verdict", d.verdict);
  }
}

DtChoice read_dt_choice(const h5::Group& g) {
  DtChoice c;
  read_reals(g, c, kChoiceReals);
  for (const char* name : {"segments", "particle_steps", "status"}) require(g, name);
  c.segments = g.attr_int64("segments");
  c.particle_steps = g.attr_int64("particle_steps");
  c.status = g.attr_string("status");
  if (!(c.dt > 0) || !std::isfinite(c.dt))
    throw InputError(
        fmt::format("{}: {}: attribute dt = {} is not a finite number > 0", g.file_name(), g.path(), c.dt));
  for (const std::string& name : g.children()) {
    const h5::Group x = g.open_group(name);
    DtCandidate d;
    read_reals(x, d, kRungReals);
    for (const char* attr : {"accepted", "verdict"}) require(x, attr);
    d.accepted = x.attr_int64("accepted") != 0;
    d.verdict = x.attr_string("verdict");
    c.candidates.push_back(std::move(d));
  }
  std::sort(c.candidates.begin(), c.candidates.end(),
            [](const DtCandidate& a, const DtCandidate& b) { return a.factor > b.factor; });
  return c;
}

}  // namespace thicken::io
