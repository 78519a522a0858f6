#pragma once
// Starting configurations: uniformly random positions (soft DPD forces tolerate overlaps)
// with Maxwell-Boltzmann velocities, and an equilibrated periodic snapshot for wall filling.
#include <cstdint>

#include "dpd/box.hpp"
#include "dpd/parameters.hpp"
#include "dpd/particles.hpp"

namespace biofsi::dpd {

// round(density * volume) particles at uniformly random positions in the box, velocities
// drawn from N(0, kBT/mass) per component with the mean removed (zero total momentum).
Particles random_fluid(const Box& box, double density, double kBT, double mass, std::uint64_t seed, int type = 0);

// random_fluid in the fully periodic box of size box_length, advanced `steps` steps with
// params: the snapshot that fill_with_walls tiles.
Particles equilibrated_fluid(const Vec3& box_length, double density, const Parameters& params, long steps);

}  // namespace biofsi::dpd
