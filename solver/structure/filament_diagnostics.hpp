#pragma once
// What one asks of a filament state (Filament::diagnostics()). Signs: positive angles
// and curvatures turn from the wall normal n towards the reference direction e, i.e.
// about the binormal b = n x e (the "deflection plane" is spanned by n and e).
#include <vector>

#include <Eigen/Core>

namespace biofsi::structure {

struct FilamentDiagnostics {
  double time = 0.0;
  Eigen::Vector3d tip_position = Eigen::Vector3d::Zero();
  // Tip displacement from its reference (initial) position, projected on the wall plane.
  Eigen::Vector3d tip_displacement_in_wall_plane = Eigen::Vector3d::Zero();
  double tip_deflection = 0.0;         // |tip_displacement_in_wall_plane|
  double tip_deflection_signed = 0.0;  // its component along e
  // Angular velocity of the tip about the base, b . (r x v) / |r|^2 [rad/s], r = X_N - X_0.
  double tip_angular_speed = 0.0;
  double tip_height = 0.0;  // (X_N - X_0) . n
  double max_height = 0.0;  // max_i (X_i - X_0) . n (equals tip_height unless the tip curls)
  // Basal rotation theta: angle between the first segment and n, with the sign of its
  // component along e (its magnitude is the 3D angle, whatever the deflection direction).
  double basal_angle = 0.0;
  // The same for the tangent at s = 0 through the ghost point (Filament::basal_angle_at_wall).
  double basal_angle_at_wall = 0.0;
  // Discrete curvature at every point i = 0..N: magnitude |X_ss| (interior: the second
  // difference; base: the ghost-point value the boundary condition imposes; tip: 0)
  // and signed with b . (tangent x X_ss).
  std::vector<double> curvature;            // signed
  std::vector<double> curvature_magnitude;  // unsigned
  double max_curvature = 0.0;               // max of curvature_magnitude
  double max_curvature_location = 0.0;      // its s / L (the "MTS" location)
  double max_stretch = 0.0;                 // max_j | |X_{j+1} - X_j| / ds - 1 |
  double bending_energy = 0.0;              // K_b/2 sum w kappa^2 ds
  double stretching_energy = 0.0;           // the energy whose gradient is eq. 52-54
  double spring_energy = 0.0;               // U(theta) of the basal spring
  double kinetic_energy = 0.0;              // rho_d/2 sum w |U|^2 ds
  double elastic_energy() const { return bending_energy + stretching_energy + spring_energy; }
};

}  // namespace biofsi::structure
