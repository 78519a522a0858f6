#pragma once
// Wall shear stress (thesis 2.1.3) on a z wall and its oscillatory shear index.
//  - The stress of each wall-adjacent node comes from the non-equilibrium
//    populations (eq. 46-47, with the forcing correction, Fluid::deviatoric_stress),
//    so no velocity differences are needed.
//  - Half-way bounce-back puts the wall half a cell outside the boundary node
//    (Fig. 2.3); the stress is extrapolated there from the first two nodes,
//    sigma_w = 1.5 sigma(node 0) - 0.5 sigma(node 1), exact for the linear
//    stress of a plane Poiseuille flow (the thesis recommends interpolating to
//    the wall, ref. [118]).
//  - The WSS vector is the tangential part of the traction T = sigma n,
//    tau = T - (T.n) n (eq. 48; eq. 49 with its typo corrected,
//    INTERPRETATIONS.md: WSS: eq. 49 typo),
//    n the unit normal pointing into the fluid, so a flow along +x gives a
//    positive x component on both walls. The pressure part of sigma is normal
//    and drops out.
#include <array>
#include <vector>

#include "boundary/faces.hpp"
#include "flow/fluid.hpp"

namespace biofsi::analysis {

// The WSS vector (x and y components; z is normal) at every (x, y) of a z wall.
struct WallShearField {
  int nx = 0, ny = 0;
  std::vector<double> tx, ty;  // index x + nx * y, lattice units
  std::array<double, 2> mean() const;
  double mean_magnitude() const;  // the spatially averaged WSS magnitude (Fig. 4.11)
};

WallShearField wall_shear(const flow::Fluid& fluid, boundary::Face wall);

// Accumulates a WSS field over a window: the time-averaged WSS and the
// oscillatory shear index of eq. 105, OSI = (1 - |int tau_x dt| / int |tau_x| dt)/2,
// with tau_x the flow-direction component (thesis 4.2). OSI is 0 for a
// unidirectional WSS and 0.5 for a purely oscillating one; where the WSS is
// zero throughout it is reported as 0.5 (no preferred direction).
class OsiAccumulator {
public:
  void add(const WallShearField& field, double dt);
  void reset();
  double duration() const { return duration_; }
  std::vector<double> osi() const;
  std::vector<double> mean_tx() const;                     // time average of tau_x
  std::vector<double> mean_magnitude() const;              // time average of |tau|
  double area_fraction_below(double osi_threshold) const;  // e.g. OSI < 0.5 (Fig. 4.12)

private:
  std::vector<double> integral_tx_, integral_abs_tx_, integral_mag_;
  double duration_ = 0;
};

}  // namespace biofsi::analysis
