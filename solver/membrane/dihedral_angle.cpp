#include "membrane/dihedral_angle.hpp"

#include <cmath>

namespace biofsi::membrane {

double dihedral_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d) {
  const Eigen::Vector3d b1 = b - a, b2 = c - b, b3 = d - c;
  const Eigen::Vector3d m = b1.cross(b2), n = b2.cross(b3);
  return std::atan2(-b2.norm() * b1.dot(n), -m.dot(n));
}

DihedralAngle dihedral_angle_with_gradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                           const Eigen::Vector3d& d) {
  const Eigen::Vector3d b1 = b - a, b2 = c - b, b3 = d - c;
  const Eigen::Vector3d m = b1.cross(b2), n = b2.cross(b3);
  const double length = b2.norm(), length2 = b2.squaredNorm();
  DihedralAngle result;
  const double along = -m.dot(n), across = -length * b1.dot(n), norm = std::sqrt(m.squaredNorm() * n.squaredNorm());
  result.cos_theta = norm > 0.0 ? along / norm : 1.0;
  result.sin_theta = norm > 0.0 ? across / norm : 0.0;
  const Eigen::Vector3d ga = -length / m.squaredNorm() * m;
  const Eigen::Vector3d gd = length / n.squaredNorm() * n;
  const double s1 = b1.dot(b2) / length2, s3 = b3.dot(b2) / length2;
  result.gradient = {ga, s3 * gd - (1.0 + s1) * ga, s1 * ga - (1.0 + s3) * gd, gd};
  return result;
}

}  // namespace biofsi::membrane
