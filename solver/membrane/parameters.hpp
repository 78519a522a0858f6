#pragma once
// Parameters of the membrane energy (eq. 84-88) with each term switchable. The defaults are
// the CTC of thesis Table 6.1 in its DPD units (C_l = 1 um, C_e = kBT = 4.28e-21 J at 310 K,
// so energies are in kBT, lengths in um, moduli in kBT/um^2 = 4.28e-9 N/m):
//   K_b   = 3.6e-18 J       -> 841.12    (Table 6.1, "membrane bending modulus", eq. 86's K_b)
//   K_tot = 3.35e-3 N/m     -> 7.83e5    (Table 6.1, global area constraint)
//   K_d   = 5.2e-6 N/m      -> 1.21e3    (Table 6.1, local area constraint)
//   K_v   = 3.35e-3 "N/m"   -> 7.83e5    (Table 6.1, volume constraint; see volume_constraint.hpp)
//   kBT = 1, x0 = 1/2.2, m = 2            (Table 6.1 and section 2.7)
//   mu0 = 6.3 uN/m          -> 1472      (NOT in the thesis: Fedosov et al. 2010's red cell,
//                                         the thesis's ref. [151] for the WLC-POW model)
#include "membrane/wlc_pow.hpp"

namespace biofsi::membrane {

struct MembraneParameters {
  bool springs = true, bending = true, global_area = true, local_area = true, volume = true;
  WlcPowParameters wlc;
  double bending_stiffness = 841.12;    // k_b of eq. 86
  double spontaneous_angle = NAN;       // theta0 of eq. 86; NaN: per pair from the reference
  double global_area_modulus = 7.83e5;  // K_tot of eq. 87
  double local_area_modulus = 1.21e3;   // K_d of eq. 87
  double volume_modulus = 7.83e5;       // K_v of eq. 88

  // Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
};

}  // namespace biofsi::membrane
