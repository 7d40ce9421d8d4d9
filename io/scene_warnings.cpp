// Scenes that run but leave the paper's model, or average nothing: said once at start and kept
// with the output.
#include "io/scene.hpp"

#include <fmt/format.h>

#include <utility>

namespace thicken::io {

std::vector<std::string> scene_warnings(const Scene& s) {
  std::vector<std::string> w;
  const bool lubricated = s.lubrication.enabled && s.drag.eta0 > 0;
  // Lubrication and friction then remove energy that no noise puts back: the suspension cools
  // (T_kin about 0.1 kT) and stays thickened at every rate (docs/validation.md).
  if (lubricated && s.thermal.kT > 0 && !s.thermal.lubrication_noise)
    w.push_back(
        "thermal.lubrication_noise = false with lubrication and kT > 0 breaks fluctuation-dissipation (FDT): "
        "the lubrication modes are damped without their noise");
  // The contact dashpot's noise is drawn with the lubrication's pair noise (engine/contact_law.hpp).
  if (s.contact.enabled && s.contact.damping_ratio > 0 && s.thermal.kT > 0 &&
      !(lubricated && s.thermal.lubrication_noise))
    w.push_back(
        "contact.damping_ratio > 0 with kT > 0 but without lubrication and its noise breaks fluctuation-dissipation "
        "(FDT): the dashpot's noise is drawn with the lubrication's pair noise");
  if (s.run.strain <= s.run.strain_min)
    w.push_back(
        fmt::format("run.strain = {:g} <= run.strain_min = {:g}: no sample will be averaged (raise run.strain "
                    "or lower run.strain_min)",
                    s.run.strain, s.run.strain_min));
  const ValidationParams& v = s.validation;
  const std::pair<bool, const char*> artefacts[] = {
      {v.lammps_rotation, "validation.lammps_rotation"},
      {v.boundary_noise, "validation.boundary_noise"},
      {v.one_body_stresslet, "validation.one_body_stresslet"},
      {v.unsymmetrised_xz, "validation.unsymmetrised_xz"},
      {v.gap_clamp, "validation.gap_clamp"},
      {v.contact_point_flow, "validation.contact_point_flow"},
      {v.friction_cap_with_dashpot, "validation.friction_cap_with_dashpot"}};
  for (const auto& [on, key] : artefacts)
    if (on)
      w.push_back(std::string(key) + " = true reproduces a LAMMPS artefact for validation, not model.md's physics");
  return w;
}

}  // namespace thicken::io
