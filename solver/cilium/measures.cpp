#include "cilium/measures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace biofsi::cilium {

namespace {
double curvature_at(const std::vector<double>& k, double fraction) {
  const double pos = fraction * double(k.size() - 1);
  const auto i = std::size_t(pos);
  if (i + 1 >= k.size()) return k.back();
  const double w = pos - double(i);
  return (1 - w) * k[i] + w * k[i + 1];
}

int stretch_state(const std::vector<double>& k, double max_magnitude) {
  // Sign changes of the curvature, ignoring the near-zero values (< 5 % of the
  // maximum) where the sign is noise; the free tip (kappa = 0) is not counted.
  int changes = 0, sign = 0;
  for (double v : k) {
    if (std::abs(v) < 0.05 * max_magnitude) continue;
    const int s = v > 0 ? 1 : -1;
    if (sign != 0 && s != sign) ++changes;
    sign = s;
  }
  return 1 + changes;
}
}  // namespace

CiliumSample sample_cilium(const structure::Filament& f, double steps_per_period) {
  const auto d = f.diagnostics();
  const double L = f.parameters().length;
  CiliumSample s;
  s.tip_deflection = d.tip_deflection_signed / L;
  s.tip_angular_speed = d.tip_angular_speed * steps_per_period;
  s.height = d.max_height / L;
  s.basal_angle_deg = d.basal_angle_at_wall * 180 / std::numbers::pi;
  s.max_curvature = d.max_curvature * L;
  s.mts_location = d.max_curvature_location;
  s.curvature_a = curvature_at(d.curvature, 0.25) * L;
  s.curvature_b = curvature_at(d.curvature, 0.5) * L;
  s.curvature_c = curvature_at(d.curvature, 0.75) * L;
  s.stretch_state = stretch_state(d.curvature, d.max_curvature);
  return s;
}

double phase_lag_deg(const std::vector<double>& t, const std::vector<double>& s) {
  double a = 0, b = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double w = 2 * std::numbers::pi * t[k];
    a += s[k] * std::sin(w);
    b += s[k] * std::cos(w);
  }
  // s ~ a sin + b cos = R sin(w t + phi), phi = atan2(b, a); lag = -phi.
  return -std::atan2(b, a) * 180 / std::numbers::pi;
}

double stroke_asymmetry(const std::vector<double>& s) {
  const std::size_t n = s.size(), half = n / 2;
  double worst = 0, peak = 0;
  for (std::size_t k = 0; k < n; ++k) {
    worst = std::max(worst, std::abs(s[k] + s[(k + half) % n]));
    peak = std::max(peak, std::abs(s[k]));
  }
  return peak > 0 ? worst / peak : 0;
}

}  // namespace biofsi::cilium
