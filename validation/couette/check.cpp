// Couette flow between a resting and a moving plate, with the moving wall
// imposed two ways: half-way moving-wall bounce-back (eq. 28; the walls sit
// half a cell outside the nodes, u = U (z + 1/2)/H) and non-equilibrium
// extrapolation (eq. 29; the walls are the boundary nodes, u = U z/(H - 1)).
// Both reproduce a linear profile exactly, so the tolerance is near round-off
// (eq. 28 uses rho_w = 1, the transient leaves the density ~1e-6 off).
// Also the wall shear stress from the non-equilibrium stress (eq. 46-49)
// against rho nu U / H.
#include <cmath>

#include "channel.hpp"
#include "summary.hpp"

using namespace biofsi;

int main(int argc, char** argv) {
  validation::Summary summary("couette", validation::parse_options(argc, argv));
  const int H = summary.quick() ? 16 : 48;
  const double U = 0.05;
  for (auto type : {boundary::Type::bounce_back, boundary::Type::neem_velocity}) {
    for (auto model : {lbm::Collision::bgk, lbm::Collision::mrt}) {
      validation::Stopwatch clock;
      flow::FluidSetup s;
      s.extent = {1, 1, H};
      s.collision = model;
      s.params.tau = 0.9;
      s.faces[4].type = type;
      s.faces[5].type = type;
      s.faces[5].velocity = {U, 0, 0};
      flow::Fluid fluid(s);
      fluid.initialize_uniform(1.0, {0, 0, 0});
      validation::run_to_steady(fluid, 0, 0, 1e-13, 2000000, 1000);
      const bool halfway = type == boundary::Type::bounce_back;
      const double err =
          validation::relative_l2(fluid, 0, 0, [&](int z) { return halfway ? U * (z + 0.5) / H : U * z / (H - 1.0); });
      const std::string name = boundary::to_string(type) + " " + lbm::to_string(model);
      summary.error_row("L2(u) " + name, err, 0.0, err, 1e-6, clock.seconds());
      // Shear stress sigma_xz = rho nu du/dz is uniform: check it mid-channel.
      const double nu = biofsi::lattice::viscosity_of_tau(0.9);
      const double exact = nu * U / (halfway ? H : H - 1.0);
      const double sxz = fluid.deviatoric_stress(0, 0, H / 2)[5] / fluid.moments(0, 0, H / 2).rho;
      summary.error_row("shear stress " + name, sxz, exact, std::abs(sxz / exact - 1), 1e-6);
    }
  }
  return summary.finish();
}
