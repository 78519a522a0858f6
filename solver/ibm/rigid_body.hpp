#pragma once
// Rigid bodies with prescribed motion: the sphere of thesis 3.3 (Saff &
// Kuijlaars points, prescribed oscillating translation) and the momentum of
// the fluid inside it (the internal-mass term of eq. 97).
#include <string>

#include <Eigen/Core>

#include "flow/fluid.hpp"
#include "ibm/points.hpp"

namespace biofsi::ibm {

// n >= 2 points on the unit sphere by the generalised spiral of Saff &
// Kuijlaars (1997): h_k = -1 + 2(k-1)/(n-1), theta_k = acos(h_k),
// phi_k = phi_{k-1} + 3.6/sqrt(n) / sqrt(1 - h_k^2) (mod 2 pi), phi_1 = phi_n = 0.
Eigen::Matrix3Xd saff_kuijlaars_sphere(int n);

// A spherical shell of radius R (cells) around center: every point carries the
// volume dV = (4 pi R^2 / n) dx, its share of the surface times one cell.
LagrangianPoints sphere_points(const std::string& name, int n, double radius, const Eigen::Vector3d& center,
                               double h = 1.0);

// A rigid point set moved by translation: X = center + offset, U = velocity.
class RigidTranslation {
public:
  RigidTranslation(const LagrangianPoints& points, const Eigen::Vector3d& center);
  void place(LagrangianPoints& points, const Eigen::Vector3d& center, const Eigen::Vector3d& velocity) const;

private:
  Eigen::Matrix3Xd offsets_;
};

// U(t) = U_m cos(omega t) e, displacement (U_m / omega) sin(omega t) e.
struct OscillatingTranslation {
  double velocity_amplitude = 0;  // U_m
  double omega = 0;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d velocity(double t) const;
  Eigen::Vector3d displacement(double t) const;
  Eigen::Vector3d acceleration(double t) const;
};

// sum of rho u (the half-force velocity, eq. 19) over the cells whose nodes lie
// within radius of center (dx^3 = 1), visiting only the bounding box.
Eigen::Vector3d fluid_momentum_inside_sphere(const flow::Fluid& fluid, const Eigen::Vector3d& center, double radius);

}  // namespace biofsi::ibm
