#pragma once
// The state of a transit between two steps, written and read back bit for bit (a checkpoint's
// payload): with it a CtcSystem and a TransitSampler freshly built from the same parameters
// continue exactly as the saved ones would have.
//   CtcSystem: the DPD state (every particle in its present order, positions, velocities,
//     forces, types, ids; the neighbour list's build positions; the sub-cycled membrane forces;
//     the step), the membrane anchor, the bounce and pinned counters and the bonds with their
//     formation steps. The membrane's reference, the receptors and ligands, the walls and the
//     random numbers are functions of the parameters (the pair and bond random numbers are
//     counter-based: seed and step, core/pair_random.hpp), so they are rebuilt, not stored.
//   TransitSampler: the reference shape, the running sums and extremes of the summary and the
//     bond histogram.
// Binary, in this machine's byte order, with a header naming the format and the sizes: a
// stream of another format or another system is refused (std::runtime_error).
#include <iosfwd>

#include "ctc/system.hpp"
#include "ctc/transit_samplers.hpp"

namespace biofsi::ctc {

void save_state(std::ostream& out, const CtcSystem& system);
// `system` is freshly built from the parameters of the saved one (no step taken, no bonds).
void load_state(std::istream& in, CtcSystem& system);

void save_state(std::ostream& out, const TransitSampler& sampler);
void load_state(std::istream& in, TransitSampler& sampler);

}  // namespace biofsi::ctc
