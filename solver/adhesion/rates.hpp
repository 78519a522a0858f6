#pragma once
// Bond kinetics and mechanics of the adhesion model (thesis section 2.8):
// rates eq. 91/92, Monte Carlo probabilities eq. 89/90, Hookean bond spring eq. 93.
#include <Eigen/Core>

#include "adhesion/parameters.hpp"

namespace biofsi::adhesion {

// eq. 91: k_on = k_on0 exp(-sigma_on (l - l0)^2 / (2 kBT)).
double on_rate(const AdhesionParameters& p, double length);
// eq. 92 (thesis form) or Bell's law, see RuptureLaw.
double off_rate(const AdhesionParameters& p, double length);

// eq. 89: P_on = 1 - exp(-k_on dt) for l < d_on, else 0.
double on_probability(const AdhesionParameters& p, double length);
// eq. 90: P_off = 1 - exp(-k_off dt) for l < d_off, else 1.
double off_probability(const AdhesionParameters& p, double length);

// eq. 93: the bond is a Hookean spring of rest length l0, energy K_s (l - l0)^2 / 2.
double bond_energy(const AdhesionParameters& p, double length);
// Force on the receptor end of a bond whose receptor-minus-ligand separation is d:
// -K_s (|d| - l0) d/|d| (the ligand end gets the opposite). Zero for d = 0, where the
// direction is undefined (a set of measure zero).
Eigen::Vector3d bond_force_on_receptor(const AdhesionParameters& p, const Eigen::Vector3d& d);

}  // namespace biofsi::adhesion
