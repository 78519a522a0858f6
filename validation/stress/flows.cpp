#include "flows.hpp"

#include <algorithm>
#include <chrono>
#include <numbers>
#include <random>
#include <vector>

#include "flow/fluid.hpp"
#include "monitor.hpp"

namespace biofsi::stress {

using lattice::Populations;
using lattice::Vec3;
using Gradient = std::array<Vec3, 3>;  // G[a][b] = d_a u_b

namespace {

const double sound_speed = std::sqrt(lattice::cs2);

double viscosity(double tau) { return biofsi::lattice::viscosity_of_tau(tau); }  // eq. 11, lattice units

flow::FluidSetup base_setup(const SweepPoint& p, lbm::Extent extent) {
  flow::FluidSetup s;
  s.extent = extent;
  s.collision = p.model.collision;
  s.params.tau = p.tau;
  s.params.mrt_magic = p.model.magic;
  return s;
}

// The first-order Chapman-Enskog state of a cell,
//   f_i = f_i^eq(rho, u) - (w_i rho tau / cs2) c_ia c_ib G_ab   (G traceless),
// whose second moment Pi^neq = -rho cs2 tau (G + G^T) = -2 rho cs2 tau S is
// what BGK and the MRT shear rates (1/tau) relax to. Starting from f^eq
// alone would begin with zero shear stress: an initial layer of ~tau steps
// that belongs to the start-up, not to the flow at this tau and Mach number.
Populations chapman_enskog(double rho, const Vec3& u, const Gradient& G, double tau) {
  Populations f = lattice::equilibrium(rho, u);
  for (int i = 0; i < lattice::Q; ++i) {
    double cGc = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) cGc += lattice::c[i][a] * lattice::c[i][b] * G[a][b];
    f[i] -= lattice::w[i] * rho * tau / lattice::cs2 * cGc;
  }
  return f;
}

// Round-off-sized density noise, the same for every run: a state that is
// exactly invariant along x and y would never excite the modes that vary
// along the plates, so an instability of those modes could not show.
class DensitySeed {
public:
  double next() { return 1.0 + 1e-10 * noise_(engine_); }

private:
  std::mt19937_64 engine_{20240501};
  std::uniform_real_distribution<double> noise_{-1.0, 1.0};
};

PointResult from_outcome(const RunOutcome& o, long steps) {
  PointResult r;
  r.steps = steps;
  if (!o.stable) {
    r.status = "unstable";
    r.failed_step = o.failed_step;
    r.steps = o.failed_step;
    r.detail = o.detail;
  }
  return r;
}

double channel_diffusion_time(double tau) { return channel_height * channel_height / viscosity(tau); }

double wave_decay_time(double tau) {
  const double k = 2.0 * std::numbers::pi / wave_length;
  return 1.0 / (viscosity(tau) * k * k);
}

}  // namespace

long planned_steps(const SweepPoint& p, const SweepLimits& limits) {
  const double length = p.flow == FlowKind::channel ? limits.channel_diffusion_times * channel_diffusion_time(p.tau)
                                                    : limits.wave_decay_times * wave_decay_time(p.tau);
  return std::clamp(std::lround(length), 1L, limits.max_steps);
}

double planned_cell_updates(const SweepPoint& p, const SweepLimits& limits) {
  const double cells = p.flow == FlowKind::channel ? channel_side * channel_side * channel_height : wave_length;
  return cells * double(planned_steps(p, limits));
}

