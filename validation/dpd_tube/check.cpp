// Poiseuille flow of the thesis DPD fluid in a straight circular tube with the wall model of
// solver/dpd/walls.hpp (frozen wall particles in R <= r < R + r_c cut from an equilibrated
// snapshot, plus bounce-back at r = R), driven by a body force g per particle along the axis.
//
// Reference: u(r) = n g (R^2 - r^2) / (4 eta) with eta measured independently by reverse
// periodic Poiseuille flow in a box without walls (solver/dpd/viscometry.hpp). Checked:
// * the profile against that parabola (relative L2 over the bins): 10%, i.e. about twice
//   the relative error of the measured eta plus the wall layer's effect on the flow;
// * the slip velocity: a parabola fitted to the bins more than r_c from the wall,
//   extrapolated to r = R, relative to the centre velocity: 10% (frozen-particle walls with
//   bounce-back are close to no-slip but not exactly; the first r_c is left out because the
//   density there is disturbed);
// * eta from the tube's own curvature against the reverse-Poiseuille eta: 10%;
// * the near-wall density deviation max |n(r)/n_bulk - 1| in R - r_c < r < R: reported
//   (info); a frozen random wall layer gives layering of order 10-20% there;
// * the peculiar temperature: 3 block errors + 1% (the O(dt) integrator bias, as in
//   dpd_viscosity).
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "dpd/diagnostics.hpp"
#include "dpd/initial_state.hpp"
#include "dpd/simulation.hpp"
#include "dpd/viscometry.hpp"
#include "dpd/walls.hpp"
#include "summary.hpp"

using namespace biofsi::dpd;
namespace bv = biofsi::validation;

