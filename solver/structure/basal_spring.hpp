#pragma once
// The nonlinear rotational spring of Resnick (Biophys. J. 109:18-25, 2015)
// that models the cilium basal body (thesis section 2.5, eq. 76 and 104).
//
// Eq. 76/104 as printed equates d2X/ds2 (a vector) with k dX/ds + alpha (dX/ds)^2
// and is dimensionally broken (INTERPRETATIONS.md: Cilium: basal spring as a moment
// balance). What it means physically is a
// MOMENT balance at the base:
//
//     K_b kappa(0) = M(theta),   M(theta) = k theta + alpha theta |theta|
//
// theta is the basal rotation: the angle between the first segment tangent and
// the wall normal, measured in the plane spanned by the two (so the condition
// works for any deflection direction in 3D). The quadratic term takes the sign
// of theta so that M is odd (a rotation to either side is resisted alike).
//
// Units. Resnick gives k = 4.6e-12 "N/rad" and alpha = -1e-10 "N/rad^2"
// (thesis Table 4.1). "N/rad" is not a torque unit, so two readings exist:
//  * MomentPerRadian: k in N m/rad, alpha in N m/rad^2, M = k theta + alpha theta|theta|.
//    With the thesis values k L / K_b = 4.6e-12 * 6e-6 / 1.5e-23 ~ 1.8e6: the base is
//    then effectively clamped, contradicting the +-14.2 deg basal rotation reported.
//  * ForceAtLength: "N/rad" read as a force per radian acting at the cilium length L,
//    M = L (k theta + alpha theta|theta|). Then k L^2 / K_b ~ 11 (L = 6 um): a compliant
//    base whose rotation is a sizeable fraction of the tip angle, as the thesis reports.
// Which reading reproduces the thesis is for the chapter-4 reproduction to show; both
// are offered so the comparison can be made.
//
// Caution (measured from the formula, not a model choice): with alpha/k = -21.7 /rad
// the literal Resnick values make M(theta) peak at theta = k/(2|alpha|) = 0.023 rad
// (1.3 deg) and change sign at 0.046 rad (2.6 deg), in either reading. Beyond that the
// "spring" pushes the cilium further over. is_restoring() reports where that happens.

#include <array>

#include "core/enum_names.hpp"

namespace biofsi::structure {

enum class SpringUnits {
  MomentPerRadian,  // M = k theta + alpha theta|theta|,       k [N m/rad]
  ForceAtLength,    // M = L (k theta + alpha theta|theta|),   k [N/rad]
};
constexpr std::array<core::Named<SpringUnits>, 2> enum_table(SpringUnits) {
  return {{{SpringUnits::ForceAtLength, "force_at_length"}, {SpringUnits::MomentPerRadian, "moment_per_radian"}}};
}
using core::to_string;

struct BasalSpring {
  double k = 0.0;      // linear constant
  double alpha = 0.0;  // quadratic constant (its term takes the sign of theta)
  SpringUnits units = SpringUnits::MomentPerRadian;

  // Spring moment M(theta) [N m] for a cilium of length `length` (used by ForceAtLength).
  double moment(double theta, double length) const { return theta * moment_per_angle(theta, length); }
  // M(theta) / theta = lever (k + alpha |theta|), smooth through theta = 0.
  double moment_per_angle(double theta, double length) const;
  // dM/dtheta at theta [N m/rad].
  double stiffness(double theta, double length) const;
  // Stored energy U(theta) = integral_0^theta M dtheta' [J] (>= 0 only while restoring).
  double energy(double theta, double length) const;
  // True where the spring still resists the rotation: M(theta) theta > 0.
  bool is_restoring(double theta, double length) const;

private:
  double lever(double length) const { return units == SpringUnits::ForceAtLength ? length : 1.0; }
};

}  // namespace biofsi::structure