PointResult run_channel(const SweepPoint& p, const SweepLimits& limits) {
  const int H = channel_height;
  const double nu = viscosity(p.tau), u_max = p.mach * sound_speed;
  const double force = 8.0 * nu * u_max / (H * H);  // u_max = f H^2 / (8 rho nu), eq. 95
  flow::FluidSetup s = base_setup(p, {channel_side, channel_side, H});
  s.forcing = lbm::Forcing::uniform;
  s.params.force = {force, 0, 0};
  s.faces[int(boundary::Face::zmin)].type = boundary::Type::bounce_back;
  s.faces[int(boundary::Face::zmax)].type = boundary::Type::bounce_back;
  flow::Fluid fluid(s);

  // Walls half a cell outside the boundary nodes: z' = z + 1/2 (Fig. 2.3).
  auto parabola = [&](int z) {
    const double zp = z + 0.5;
    return force / (2.0 * nu) * (H * zp - zp * zp);
  };
  // Start on the parabola (with its stress), not at rest: the run then tests
  // the flow at the target Mach number from step 0, and a capped run at low
  // tau (diffusion time H^2/nu ~ 10^6 steps) still ends near its steady state,
  // since only the small difference between the discrete solution and the
  // parabola has to relax. The Guo velocity (eq. 19) includes F/2: the
  // populations carry rho u - F/2.
  DensitySeed seed;
  for (int z = 0; z < H; ++z) {
    const double slope = force / (2.0 * nu) * (H - 2.0 * (z + 0.5));
    Gradient G{};
    G[2][0] = slope;
    for (int y = 0; y < channel_side; ++y)
      for (int x = 0; x < channel_side; ++x) {
        const double rho = seed.next();
        const Vec3 u{parabola(z) - 0.5 * force / rho, 0, 0};
        fluid.set_populations(x, y, z, chapman_enskog(rho, u, G, p.tau));
      }
  }

  const double diffusion_time = channel_diffusion_time(p.tau);
  const long steps = planned_steps(p, limits);
  PointResult r = from_outcome(advance_monitored(fluid, steps, limits.check_every, limits.max_speed), steps);
  r.run_length = double(r.steps) / diffusion_time;
  if (r.status != "stable") return r;

  double num = 0, den = 0;
  for (int z = 0; z < H; ++z) {
    double mean = 0;  // over the cross-section
    for (int y = 0; y < channel_side; ++y)
      for (int x = 0; x < channel_side; ++x) mean += fluid.moments(x, y, z).u[0];
    mean /= channel_side * channel_side;
    num += (mean - parabola(z)) * (mean - parabola(z));
    den += parabola(z) * parabola(z);
  }
  r.error = std::sqrt(num / den);
  return r;
}

PointResult run_shear_wave(const SweepPoint& p, const SweepLimits& limits) {
  const int N = wave_length;
  const double k = 2.0 * std::numbers::pi / N;
  const double nu = viscosity(p.tau), U = p.mach * sound_speed;
  flow::Fluid fluid(base_setup(p, {1, 1, N}));  // all faces periodic, no force
  DensitySeed seed;
  for (int z = 0; z < N; ++z) {
    Gradient G{};
    G[2][0] = U * k * std::cos(k * z);
    fluid.set_populations(0, 0, z, chapman_enskog(seed.next(), {U * std::sin(k * z), 0, 0}, G, p.tau));
  }

  const double decay_time = wave_decay_time(p.tau);
  const long steps = planned_steps(p, limits);
  PointResult r = from_outcome(advance_monitored(fluid, steps, limits.check_every, limits.max_speed), steps);
  r.run_length = double(r.steps) / decay_time;
  if (r.status != "stable") return r;

  // Amplitude of the sine mode: sum_z sin^2(k z) = N/2 exactly on the lattice.
  std::vector<double> u(N);
  double amplitude = 0;
  for (int z = 0; z < N; ++z) {
    u[z] = fluid.moments(0, 0, z).u[0];
    amplitude += 2.0 / N * u[z] * std::sin(k * z);
  }
  const double exact = U * std::exp(-nu * k * k * double(fluid.time()));
  r.error = std::abs(amplitude - exact) / exact;
  double rest = 0, mode = 0;
  for (int z = 0; z < N; ++z) {
    const double s = amplitude * std::sin(k * z);
    rest += (u[z] - s) * (u[z] - s);
    mode += s * s;
  }
  r.shape_error = std::sqrt(rest / mode);
  return r;
}

PointResult run_point(const SweepPoint& point, const SweepLimits& limits) {
  const auto start = std::chrono::steady_clock::now();
  PointResult r;
  try {
    r = point.flow == FlowKind::channel ? run_channel(point, limits) : run_shear_wave(point, limits);
  } catch (const std::exception& e) {
    r = PointResult{};
    r.status = "error";
    r.detail = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace biofsi::stress
