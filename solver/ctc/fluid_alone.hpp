#pragma once
// The chapter-6 fluid alone: a periodic cube of `particles` DPD particles at the case's density,
// with its pair coefficients, kBT and dt, no walls, cell or body force, from a random start
// after 20 steps (which take off the start's overlaps; the neighbour counts within r_c are
// then those of the vessel's fluid). What a whole step is compared with (make bench's
// ctc_ratios.csv) and what ctc-describe times for its wall-time estimate.
#include <cstddef>

#include "ctc/parameters.hpp"
#include "dpd/simulation.hpp"

namespace biofsi::ctc {

dpd::Simulation fluid_alone(const CtcParameters& p, std::size_t particles);

// The whole step of the curved quick system over the fluid alone with as many particles, at most
// (make bench, reproductions/chapter6/step_profile.md: 1.1-1.3 at one thread, 1.4-1.7 at two).
inline constexpr double step_over_fluid_one_thread = 1.3, step_over_fluid_more_threads = 1.7;

}  // namespace biofsi::ctc
