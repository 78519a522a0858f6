#include "ibm/points.hpp"

#include <stdexcept>

namespace biofsi::ibm {

LagrangianPoints::LagrangianPoints(std::string name_, Eigen::Matrix3Xd position_, Eigen::VectorXd volume_, double h_)
    : name(std::move(name_)), h(h_), position(std::move(position_)),
      velocity(Eigen::Matrix3Xd::Zero(3, position.cols())), volume(std::move(volume_)),
      force(Eigen::Matrix3Xd::Zero(3, position.cols())), unforced(Eigen::Matrix3Xd::Zero(3, position.cols())),
      density(Eigen::VectorXd::Ones(position.cols())), lambda(Eigen::VectorXd::Ones(position.cols())) {
  check();
}

void LagrangianPoints::check() const {
  const auto n = size();
  const auto bad = [&](const std::string& what) {
    throw std::invalid_argument("immersed body '" + name + "': " + what);
  };
  if (n == 0) bad("has no points");
  if (velocity.cols() != n || volume.size() != n || force.cols() != n || unforced.cols() != n || density.size() != n ||
      lambda.size() != n)
    bad("position has " + std::to_string(n) +
        " points but velocity/volume/force/unforced/density/lambda differ in size");
  if (!(h >= 1.0)) bad("delta width h = " + std::to_string(h) + " must be >= 1 cell");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(volume[i] > 0.0))
      bad("point " + std::to_string(i) + " has volume " + std::to_string(volume[i]) + " (must be > 0)");
  if (!position.allFinite()) bad("a position is not finite");
}

Eigen::Vector3d LagrangianPoints::total_force() const { return force * volume; }

}  // namespace biofsi::ibm