namespace {

struct TubeSize {
  double radius, length, force, warm_up;
  int blocks;
  double block_time;
};

struct Parabola {
  double centre, curvature;  // u = centre + curvature r^2
};

// Least squares of u = A + B r^2 over bins with centre < r_max.
Parabola fit_parabola(const ProfileSampler& s, const std::vector<double>& u, double r_max) {
  double s0 = 0, s1 = 0, s2 = 0, t0 = 0, t1 = 0;
  for (int k = 0; k < s.bins(); ++k) {
    if (s.centre(k) >= r_max) continue;
    const double x = s.centre(k) * s.centre(k);
    s0 += 1, s1 += x, s2 += x * x, t0 += u[k], t1 += x * u[k];
  }
  const double det = s0 * s2 - s1 * s1;
  return {(t0 * s2 - t1 * s1) / det, (s0 * t1 - s1 * t0) / det};
}

Parameters thesis_fluid(int types) {
  Parameters p;  // n = 3, a = 25, gamma = 4.5, kBT = 1, r_c = 1, s = 1/2, dt = 0.01
  p.pairs = InteractionTable(types, 25.0, 4.5);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  bv::Summary summary("dpd_tube", bv::parse_options(argc, argv));
  // Quick: R = 5 r_c (~2000 particles); full: the thesis vessel, D = 14 (~6000 particles).
  // The slowest transient decays in R^2 / (5.78 nu), nu = eta / n ~ 0.55: 8 (quick) and 15
  // (full) time units, well inside the warm-up.
  const TubeSize size =
      summary.quick() ? TubeSize{5.0, 6.0, 0.08, 60.0, 6, 25.0} : TubeSize{7.0, 10.0, 0.04, 100.0, 6, 50.0};
  const double rc = 1.0, n = 3.0, R = size.radius;
  bv::Stopwatch clock;

  // The reference viscosity, measured without walls.
  const ViscosityMeasurement rpf = reverse_poiseuille_viscosity(thesis_fluid(1), {});
  std::printf("reverse Poiseuille: eta = %.4f +- %.4f (%.1f s)\n", rpf.eta.mean, rpf.eta.error, rpf.seconds);

  // Tube along x through the centre of the box's y-z section; y and z are bounded.
  const double side = 2.0 * (R + rc) + 0.5;
  const Box box(Vec3(size.length, side, side), {true, false, false});
  const auto tube = std::make_shared<StraightTube>(0, Vec3(0, 0.5 * side, 0.5 * side), R);
  const Vec3 cell(size.length, 5.0, 5.0);
  const Particles snapshot = equilibrated_fluid(cell, n, thesis_fluid(1), 1000);
  Simulation sim(box, thesis_fluid(2), fill_with_walls(snapshot, cell, box, *tube, rc, 0, 1));
  sim.set_reflecting_boundary(tube);
  sim.set_body_force(Vec3(size.force, 0, 0));
  const double fluid_density = sim.particles().mobile_count() / (M_PI * R * R * size.length);
  sim.run(std::lround(size.warm_up / sim.parameters().dt));

  const int bins = static_cast<int>(std::lround(R / 0.25));
  ProfileSampler whole = ProfileSampler::radial(*tube, size.length, bins);
  std::vector<double> temperature, slip_blocks, curvature_blocks;
  const long samples = std::lround(size.block_time / sim.parameters().dt) / 10;
  for (int b = 0; b < size.blocks; ++b) {
    ProfileSampler block = ProfileSampler::radial(*tube, size.length, bins);
    for (long s = 0; s < samples; ++s) {
      sim.run(10);
      block.sample(sim.particles());
      whole.sample(sim.particles());
    }
    temperature.push_back(block.temperature(sim.parameters().mass));
    const Parabola p = fit_parabola(block, block.velocity(0), R - rc);
    slip_blocks.push_back((p.centre + p.curvature * R * R) / p.centre);
    curvature_blocks.push_back(p.curvature);
  }
  const std::vector<double> u = whole.velocity(0), density = whole.density();

  // Against the analytic parabola with the reverse-Poiseuille viscosity.
  double diff2 = 0, ref2 = 0;
  for (int k = 0; k < bins; ++k) {
    const double r = whole.centre(k);
    const double exact = fluid_density * size.force * (R * R - r * r) / (4.0 * rpf.eta.mean);
    diff2 += (u[k] - exact) * (u[k] - exact), ref2 += exact * exact;
  }
  const double profile_error = std::sqrt(diff2 / ref2);
  // Slip and curvature per block, for their error bars (the curvature is linear in the
  // data, so its block mean is unbiased; eta follows from the mean).
  const MeanError slip = block_average(slip_blocks);
  const MeanError curvature = block_average(curvature_blocks);
  const double eta_tube = -fluid_density * size.force / (4.0 * curvature.mean);
  const double eta_tube_error = eta_tube * curvature.error / std::abs(curvature.mean);
  double bulk = 0;
  int bulk_bins = 0;
  for (int k = 0; k < bins; ++k)
    if (whole.centre(k) > 1.0 && whole.centre(k) < R - rc) bulk += density[k], ++bulk_bins;
  bulk /= bulk_bins;
  const double wall_deviation = whole.near_wall_density_deviation(R, rc, bulk);
  const MeanError t = block_average(temperature);

  for (int k = 0; k < bins; ++k)
    std::printf("r %5.3f  u %8.5f  exact %8.5f  n %6.3f\n", whole.centre(k), u[k],
                fluid_density * size.force * (R * R - whole.centre(k) * whole.centre(k)) / (4.0 * rpf.eta.mean),
                density[k]);
  std::printf("eta tube %.4f +- %.4f, slip u(R)/u(0) %.4f +- %.4f, n bulk %.3f, kBT %.5f +- %.5f\n", eta_tube,
              eta_tube_error, slip.mean, slip.error, bulk, t.mean, t.error);

  summary.info_row("eta reverse Poiseuille (reference)", rpf.eta.mean, rpf.seconds);
  summary.error_row("u(r) vs n g (R^2-r^2)/(4 eta) (rel L2)", profile_error, 0.0, profile_error, 0.10, clock.seconds());
  summary.error_row("slip velocity u(R)/u(0)", slip.mean, 0.0, std::abs(slip.mean), 0.10);
  summary.info_row("slip velocity standard error (blocks)", slip.error);
  summary.error_row("eta from tube curvature (rel)", eta_tube, rpf.eta.mean,
                    std::abs(eta_tube - rpf.eta.mean) / rpf.eta.mean, 0.10);
  summary.info_row("eta from tube curvature standard error", eta_tube_error);
  summary.info_row("near-wall density deviation max|n/n_bulk-1|", wall_deviation);
  summary.info_row("bulk density", bulk);
  summary.error_row("kBT (peculiar)", t.mean, 1.0, std::abs(t.mean - 1.0), 3.0 * t.error + 0.01);
  return summary.finish();
}
