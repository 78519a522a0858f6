#pragma once
// The chapter-4 channel without its cilium (the studies' 1 x 1 x nz reference column)
// run against the exact Womersley solution: shared by validate_womersley and the tau
// study (validate_cilium_tau). See womersley/check.cpp for the solution and the measures.
#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/wall_shear.hpp"
#include "cilium/channel.hpp"
#include "summary.hpp"

namespace biofsi::validation::womersley {

using cd = std::complex<double>;

inline double exact(double z, double t, double A, double w, double nu, double D) {
  const cd k = std::sqrt(cd(0, w / nu));
  const cd U = A / cd(0, w) * (1.0 - std::cosh(k * (z - D / 2)) / std::cosh(k * (0.5 * D)));
  return std::imag(U * std::exp(cd(0, w * t)));
}

// The exact WSS of the full channel of width D, tau_w = Im[C e^{i w t}]: C = nu U'(0).
inline cd exact_wss(double A, double w, double nu, double D) {
  const cd k = std::sqrt(cd(0, w / nu));
  return nu * A * k * std::tanh(k * (0.5 * D)) / cd(0, w);
}

struct Result {
  double error = 0, seconds = 0;
  double wss_amplitude_error = 0;                  // |R - |C|| / |C|
  double wss_phase_error_deg = 0;                  // phi - arg C
  double wss_amplitude_Pa = 0, wss_phase_deg = 0;  // the measured first harmonic
  long steps = 0;
};

// The channel's parameters: no cilium, Womersley number `womersley`, N = n cells per L.
struct Parameters {
  cilium::PhysicalParameters physical;
  cilium::Resolution resolution;
};
inline Parameters parameters(int n, double womersley, lbm::Collision collision, bool magic, double tau) {
  Parameters c;
  c.physical.with_cilium = false;
  c.physical.womersley = womersley;
  c.resolution.cells_per_length = n;
  c.resolution.tau = tau;
  c.resolution.collision = collision;
  c.resolution.mrt_magic = magic;
  return c;
}

inline Result run(int n, double womersley, lbm::Collision collision, bool magic, double tau = 2.0) {
  const Parameters c = parameters(n, womersley, collision, magic, tau);
  const cilium::PhysicalParameters& p = c.physical;
  const cilium::Resolution& r = c.resolution;
  cilium::CiliumChannel ch(p, r);
  const auto& s = ch.setup();
  const double nu = s.units.lattice_viscosity(), D = 2.0 * s.extent.nz, w = 2 * std::numbers::pi / s.period;
  const long period = long(std::lround(s.period));
  const Stopwatch clock;
  ch.steps(period);
  double num = 0, den = 0;
  double wss_sin = 0, wss_cos = 0;  // first harmonic of the WSS: a sin(w t) + b cos(w t)
  const int phases = 32;
  for (int k = 0; k < phases; ++k) {
    const long target = period + long(std::lround(k * s.period / phases));
    ch.steps(target - ch.step_count());
    // The velocity with the half force (eq. 19) is the one of time step_count().
    const double t = double(ch.step_count());
    for (int z = 0; z < s.extent.nz; ++z) {
      const double u = ch.fluid().moments(0, 0, z).u[0];
      const double e = exact(z + 0.5, t, s.drive_amplitude, w, nu, D);
      num += (u - e) * (u - e);
      den += e * e;
    }
    const double wss = analysis::wall_shear(ch.fluid(), boundary::Face::zmin).tx[0];
    wss_sin += 2.0 / phases * wss * std::sin(w * t);
    wss_cos += 2.0 / phases * wss * std::cos(w * t);
  }
  const cd C = exact_wss(s.drive_amplitude, w, nu, D);
  const double amplitude = std::hypot(wss_sin, wss_cos), phase = std::atan2(wss_cos, wss_sin);
  const double deg = 180 / std::numbers::pi;
  Result res;
  res.error = std::sqrt(num / den);
  res.seconds = clock.seconds();
  res.wss_amplitude_error = std::abs(amplitude - std::abs(C)) / std::abs(C);
  res.wss_phase_error_deg = std::remainder(phase - std::arg(C), 2 * std::numbers::pi) * deg;
  res.wss_amplitude_Pa = amplitude * s.units.scale(units::dim::pressure);
  res.wss_phase_deg = phase * deg;
  res.steps = ch.step_count();
  return res;
}

}  // namespace biofsi::validation::womersley
