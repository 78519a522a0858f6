#include "ibm/immersed_filament.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace biofsi::ibm {

ImmersedFilament::ImmersedFilament(std::string name, structure::Filament filament, double h)
    : name_(std::move(name)), filament_(std::move(filament)), h_(h) {
  if (filament_.parameters().excess_linear_density <= 0)
    throw std::invalid_argument("immersed filament '" + name_ + "': excess_linear_density (rho_d) must be > 0 here");
  const Eigen::Index np = filament_.points();
  volume_.resize(np);
  for (Eigen::Index i = 0; i < np; ++i) volume_[i] = filament_.lumped_length(i);  // l_i dx^2, dx = 1
  drag_coefficient_.resize(np);
}

LagrangianPoints ImmersedFilament::points() const {
  LagrangianPoints p(name_, filament_.positions(), volume_, h_);
  p.velocity = filament_.velocities();
  return p;
}

void ImmersedFilament::update(LagrangianPoints& points) {
  const Eigen::Index np = filament_.points();
  if (points.size() != np || points.unforced.cols() != np || points.lambda.size() != np)
    throw std::logic_error("immersed filament '" + name_ +
                           "': update() needs the coupling's U*, rho and lambda of every point");
  for (Eigen::Index i = 0; i < np; ++i)
    drag_coefficient_[i] = 2.0 * points.lambda[i] * points.density[i] * volume_[i] / filament_.lumped_length(i);
  // A non-finite fluid velocity or density at a point is the fluid's instability reaching the
  // body, not a bad argument: said as such (the run stops unstable, exit 3).
  for (Eigen::Index i = 0; i < np; ++i)
    if (!std::isfinite(drag_coefficient_[i]) || !points.unforced.col(i).allFinite())
      throw structure::FilamentUnstable("immersed filament '" + name_ + "': the fluid's velocity or density at point " +
                                        std::to_string(i) + " is not finite (the fluid went unstable around it)");
  filament_.set_drag(drag_coefficient_, points.unforced);
  filament_.reset_drag_impulse();
  substeps_ = filament_.advance(1.0);
  const auto& impulse = filament_.drag_impulse();
  for (Eigen::Index i = 0; i < np; ++i) {
    // Force per volume on the fluid: minus the filament's gain, per dt = 1.
    points.force.col(i) = -impulse.col(i) * filament_.lumped_length(i) / volume_[i];
  }
  // The pinned base took no drag momentum: it holds the fluid still like a
  // fixed point of eq. 66 (U = 0).
  points.force.col(0) = (2.0 * points.lambda[0] * points.density[0]) * (-points.unforced.col(0));
  points.position = filament_.positions();
  points.velocity = filament_.velocities();
}

Eigen::Matrix3Xd ImmersedFilament::load(const LagrangianPoints& points) const {
  Eigen::Matrix3Xd f(3, filament_.points());
  for (Eigen::Index i = 0; i < f.cols(); ++i) f.col(i) = -points.force.col(i) * volume_[i] / filament_.lumped_length(i);
  return f;
}

void ImmersedFilament::place(const Eigen::Matrix3Xd& positions, LagrangianPoints& points) {
  filament_.set_state(positions, Eigen::Matrix3Xd::Zero(3, positions.cols()));
  points.position = positions;
  points.velocity.setZero();
}

}  // namespace biofsi::ibm
