#include "dpd/viscometry.hpp"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <vector>

#include "dpd/initial_state.hpp"
#include "dpd/simulation.hpp"

namespace biofsi::dpd {

namespace {

// Curvature c2 of the least-squares parabola u = c0 + c1 z + c2 z^2; rms residual.
double curvature(const std::vector<double>& z, const std::vector<double>& u, double* residual) {
  Eigen::MatrixXd A(z.size(), 3);
  Eigen::VectorXd b(z.size());
  for (std::size_t k = 0; k < z.size(); ++k) {
    A.row(k) << 1.0, z[k], z[k] * z[k];
    b[k] = u[k];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  *residual = std::sqrt((A * c - b).squaredNorm() / b.size());
  return c[2];
}

// K = n g / (2 eta): the mean of -c2 on the +g half and +c2 on the -g half, each fitted on
// the bins whose centre lies more than `margin` from the force reversals.
double curvature_of(const ProfileSampler& profile, double half, double margin, double* residual, double* u_max) {
  const std::vector<double> u = profile.velocity(0);
  double k_sum = 0.0;
  *residual = 0.0;
  *u_max = 0.0;
  for (int side = 0; side < 2; ++side) {
    std::vector<double> z, v;
    for (int k = 0; k < profile.bins(); ++k) {
      const double c = profile.centre(k) - side * half;
      if (c > margin && c < half - margin) z.push_back(c), v.push_back(u[k]);
    }
    double r = 0.0;
    k_sum += (side == 0 ? -1.0 : 1.0) * curvature(z, v, &r);
    *residual = std::max(*residual, r);
    for (double x : v) *u_max = std::max(*u_max, std::abs(x));
  }
  return 0.5 * k_sum;
}

// eta = n g / (2 K) with the error propagated from the block error of K.
MeanError viscosity_from(const std::vector<double>& curvatures, double density, double g) {
  const MeanError k = block_average(curvatures);
  const double eta = density * g / (2.0 * k.mean);
  return {eta, eta * k.error / k.mean};
}

}  // namespace

ViscosityMeasurement reverse_poiseuille_viscosity(const Parameters& fluid, const ReversePoiseuilleSetup& setup) {
  const auto start = std::chrono::steady_clock::now();
  const Box box(setup.box);
  Simulation sim(box, fluid, random_fluid(box, setup.density, fluid.kBT, fluid.mass, fluid.seed));
  const double half = 0.5 * box.length.z(), g = setup.force;
  sim.set_body_force_field([half, g](const Vec3& r) { return Vec3(r.z() < half ? g : -g, 0, 0); });
  const double density = sim.particles().size() / box.volume();
  sim.run(std::lround(setup.warm_up / fluid.dt));
  const long samples = std::lround(setup.block_time / fluid.dt) / setup.sample_every;
  std::vector<double> curvature, curvature_away, temperature;
  ProfileSampler whole_run = ProfileSampler::along_axis(box, 2, setup.bins);
  ViscosityMeasurement m;
  double residual = 0.0;
  for (int b = 0; b < setup.blocks; ++b) {
    ProfileSampler profile = ProfileSampler::along_axis(box, 2, setup.bins);
    for (long s = 0; s < samples; ++s) {
      sim.run(setup.sample_every);
      profile.sample(sim.particles());
      whole_run.sample(sim.particles());
    }
    curvature.push_back(curvature_of(profile, half, 0.0, &residual, &m.u_max));
    curvature_away.push_back(curvature_of(profile, half, fluid.cutoff, &residual, &m.u_max));
    temperature.push_back(profile.temperature(fluid.mass));
  }
  curvature_of(whole_run, half, 0.0, &residual, &m.u_max);
  m.residual = residual / m.u_max;
  m.eta = viscosity_from(curvature, density, g);
  m.eta_away_from_reversals = viscosity_from(curvature_away, density, g);
  m.temperature = block_average(temperature);
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m;
}

}  // namespace biofsi::dpd
