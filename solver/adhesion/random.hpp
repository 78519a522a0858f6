#pragma once
// Counter-based random numbers of the adhesion model: every Monte Carlo decision draws a
// uniform number that is a pure function of (seed, step, receptor id, ligand id, event), so
// the bonds do not depend on the number of threads or the order in which pairs are visited,
// and a run is reproducible for a seed. The hash is the SplitMix64 finaliser used by the DPD
// pair random numbers (core/pair_random.hpp), applied once per input word.
#include <cstdint>

#include "core/pair_random.hpp"

namespace biofsi::adhesion {

enum class Event : std::uint64_t {
  formation = 1,   // xi_1 of section 2.8 for a free receptor-ligand pair
  rupture = 2,     // xi_2 for an existing bond
  site_order = 3,  // the random order of systematic site sampling
  patch_u = 4,     // rejection sampling on a parametrised patch
  patch_v = 5,
  patch_accept = 6,
};

// Uniform on [0, 1) with 53 random bits.
inline double uniform01(std::uint64_t seed, std::uint64_t step, std::uint64_t a, std::uint64_t b, Event event) {
  using core::mix64;
  std::uint64_t h = core::step_key(seed, step);
  h = mix64(h ^ (static_cast<std::uint64_t>(event) * 0xd6e8feb86659fd93ULL));
  h = mix64(h + a * 0x9e3779b97f4a7c15ULL);
  h = mix64(h + b * 0xc2b2ae3d27d4eb4fULL);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace biofsi::adhesion
