#pragma once
// The symmetric pair random number xi_ij = xi_ji of eq. 80 (one number per pair, so that
// F^R_ij = -F^R_ji and momentum is conserved; INTERPRETATIONS.md: DPD: random force and weights).
//
// Counter-based: xi is a pure function of (min(id_i,id_j), max(id_i,id_j), step, seed), so a
// trajectory does not depend on the number of threads or the order in which pairs are visited.
// The hash is the SplitMix64 finaliser (Steele, Lea, Flood 2014), two multiplications; the
// result is mapped to a uniform number on [-sqrt 3, sqrt 3): zero mean, unit variance, the
// usual choice in DPD (Groot & Warren 1997) because only the first two moments matter.
#include <algorithm>
#include <cstdint>

namespace biofsi::core {

constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// One key per force evaluation; computed once, outside the pair loop.
constexpr std::uint64_t step_key(std::uint64_t seed, std::uint64_t step) {
  return mix64(mix64(seed + 0x9e3779b97f4a7c15ULL) ^ (step * 0xd1b54a32d192ed03ULL));
}

// Zero-mean, unit-variance uniform number for the pair (i, j) at the step given by key.
inline double pair_random(std::uint32_t id_i, std::uint32_t id_j, std::uint64_t key) {
  const std::uint64_t lo = std::min(id_i, id_j), hi = std::max(id_i, id_j);
  const std::uint64_t h = mix64(key + ((hi << 32 | lo) * 0x9e3779b97f4a7c15ULL));
  // int64 in [-2^63, 2^63) scaled to [-sqrt 3, sqrt 3).
  constexpr double scale = 1.7320508075688772 / 9223372036854775808.0;
  return static_cast<double>(static_cast<std::int64_t>(h)) * scale;
}

}  // namespace biofsi::core
