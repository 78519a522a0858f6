#include "ibm/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace biofsi::ibm {

Eigen::Matrix3Xd saff_kuijlaars_sphere(int n) {
  if (n < 2) throw std::invalid_argument("sphere points n = " + std::to_string(n) + " must be >= 2");
  Eigen::Matrix3Xd X(3, n);
  double phi = 0;
  for (int k = 1; k <= n; ++k) {
    const double hk = -1.0 + 2.0 * (k - 1) / (n - 1);
    const double theta = std::acos(std::clamp(hk, -1.0, 1.0));
    if (k == 1 || k == n)
      phi = 0;
    else
      phi = std::fmod(phi + 3.6 / std::sqrt(double(n)) / std::sqrt(1.0 - hk * hk), 2 * std::numbers::pi);
    X.col(k - 1) << std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta);
  }
  return X;
}

LagrangianPoints sphere_points(const std::string& name, int n, double radius, const Eigen::Vector3d& center, double h) {
  if (!(radius > 0)) throw std::invalid_argument("sphere radius " + std::to_string(radius) + " must be > 0");
  Eigen::Matrix3Xd X = radius * saff_kuijlaars_sphere(n);
  X.colwise() += center;
  const double dV = 4 * std::numbers::pi * radius * radius / n;  // times dx = 1
  return LagrangianPoints(name, std::move(X), Eigen::VectorXd::Constant(n, dV), h);
}

RigidTranslation::RigidTranslation(const LagrangianPoints& points, const Eigen::Vector3d& center)
    : offsets_(points.position.colwise() - center) {}

void RigidTranslation::place(LagrangianPoints& points, const Eigen::Vector3d& center,
                             const Eigen::Vector3d& velocity) const {
  if (points.size() != offsets_.cols())
    throw std::invalid_argument("rigid body '" + points.name + "' has " + std::to_string(points.size()) +
                                " points, its shape " + std::to_string(offsets_.cols()));
  points.position = offsets_.colwise() + center;
  points.velocity.colwise() = velocity;
}

Eigen::Vector3d OscillatingTranslation::velocity(double t) const {
  return velocity_amplitude * std::cos(omega * t) * direction;
}
Eigen::Vector3d OscillatingTranslation::displacement(double t) const {
  return velocity_amplitude / omega * std::sin(omega * t) * direction;
}
Eigen::Vector3d OscillatingTranslation::acceleration(double t) const {
  return -velocity_amplitude * omega * std::sin(omega * t) * direction;
}

Eigen::Vector3d fluid_momentum_inside_sphere(const flow::Fluid& fluid, const Eigen::Vector3d& center, double radius) {
  const auto& e = fluid.extent();
  const int n[3] = {e.nx, e.ny, e.nz};
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, int(std::ceil(center[a] - radius)));
    hi[a] = std::min(n[a] - 1, int(std::floor(center[a] + radius)));
  }
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        if ((Eigen::Vector3d(x, y, z) - center).squaredNorm() > radius * radius) continue;
        const auto m = fluid.moments(x, y, z);
        p += m.rho * Eigen::Vector3d(m.u[0], m.u[1], m.u[2]);
      }
  return p;
}

}  // namespace biofsi::ibm
