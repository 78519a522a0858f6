#pragma once
// One run of the oscillating sphere (thesis 3.3): set-up, the coupled time
// loop of Fig. 2.7, the Suzuki-Inamuro drag (eq. 97) and its Fourier fit.
// See check.cpp for the choices and their reasons.
#include <cmath>
#include <numbers>
#include <vector>

#include <boost/math/tools/roots.hpp>

#include "flow/fluid.hpp"
#include "ibm/coupling.hpp"
#include "ibm/rigid_body.hpp"
#include "summary.hpp"

namespace biofsi::validation::sphere {

constexpr double pi = std::numbers::pi;
constexpr double eps = 4.0;               // sqrt(w R^2 / 2 nu)
constexpr double series_reynolds = 40.0;  // sets nu and w with U_m = max_velocity
constexpr double max_velocity = 0.05;     // lattice units (Mach 0.087)

// Unsteady-Stokes drag (Landau-Lifshitz sec. 24) in C_D units, U = U_m cos wt.
inline double stokes_cd(double wt) { return (1 + eps) * std::cos(wt) - (eps + 2 * eps * eps / 9) * std::sin(wt); }
inline const double stokes_amplitude = std::hypot(1 + eps, eps + 2 * eps * eps / 9);
inline const double stokes_lead_deg = std::atan2(eps + 2 * eps * eps / 9, 1 + eps) * 180 / pi;

struct Case {
  int radius = 8;          // R in cells
  double half_width = 4;   // walls at +- b R from the centre (y, z; x adds the stroke)
  double reynolds = 40;    // 2 U_m R / nu; below 40 only U_m is lowered
  int settle_periods = 3;  // periods before the measured one
  double retraction = 0;   // points at radius R - retraction (cells); R stays the nominal radius
};

// The lattice parameters of a case: T = 2 pi Re R / (4 eps^2 U_m) at Re = 40 and
// U_m = max_velocity, rounded up to whole quarter periods; w = 2 pi / T; nu = w R^2 / 2 eps^2;
// U_m = Re nu / 2R (below Re = 40 only U_m is lowered); tau = 3 nu + 1/2.
struct Lattice {
  long period = 0;
  double omega = 0, nu = 0, velocity = 0, tau = 0;
};
inline Lattice lattice_of(const Case& c) {
  const double R = c.radius;
  Lattice l;
  const double min_period = 2 * pi * series_reynolds * R / (4 * eps * eps * max_velocity);
  l.period = 4 * long(std::ceil(min_period / 4));
  l.omega = 2 * pi / double(l.period);
  l.nu = l.omega * R * R / (2 * eps * eps);
  l.velocity = c.reynolds * l.nu / (2 * R);
  l.tau = 3 * l.nu + 0.5;
  return l;
}
// The thesis point density: 4000 points at R = 20 (1.26 dx^2 per point).
inline int points_of(const Case& c) { return int(std::lround(4000.0 * (c.radius / 20.0) * (c.radius / 20.0))); }

// The x in [lo, hi] where the increasing function f reaches target (Boost's bisection to
// 50 bits, the midpoint of its last bracket); throws if target is outside [f(lo), f(hi)].
template <class F>
double solve_increasing(F f, double target, double lo, double hi) {
  const auto [a, b] = boost::math::tools::bisect([&](double x) { return f(x) - target; }, lo, hi,
                                                 boost::math::tools::eps_tolerance<double>(50));
  return 0.5 * (a + b);
}

struct Fit {
  double amplitude = NAN, lead_deg = NAN;  // C_D = A cos(wt + lead)
};

// Over whole periods: a = 2/N sum C cos wt, b = 2/N sum C sin wt; A = hypot(a, b),
// lead = atan2(-b, a).
inline Fit fourier_fit(const std::vector<double>& cd, const std::vector<double>& wt) {
  double a = 0, b = 0;
  for (std::size_t k = 0; k < cd.size(); ++k) {
    a += cd[k] * std::cos(wt[k]);
    b += cd[k] * std::sin(wt[k]);
  }
  a *= 2.0 / double(cd.size());
  b *= 2.0 / double(cd.size());
  return {std::hypot(a, b), std::atan2(-b, a) * 180 / pi};
}

struct Result {
  Case c;
  long period = 0, steps = 0, cells = 0;
  int points = 0;
  double velocity = 0, tau = 0, nu = 0;
  Fit fit, fit_rigid, fit_previous;  // eq. 97; with rho V_s dU/dt; the period before
  double internal_ratio = NAN;       // |d/dt sum rho u| at w over rho V_s w U_m
  double max_slip = 0;               // max over the last period of RMS |U(X) - U| / U_m
  double ib_per_step = 0, fluid_per_step = 0, seconds = 0;
  std::vector<double> phase, cd, cd_rigid;  // the last period, phase = t/T in [0, 1)
};

inline Result run(const Case& c) {
  Stopwatch clock;
  Result r;
  r.c = c;
  const double R = c.radius;
  const Lattice lattice = lattice_of(c);
  r.period = lattice.period;
  const double omega = lattice.omega;
  r.nu = lattice.nu;
  r.velocity = lattice.velocity;
  r.tau = lattice.tau;
  const double stroke = r.velocity / omega;

  flow::FluidSetup s;
  const int ny = 2 * int(std::ceil(c.half_width * R));
  s.extent = {ny + 2 * int(std::ceil(stroke)), ny, ny};
  s.collision = lbm::Collision::mrt;
  s.params.mrt_magic = true;
  s.params.tau = r.tau;
  s.forcing = lbm::Forcing::field;
  for (auto& f : s.faces) f.type = boundary::Type::bounce_back;
  flow::Fluid fluid(s);
  fluid.initialize_uniform(1.0, {0, 0, 0});
  r.cells = s.extent.cells();

  const Eigen::Vector3d centre(0.5 * (s.extent.nx - 1), 0.5 * (ny - 1), 0.5 * (ny - 1));
  r.points = points_of(c);
  ibm::Coupling coupling(fluid);
  const auto b = coupling.add_body(ibm::sphere_points("sphere", r.points, R - c.retraction, centre));
  const ibm::RigidTranslation rigid(coupling.body(b), centre);
  const ibm::OscillatingTranslation motion{r.velocity, omega, Eigen::Vector3d::UnitX()};

  // Samples n = 0..last + 1 at t = t0 + n (C_D needs the momentum at n +- 1).
  const long t0 = -r.period / 4;
  const long last = r.period / 4 + (c.settle_periods + 1) * r.period;
  r.steps = last + 2;
  std::vector<double> force(std::size_t(last + 2)), momentum(std::size_t(last + 2));
  double ib_seconds = 0, fluid_seconds = 0;
  Eigen::Matrix3Xd at_points;
  for (long n = 0; n <= last + 1; ++n) {
    const double t = double(t0 + n);
    const Eigen::Vector3d x = centre + motion.displacement(t);
    Stopwatch ib;
    rigid.place(coupling.body(b), x, motion.velocity(t));
    coupling.compute_forces();  // Fig. 2.7: U* -> F (eq. 65-67); prescribed motion: no update
    coupling.spread_forces();   // -> f (eq. 62)
    ib_seconds += ib.seconds();
    force[std::size_t(n)] = coupling.force_on_fluid(b).x();
    // rho u^n = sum c f^n + F^n / 2: after the spread, before the step.
    momentum[std::size_t(n)] = ibm::fluid_momentum_inside_sphere(fluid, x, R).x();
    if (n > last - r.period) {
      coupling.interpolate_fluid_velocity(b, at_points);
      const double slip = std::sqrt((at_points - coupling.body(b).velocity).colwise().squaredNorm().mean());
      r.max_slip = std::max(r.max_slip, slip / r.velocity);
    }
    Stopwatch fl;
    fluid.step();
    fluid_seconds += fl.seconds();
  }
  r.ib_per_step = ib_seconds / double(r.steps);
  r.fluid_per_step = fluid_seconds / double(r.steps);

  // eq. 97 in C_D units, d/dt by central differences; a window of one period.
  const double unit = 6 * pi * r.nu * r.velocity * R;  // 6 pi rho nu U_m R, rho = 1
  const double volume = 4.0 / 3.0 * pi * R * R * R;
  std::vector<double> internal;
  const auto window = [&](long first, std::vector<double>& cd, std::vector<double>& cd_rigid, std::vector<double>& wt) {
    internal.clear();
    for (long n = first; n < first + r.period; ++n) {
      const double t = double(t0 + n);
      const double dPdt = 0.5 * (momentum[std::size_t(n + 1)] - momentum[std::size_t(n - 1)]);
      cd.push_back((force[std::size_t(n)] - dPdt) / unit);
      cd_rigid.push_back((force[std::size_t(n)] - volume * motion.acceleration(t).x()) / unit);
      internal.push_back(dPdt / (volume * omega * r.velocity));
      wt.push_back(omega * t);
    }
  };
  std::vector<double> prev, prev_rigid, prev_wt, wt;
  window(last - 2 * r.period + 1, prev, prev_rigid, prev_wt);
  window(last - r.period + 1, r.cd, r.cd_rigid, wt);
  r.fit = fourier_fit(r.cd, wt);
  r.fit_rigid = fourier_fit(r.cd_rigid, wt);
  r.fit_previous = fourier_fit(prev, prev_wt);
  r.internal_ratio = fourier_fit(internal, wt).amplitude;
  for (double w : wt) r.phase.push_back(w / (2 * pi) - std::floor(w / (2 * pi)));
  r.seconds = clock.seconds();
  return r;
}

}  // namespace biofsi::validation::sphere
