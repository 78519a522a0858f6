#pragma once
// Viscosity of a DPD fluid by reverse periodic Poiseuille flow (Backer et al., J. Chem.
// Phys. 122, 154503, 2005).
//
// A fully periodic box is driven along x by a body force +g per particle for z < L_z/2 and
// -g for z > L_z/2. Each half then carries a Poiseuille parabola,
//   u_x(z') = +-(n g / 2 eta) z' (L_z/2 - z'),   z' measured from the start of the half,
// so the curvature c2 of a least-squares parabola through either half gives
// eta = -+ n g / (2 c2). The run is cut into blocks; each block gives one curvature (mean of
// the two halves) and one peculiar temperature, and their spread gives the error bars. The
// curvature is linear in the data, so its block mean is unbiased (a mean of 1/c2 is not).
#include <cstdint>

#include "dpd/diagnostics.hpp"
#include "dpd/parameters.hpp"

namespace biofsi::dpd {

struct ReversePoiseuilleSetup {
  Vec3 box = Vec3(8, 8, 16);
  double density = 3.0;
  double force = 0.05;    // g per particle
  double warm_up = 40.0;  // time before sampling
  int blocks = 8;
  double block_time = 20.0;
  int bins = 64;          // along z
  int sample_every = 10;  // steps
};

struct ViscosityMeasurement {
  MeanError eta;
  // eta fitted without the bins within r_c of the force reversals, where the non-local DPD
  // stress rounds the kink of u': a check that the kink does not bias eta.
  MeanError eta_away_from_reversals;
  MeanError temperature;  // peculiar (streaming profile removed), ProfileSampler::temperature
  double residual = 0;    // rms parabola-fit residual of the whole-run profile / u_max
  double u_max = 0;
  double seconds = 0;
};

ViscosityMeasurement reverse_poiseuille_viscosity(const Parameters& fluid, const ReversePoiseuilleSetup& setup);

}  // namespace biofsi::dpd
