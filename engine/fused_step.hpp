#pragma once
// The Verlet step's integrator run as the force pass's prologue (PassPrologue): one parallel region
// per step instead of two, and each thread advances exactly the chunks it then computes forces for,
// so the positions, velocities and forces it touches stay in its own core's cache. The pass goes on
// unless the pair list must be rebuilt first or a velocity stopped being finite; then the caller
// rebuilds (or throws) and runs the pass on its own.
#include <cmath>
#include <cstdint>

#include "engine/integrator.hpp"
#include "engine/pair_forces.hpp"
#include "engine/pair_list.hpp"

namespace thicken {

class AdvanceThenPass final : public PassPrologue {
 public:
  struct Advance {  // VerletIntegrator::advance_chunks' arguments
    std::uint64_t step;
    bool first, kinetic;
  };
  struct Rebuild {  // PairListBuilder::needs_rebuild's arguments besides the displacement
    double strain_since_build, r_list, skin;
  };

  AdvanceThenPass(VerletIntegrator& integrator, Particles& p, const Box& box, Advance a, Rebuild r)
      : integrator_(integrator), p_(p), box_(box), a_(a), r_(r) {}

  void run(int t, std::int64_t c_begin, std::int64_t c_end) override {
    integrator_.advance_chunks(t, p_, box_, a_.step, a_.first, a_.kinetic, c_begin, c_end);
  }
  bool go() const override {
    const VerletIntegrator::ChunkResult r = integrator_.combined();
    return r.finite && !PairListBuilder::needs_rebuild(std::sqrt(r.max_d2), r_.strain_since_build, r_.r_list, r_.skin);
  }

 private:
  VerletIntegrator& integrator_;
  Particles& p_;
  const Box& box_;
  Advance a_;
  Rebuild r_;
};

}  // namespace thicken
