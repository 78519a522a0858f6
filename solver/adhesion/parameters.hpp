#pragma once
// Parameters of the receptor-ligand adhesion model (thesis section 2.8, eq. 89-93), in DPD
// units. The defaults are the "simulation input" column of Table 6.1 (the row named in each
// field's comment).
//
// Units: Table 6.1 is self-consistent with a time unit of 0.196 s (k_on0: 1e4 1/s -> 1960,
// k_off0: 20 1/s -> 3.92, dt: 4.9e-5 s -> 2.5e-4), i.e. a viscosity scale
// C_mu = 1.2e-3 Pa s / 1.43 = 8.4e-4 Pa s; the C_mu = 5.1e-5 Pa s printed in section 6.1
// would give 0.0119 s instead. The simulation inputs are used as printed
// (INTERPRETATIONS.md: DPD: Table 6.1 viscosity scale).
#include <cstdint>

namespace biofsi::adhesion {

// Rupture-rate law (eq. 91/92; INTERPRETATIONS.md: Adhesion: rate laws (eq. 91/92)): as
// printed, both rates depend on (l_b - l_b0)^2 (Dembo et al. 1988, the form of the thesis);
// Bell (1978) is the common alternative for rupture and is offered as an option.
enum class RuptureLaw {
  thesis_quadratic,  // k_off = k_off0 exp(sigma_off (l - l0)^2 / (2 kBT))      eq. 92
  bell,              // k_off = k_off0 exp(bell_length K_s |l - l0| / kBT)     Bell 1978
};

struct AdhesionParameters {
  double k_on0 = 1960.0;            // unstressed on rate
  double k_off0 = 3.92;             // unstressed off rate
  double sigma_on = 116.82;         // effective on strength
  double sigma_off = 11.68;         // effective off strength
  double d_on = 0.1;                // association distance
  double d_off = 0.1;               // dissociation distance
  double spring_constant = 4.67e5;  // K_s
  double rest_length = 0.025;       // l_b^0
  double receptor_density = 4.63;   // n_r per unit area
  double ligand_density = 1.73;     // n_l per unit area
  double dt = 2.5e-4;               // time step
  double kBT = 1.0;                 // k_B T at 310 K
  RuptureLaw rupture_law = RuptureLaw::thesis_quadratic;
  double bell_length = 0.0;  // Bell's reactive compliance x_b (no thesis value)
  std::uint64_t seed = 1;    // of the counter-based random numbers

  // Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

}  // namespace biofsi::adhesion
