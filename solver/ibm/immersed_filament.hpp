#pragma once
// An elastic filament (the cilium, structure::Filament) as an immersed body:
// step 3 of the coupling (thesis Fig. 2.7) for a body with its own dynamics.
//
// Direct forcing (eq. 66) gives the force a point exerts on the fluid as a
// function of the point's velocity U:  F(U) = 2 lambda rho (U - U*) / dt.  The
// filament feels the opposite, per unit length
//     f_fluid(U) = -F(U) dV / l = -c (U - U*),   c = 2 lambda rho dV / (dt l),
// (l = the length a point stands for). The thesis freezes F at the velocity of
// the previous step and integrates eq. 50 with it; that explicit exchange
// overshoots (amplification 1 - 2 rho dx^2 lambda / rho_d per step) as soon as
// the filament is lighter than the fluid in its support: for the cilium of
// Table 4.1 (rho_d = (rho_c - rho) A = 3.5e-12 kg/m) at dx = 0.3 um the factor
// is about -50. Here the filament instead integrates f_fluid(U) at every
// Runge-Kutta stage of its sub-steps (Filament::set_drag), i.e. implicitly in
// its own velocity, which is stable for any rho_d; the force spread into the
// fluid is minus the momentum the drag gave the filament over the step divided
// by dt, so fluid + filament momentum is conserved exactly, and for a filament
// held still it reduces to eq. 66 with U = 0. The filament runs in lattice
// units (dx = dt = rho = 1) so U*, rho and lambda from the coupling are used
// as they are.
#include <cstdint>
#include <string>

#include "ibm/points.hpp"
#include "structure/filament.hpp"

namespace biofsi::ibm {

class ImmersedFilament {
public:
  // `filament` in lattice units; h = delta width (eq. 74) in cells. Each point
  // stands for dV = l_i dx^2 (eq. 67; INTERPRETATIONS.md: IB: Tao's lambda).
  ImmersedFilament(std::string name, structure::Filament filament, double h);

  // The initial Lagrangian points for Coupling::add_body.
  LagrangianPoints points() const;
  // Coupling step 3 for this body, fluid step dt = 1: reads points.unforced,
  // density and lambda (set by Coupling::compute_forces), advances the
  // filament by one fluid step, writes points.force (what the fluid gets),
  // position and velocity (for the spreading and the next step).
  void update(LagrangianPoints& points);

  // The hydrodynamic force per unit length on each point of the filament in the step
  // whose points.force is given (minus the force the fluid got, times dV / l): for a
  // filament held still, eq. 66 with U = 0, the load of its static shape.
  Eigen::Matrix3Xd load(const LagrangianPoints& points) const;
  // Places the filament at `positions` at rest (drag and time unchanged).
  void place(const Eigen::Matrix3Xd& positions, LagrangianPoints& points);

  const structure::Filament& filament() const { return filament_; }
  structure::Filament& filament() { return filament_; }
  // Sub-steps the last update took (the structure's own stable step).
  std::int64_t last_substeps() const { return substeps_; }

private:
  std::string name_;
  structure::Filament filament_;
  double h_;
  Eigen::VectorXd volume_, drag_coefficient_;
  std::int64_t substeps_ = 0;
};

}  // namespace biofsi::ibm
