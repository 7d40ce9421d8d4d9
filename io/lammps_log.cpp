#include "io/lammps_log.hpp"

#include <fmt/format.h>

#include "engine/errors.hpp"
#include "io/line_reader.hpp"

namespace thicken::io {

namespace {

constexpr const char* kHeader = "Step Time v_sxz";

bool is_header(const std::vector<std::string_view>& tok) {
  return tok.size() == 3 && tok[0] == "Step" && tok[1] == "Time" && tok[2] == "v_sxz";
}

}  // namespace

StressLog read_stress_log(const std::string& path) {
  LineReader in(path);
  StressLog log;
  std::string line;
  std::vector<std::string_view> tok;
  enum { before, inside, after } at = before;
  while (in.next(line)) {
    split_ws(line, tok);
    if (is_header(tok)) {
      if (at != before) in.fail(fmt::format("a second thermo block '{}': one run per log", kHeader));
      at = inside;
      continue;
    }
    if (at != inside) continue;
    if (line.starts_with("Loop time")) {
      at = after;
      continue;
    }
    if (line.starts_with("WARNING")) continue;
    if (tok.size() != 3)
      in.fail(fmt::format("expected a row '<step> <time> <sxz>' of the thermo block '{}', got '{}'", kHeader, line));
    log.step.push_back(in.to_int(tok[0], "Step"));
    log.time.push_back(in.to_double(tok[1], "Time"));
    log.sxz.push_back(in.to_double(tok[2], "v_sxz"));
  }
  if (at == before)
    throw InputError(
        fmt::format("{}: no thermo block '{}' (a LAMMPS log of `thermo_style custom step time v_sxz`, as "
                    "validation/flow_curve/peer-flow.lmp writes)",
                    path, kHeader));
  if (log.step.empty()) throw InputError(fmt::format("{}: the thermo block '{}' has no rows", path, kHeader));
  if (at == inside)
    throw InputError(
        fmt::format("{}: the thermo block '{}' ends without LAMMPS' 'Loop time' line: the run did not "
                    "finish (killed, or still running)",
                    path, kHeader));
  return log;
}

}  // namespace thicken::io
