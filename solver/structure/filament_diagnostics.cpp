// Filament::diagnostics(): geometry, curvature and energies of the current state.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "structure/filament.hpp"

namespace biofsi::structure {

namespace {

double sign_of(double v) { return v < 0 ? -1.0 : 1.0; }

// Energy whose negative gradient is the tension force of eq. 52-54 on one segment:
// force K_s (lambda - 1) lambda t  =>  e(lambda) = K_s ds (lambda^3/3 - lambda^2/2 + 1/6).
double segment_stretch_energy(double ks, double ds, double lambda) {
  return ks * ds * (lambda * lambda * lambda / 3.0 - lambda * lambda / 2.0 + 1.0 / 6.0);
}

}  // namespace

FilamentDiagnostics Filament::diagnostics() const {
  FilamentDiagnostics d;
  const int n = n_;
  const auto& x = x_;
  const Eigen::Vector3d base = x.col(0);
  d.time = time_;

  // Tip kinematics.
  d.tip_position = x.col(n);
  const Eigen::Vector3d moved = x.col(n) - x_ref_.col(n);
  d.tip_displacement_in_wall_plane = moved - moved.dot(normal_) * normal_;
  d.tip_deflection = d.tip_displacement_in_wall_plane.norm();
  d.tip_deflection_signed = d.tip_displacement_in_wall_plane.dot(reference_);
  const Eigen::Vector3d r = x.col(n) - base;
  d.tip_angular_speed = binormal_.dot(r.cross(u_.col(n))) / r.squaredNorm();
  d.tip_height = r.dot(normal_);
  d.max_height = d.tip_height;
  for (int i = 0; i <= n; ++i) d.max_height = std::max(d.max_height, (x.col(i) - base).dot(normal_));

  // Basal rotation, signed by the component of the first segment along e.
  const Eigen::Vector3d first = x.col(1) - base;
  d.basal_angle = sign_of(first.dot(reference_)) * basal_angle(x);
  d.basal_angle_at_wall = sign_of(first.dot(reference_)) * basal_angle_at_wall(x);

  // Curvature: the ghost value at the base, second differences inside, 0 at the free tip.
  d.curvature.assign(n + 1, 0.0);
  d.curvature_magnitude.assign(n + 1, 0.0);
  const Eigen::Vector3d base_kappa = base_curvature_vector(x);
  double bending_sum = 0.0;  // sum_i w_i |C_i|^2 with C = ds^2 X_ss
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d kappa =
        i == 0 ? base_kappa : Eigen::Vector3d((x.col(i + 1) - 2.0 * x.col(i) + x.col(i - 1)) / (ds_ * ds_));
    const Eigen::Vector3d tangent = i == 0 ? first : Eigen::Vector3d(x.col(i + 1) - x.col(i - 1));
    d.curvature_magnitude[i] = kappa.norm();
    d.curvature[i] = sign_of(binormal_.dot(tangent.cross(kappa))) * kappa.norm();
    if (i > 0) bending_sum += kappa.squaredNorm();
  }
  // The clamped ghost stores energy in C_0 with weight 1/2 (its force is that energy's
  // gradient); the spring's is U(theta); the hinge has none.
  if (p_.base == BaseCondition::Clamped) bending_sum += 0.5 * base_kappa.squaredNorm();
  d.bending_energy = 0.5 * p_.bending * bending_sum * ds_;
  const auto peak = std::max_element(d.curvature_magnitude.begin(), d.curvature_magnitude.end());
  d.max_curvature = *peak;
  d.max_curvature_location = static_cast<double>(std::distance(d.curvature_magnitude.begin(), peak)) / n;

  // Stretch and the energies.
  for (int j = 0; j < n; ++j) {
    const double lambda = (x.col(j + 1) - x.col(j)).norm() / ds_;
    d.max_stretch = std::max(d.max_stretch, std::abs(lambda - 1.0));
    d.stretching_energy += segment_stretch_energy(p_.stretching, ds_, lambda);
  }
  if (p_.base == BaseCondition::RotationalSpring)
    d.spring_energy =
        p_.spring.energy(p_.spring_angle == SpringAngle::AtWall ? basal_angle_at_wall(x) : basal_angle(x), p_.length);
  for (int i = 1; i <= n; ++i)
    d.kinetic_energy += 0.5 * p_.excess_linear_density * lumped_length(i) * u_.col(i).squaredNorm();
  return d;
}

double Filament::constant_force_potential() const {
  double e = 0.0;
  for (int i = 0; i <= n_; ++i) e -= lumped_length(i) * f_ext_.col(i).dot(x_.col(i));
  return e;
}

}  // namespace biofsi::structure
