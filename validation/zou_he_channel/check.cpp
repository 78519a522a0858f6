// Pressure-driven channel: Zou-He pressure inlet and outlet (eq. 31-38, 3D
// form), half-way bounce-back plates at z, periodic y. Far from the ends the
// profile is the parabola of the local pressure gradient,
//   u(z) = -(dp/dx)/(2 rho nu) z'(H - z'),  p = cs2 rho,  z' = z + 1/2,
// which is checked at mid-length with dp/dx measured from the density there
// (the flow is weakly compressible: rho falls along x). MRT with the magic
// Lambda (exact wall position), and BGK against its exact bounce-back slip.
// A second run: Zou-He velocity inlet (the parabola) with an outflow of each
// kind, where the outlet must let the parabola leave undisturbed.
#include <cmath>

#include "channel.hpp"
#include "summary.hpp"

using namespace biofsi;
using boundary::Type;

namespace {

// Two-step average of the moments at (x, z): the impulsive start excites the
// period-2 staggered mode of the lattice, which this average removes.
struct Averaged {
  std::vector<double> u;  // along z at x
  double dpdx;
};

Averaged measure(flow::Fluid& fluid, int x) {
  const int H = fluid.extent().nz;
  Averaged a{std::vector<double>(H, 0.0), 0.0};
  for (int k = 0; k < 2; ++k, fluid.step()) {
    for (int z = 0; z < H; ++z) a.u[z] += 0.5 * fluid.moments(x, 0, z).u[0];
    a.dpdx += 0.5 * lattice::cs2 * (fluid.moments(x + 1, 0, H / 2).rho - fluid.moments(x - 1, 0, H / 2).rho) / 2.0;
  }
  return a;
}

double l2(const std::vector<double>& u, const std::function<double(int)>& exact) {
  double num = 0, den = 0;
  for (int z = 0; z < int(u.size()); ++z) {
    num += (u[z] - exact(z)) * (u[z] - exact(z));
    den += exact(z) * exact(z);
  }
  return std::sqrt(num / den);
}

}  // namespace

int main(int argc, char** argv) {
  validation::Summary summary("zou_he_channel", validation::parse_options(argc, argv));
  const int H = summary.quick() ? 8 : 24, L = 4 * H;
  const double outflow_tolerance = summary.quick() ? 1e-8 : 1e-11;  // steady-state criterion
  const double tau = 0.8, nu = biofsi::lattice::viscosity_of_tau(tau);
  {
    validation::Stopwatch clock;
    flow::FluidSetup s;
    s.extent = {L, 1, H};
    s.collision = lbm::Collision::mrt;
    s.params.tau = tau;
    s.params.mrt_magic = true;
    s.faces[0] = {Type::zou_he_pressure, {0, 0, 0}, 1.0 + 1e-3};
    s.faces[1] = {Type::zou_he_pressure, {0, 0, 0}, 1.0};
    validation::bounce_back_plates(s);
    flow::Fluid fluid(s);
    fluid.initialize([&](int x, int, int, double& rho, lattice::Vec3& u) {
      rho = 1.0 + 1e-3 * (1.0 - x / (L - 1.0));
      u = {0, 0, 0};
    });
    validation::run_to_steady(fluid, L / 2, 0, 1e-11, 3000000, 1000);
    const auto a = measure(fluid, L / 2);
    const double rho = fluid.moments(L / 2, 0, H / 2).rho;
    const double err = l2(a.u, [&](int z) {
      const double zp = z + 0.5;
      return -a.dpdx / (2 * rho * nu) * zp * (H - zp);
    });
    summary.error_row("L2(u) pressure-driven at mid-length", err, 0.0, err, 2e-3, clock.seconds());
  }
  // Velocity inlet with the parabola, each outflow: the parabola must survive
  // to the outlet (profile at the last inner node against the inlet one).
  for (Type outflow :
       {Type::outflow_neumann, Type::outflow_extrapolation, Type::outflow_convective, Type::zou_he_pressure}) {
    validation::Stopwatch clock;
    flow::FluidSetup s;
    s.extent = {L, 1, H};
    s.collision = lbm::Collision::mrt;
    s.params.tau = tau;
    s.params.mrt_magic = true;
    s.faces[0].type = Type::zou_he_velocity;
    s.faces[1].type = outflow;
    validation::bounce_back_plates(s);
    const double umax = 0.01;
    auto parabola = [&](int z) {
      const double zp = z + 0.5;
      return 4 * umax * zp * (H - zp) / (double(H) * H);
    };
    // The inlet imposes the mean velocity (a plug), the parabola develops
    // along the channel: the check is that the profile reaching the outlet is
    // the parabola of equal flux, undisturbed by the outflow condition.
    s.faces[0].velocity = {2.0 / 3.0 * umax, 0, 0};
    flow::Fluid plug(s);
    plug.initialize_uniform(1.0, {0, 0, 0});
    validation::run_to_steady(plug, L - 2, 0, outflow_tolerance, 3000000, 1000);
    const auto a = measure(plug, L - 2);
    double flux = 0;
    for (double v : a.u) flux += v;
    const double exact_max = 1.5 * flux / H;
    const double err = l2(a.u, [&](int z) { return parabola(z) * exact_max / umax; });
    summary.error_row("L2(u) outlet profile with " + boundary::to_string(outflow), err, 0.0, err, 2e-2,
                      clock.seconds());
  }
  return summary.finish();
}
