#pragma once
// A set of Lagrangian points: one immersed body as the IB sees it (thesis 2.3,
// upper-case variables). Lattice units: dx = dt = 1.
#include <string>

#include <Eigen/Core>

namespace biofsi::ibm {

struct LagrangianPoints {
  std::string name;           // for messages and reports
  double h = 1.0;             // delta width of this body (eq. 74), cells
  Eigen::Matrix3Xd position;  // X
  Eigen::Matrix3Xd velocity;  // desired velocity U(X) (eq. 64), set by the body's dynamics
  // Volume that each point stands for, dV (eq. 62 writes Delta s): a surface
  // point of area dA carries dA dx, a filament point of length ds carries
  // ds dx^2 (eq. 67; INTERPRETATIONS.md: IB: Tao's lambda). f = sum F dV delta, so F is a
  // force per volume.
  Eigen::VectorXd volume;
  // Written by the coupling each step:
  Eigen::Matrix3Xd force;  // F(X), force density the body exerts on the fluid (eq. 66)
  // U*(X), the interpolated unforced velocity (eq. 65) plus the coupling's half
  // background force g/2rho: the velocity without the IB force.
  Eigen::Matrix3Xd unforced;
  Eigen::VectorXd density;  // rho(X), interpolated like U*
  Eigen::VectorXd lambda;   // Tao's correction (eq. 67); 1 when it is switched off

  LagrangianPoints() = default;
  LagrangianPoints(std::string name, Eigen::Matrix3Xd position, Eigen::VectorXd volume, double h = 1.0);
  Eigen::Index size() const { return position.cols(); }
  // Sizes agree, volumes positive, h >= 1; throws std::invalid_argument naming the body.
  void check() const;
  // Sum_n F_n dV_n: the total force this body exerts on the fluid.
  Eigen::Vector3d total_force() const;
};

}  // namespace biofsi::ibm
