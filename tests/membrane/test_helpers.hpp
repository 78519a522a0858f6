#pragma once
// Shared by the membrane tests: random perturbations and central-difference gradients.
#include <random>

#include <Eigen/Core>

#include "membrane/energy_term.hpp"

namespace biofsi::membrane::test_support {

// Every vertex moved by a uniform random vector in [-amplitude, amplitude]^3.
inline Eigen::Matrix3Xd perturbed(const Eigen::Matrix3Xd& x, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Eigen::Matrix3Xd y = x;
  for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] += u(rng);
  return y;
}

// -dE/dx by central differences with step h (one column per vertex).
template <class Energy>
Eigen::Matrix3Xd finite_difference_forces(const Energy& energy, const Eigen::Matrix3Xd& x, double h) {
  Eigen::Matrix3Xd forces(3, x.cols()), y = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double saved = y.data()[i];
    y.data()[i] = saved + h;
    const double up = energy(y);
    y.data()[i] = saved - h;
    const double down = energy(y);
    y.data()[i] = saved;
    forces.data()[i] = -(up - down) / (2.0 * h);
  }
  return forces;
}

inline Eigen::Matrix3Xd forces_of(const EnergyTerm& term, const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  term.add_forces(x, f);
  return f;
}

// The Hessian d2E/dx2 by central differences of the forces (step h), and its absolute row
// sums per vertex: the largest over the vertex's three rows (what add_stiffness_bound bounds).
inline Eigen::MatrixXd finite_difference_hessian(const EnergyTerm& term, const Eigen::Matrix3Xd& x, double h) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd H(n, n);
  Eigen::Matrix3Xd y = x;
  for (Eigen::Index c = 0; c < n; ++c) {
    const double saved = y.data()[c];
    y.data()[c] = saved + h;
    const Eigen::Matrix3Xd up = forces_of(term, y);
    y.data()[c] = saved - h;
    const Eigen::Matrix3Xd down = forces_of(term, y);
    y.data()[c] = saved;
    const Eigen::Matrix3Xd difference = up - down;
    H.col(c) = -Eigen::Map<const Eigen::VectorXd>(difference.data(), n) / (2 * h);
  }
  return H;
}

inline Eigen::VectorXd vertex_row_sums(const Eigen::MatrixXd& H) {
  Eigen::VectorXd rows(H.rows() / 3);
  for (Eigen::Index i = 0; i < rows.size(); ++i) rows[i] = H.middleRows(3 * i, 3).cwiseAbs().rowwise().sum().maxCoeff();
  return rows;
}

}  // namespace biofsi::membrane::test_support
