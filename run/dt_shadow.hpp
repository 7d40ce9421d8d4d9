#pragma once
// The paired shadow runs of integrator.dt_error (docs/numerics.md "Time step from its error"). The
// run's own dynamics (noise on) at the largest candidate step shears the start state `settle`
// strain, away from the packing, and then on through the window, giving the states the pairs start
// from and the fluctuations the run's errors will have. From its state at the start of each of the
// window's segments, dt_auto and every candidate step run the segment with the noise off; each
// segment gives one paired difference of the means of eta_r and of the contacts per particle over its
// later part. The two runs of a pair leave one state with one force law, so what differs is the
// step, not the noise or the chaos of independent trajectories.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/params.hpp"
#include "engine/simulation.hpp"

namespace thicken::run {

// Per sample or per segment: eta_r and the contacts per particle.
struct Figures {
  std::vector<double> eta_r, contacts;
};

struct ShadowCandidate {
  double dt = 0;
  Figures difference;   // per segment: its means minus dt_auto's
  std::string failure;  // a numerical failure ends the candidate's measurement
};

struct Shadow {
  Figures sheared;  // every sample of the run's own dynamics through the window
  double sample_strain = 0;
  std::vector<ShadowCandidate> candidates;
  std::string failure;  // the sheared run's or dt_auto's own numerical failure
  std::uint64_t particle_steps = 0;
  double wall_s = 0;
};

inline constexpr int kShadowSegments = 10;
inline constexpr int kSegmentSamples = 10;  // samples of a segment
inline constexpr int kSegmentSettle = 2;    // of them, left out: a pair leaves a state of another step

// dts: the candidates, largest first, each above dt_auto. Each run samples every whole number of
// its steps nearest to dt_auto's interval: exactly the same strains for whole multiples of dt_auto,
// within half a step otherwise.
Shadow run_shadow(const Scene& scene, const InitialState& start, double dt_auto, const std::vector<double>& dts,
                  double window, double settle);

}  // namespace thicken::run
