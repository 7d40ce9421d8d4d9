#pragma once
// The normal contact dashpot (contact.damping_ratio; docs/science.md, "The contact dashpot"): a
// resistance c_dash on the normal relative velocity while two spheres overlap, 0 apart. Its noise
// rides on the squeeze mode's pair noise, so FDT holds for it too.
namespace thicken {

// Branch-free, so that the pair loop stays vectorised: c_dash in contact, else 0.
inline __attribute__((always_inline)) double dashpot_in_contact(double overlap, double c_dash) {
  return overlap > 0 ? c_dash : 0.0;
}

}  // namespace thicken
