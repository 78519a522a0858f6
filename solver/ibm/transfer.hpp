#pragma once
// Interpolation and spreading over the supports (dx = 1, so dx^3 = 1):
//
//   U(X) = sum_x u(x) delta(x - X) dx^3                      (eq. 63, 65)
//   f(x) += sum_X F(X) delta(x - X) dV                        (eq. 62)
//
// Fields are flat arrays indexed like the fluid storage (padded indices);
// only support cells are read or written. With these weights spreading is the
// exact adjoint of interpolation in the inner products sum_X (.) dV and
// sum_x (.) dx^3.
#include <array>

#include <Eigen/Core>

#include "flow/fluid.hpp"
#include "ibm/support.hpp"

namespace biofsi::ibm {

using FieldView = std::array<const double*, 3>;
using FieldRef = std::array<double*, 3>;

// out(:, p) = sum_x u(x) delta(x - X_p).
void interpolate(const Support& s, const FieldView& u, Eigen::Matrix3Xd& out);
// f(x) += sum_p F(:, p) dV_p delta(x - X_p).
void spread(const Support& s, const Eigen::Matrix3Xd& F, const Eigen::VectorXd& dV, const FieldRef& f);
// Scalar versions (Tao's lambda, densities).
void interpolate(const Support& s, const double* u, Eigen::VectorXd& out);
void spread(const Support& s, const Eigen::VectorXd& F, const Eigen::VectorXd& dV, double* f);

// U*(X) and rho(X) of the fluid's current populations, u* = sum c f / rho
// without the half force (eq. 64-65).
void interpolate_unforced(const flow::Fluid& fluid, const Support& s, Eigen::Matrix3Xd& velocity,
                          Eigen::VectorXd& density);

// U(X) of the fluid velocity with the half force, u = u* + f/(2 rho) (eq. 19):
// after spreading it measures the no-slip residual U(X) - U_desired, and it is
// the velocity an elastic body moving with the fluid would take (eq. 63).
void interpolate_velocity(const flow::Fluid& fluid, const Support& s, Eigen::Matrix3Xd& velocity);

}  // namespace biofsi::ibm
