#pragma once
// A plain, obviously-correct lattice Boltzmann step for the tests: two
// lattices, natural storage, periodic x/y, z periodic or half-way bounce-back
// walls, and a collision written from the definitions with Eigen (numerical
// M^-1, m^eq = M f^eq, source = M Fbar, power-law tau by bisection).
// Every fast variant must reproduce it to round-off.
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "lattice/equilibrium.hpp"
#include "lattice/mrt.hpp"
#include "lbm/model.hpp"

namespace biofsi::reference {

using lattice::c;
using lattice::Q;

struct ReferenceFluid {
  int nx, ny, nz;
  bool walls_z;  // half-way bounce-back at z = -1/2 and z = nz - 1/2
  lbm::Collision collision;
  lbm::Forcing forcing;
  lbm::Viscosity viscosity;
  lbm::CollisionParams p;
  std::vector<double> f;      // [cell][i]
  std::vector<double> force;  // [cell][3] (field)

  long cell(int x, int y, int z) const { return (long(z) * ny + y) * nx + x; }

  double tau_of(const double* fi, double rho, const Eigen::Vector3d& u, const Eigen::Vector3d& F) const {
    if (viscosity == lbm::Viscosity::newtonian) return p.tau;
    Eigen::Matrix3d Pi = Eigen::Matrix3d::Zero();
    for (int i = 0; i < Q; ++i) {
      const Eigen::Vector3d ci(c[i][0], c[i][1], c[i][2]);
      Pi += ci * ci.transpose() * (fi[i] - lattice::equilibrium(i, rho, {u[0], u[1], u[2]}));
    }
    Pi += 0.5 * (u * F.transpose() + F * u.transpose());
    Pi -= Pi.trace() / 3.0 * Eigen::Matrix3d::Identity();
    const double P = std::sqrt(2.0 * (Pi.array() * Pi.array()).sum()) / (2.0 * rho / 3.0);
    const auto& pl = p.power_law;
    // gammadot * (1/2 + 3 m gammadot^(n-1)) = P, bisection on gammadot in [0, 2P].
    double lo = 0, hi = 2 * P;
    for (int k = 0; k < 200 && P > 0; ++k) {
      const double g = 0.5 * (lo + hi);
      (g * (0.5 + 3 * pl.m * std::pow(g, pl.n - 1)) > P ? hi : lo) = g;
    }
    const double g = 0.5 * (lo + hi);
    const double tau = P > 0 ? P / g : (pl.n < 1 ? pl.tau_max : pl.tau_min);
    return std::clamp(tau, pl.tau_min, pl.tau_max);
  }

  void collide(double* fi, const Eigen::Vector3d& F) const {
    double rho = 0;
    Eigen::Vector3d j = Eigen::Vector3d::Zero();
    for (int i = 0; i < Q; ++i) {
      rho += fi[i];
      j += fi[i] * Eigen::Vector3d(c[i][0], c[i][1], c[i][2]);
    }
    const Eigen::Vector3d u = (j + 0.5 * F) / rho;
    const double tau = tau_of(fi, rho, u, F);
    Eigen::Matrix<double, Q, 1> feq, fbar, fv;
    for (int i = 0; i < Q; ++i) {
      const Eigen::Vector3d ci(c[i][0], c[i][1], c[i][2]);
      feq[i] = lattice::equilibrium(i, rho, {u[0], u[1], u[2]});
      fbar[i] = lattice::w[i] * ((ci - u) * 3.0 + ci * (9.0 * ci.dot(u))).dot(F);
      fv[i] = fi[i];
    }
    Eigen::Matrix<double, Q, 1> out;
    switch (collision) {  // one case per model of lbm/model.hpp, from its equations
    case lbm::Collision::bgk:
      out = fv - (fv - feq) / tau + (1 - 0.5 / tau) * fbar;
      break;
    case lbm::Collision::mrt: {
      Eigen::Matrix<double, Q, Q> M;
      for (int r = 0; r < Q; ++r)
        for (int i = 0; i < Q; ++i) M(r, i) = lattice::M[r][i];
      const double s_nu = 1 / tau;
      const double s_q = p.mrt_magic ? lattice::MrtRates::magic_s_q(tau) : p.mrt.s_q;
      const double s_m = p.mrt_magic ? s_q : p.mrt.s_m;
      Eigen::Matrix<double, Q, 1> s;
      s << 1, p.mrt.s_e, p.mrt.s_eps, 1, s_q, 1, s_q, 1, s_q, s_nu, p.mrt.s_pi, s_nu, p.mrt.s_pi, s_nu, s_nu, s_nu, s_m,
          s_m, s_m;
      const auto S = s.asDiagonal();
      const Eigen::Matrix<double, Q, Q> I = Eigen::Matrix<double, Q, Q>::Identity();
      const Eigen::Matrix<double, Q, 1> m = M * fv, meq = M * feq, src = M * fbar;
      out = M.inverse() * (m - S * (m - meq) + (I - 0.5 * Eigen::Matrix<double, Q, Q>(S)) * src);
      break;
    }
    }
    for (int i = 0; i < Q; ++i) fi[i] = out[i];
  }

  void step() {
    std::vector<double> post = f;
    for (long n = 0; n < long(nx) * ny * nz; ++n) {
      Eigen::Vector3d F = Eigen::Vector3d::Zero();
      if (forcing == lbm::Forcing::uniform) F = {p.force[0], p.force[1], p.force[2]};
      if (forcing == lbm::Forcing::field)  // the field plus the uniform part (flow/fluid.hpp)
        F = {force[3 * n] + p.force[0], force[3 * n + 1] + p.force[1], force[3 * n + 2] + p.force[2]};
      collide(&post[n * Q], F);
    }
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x)
          for (int i = 0; i < Q; ++i) {
            const int sx = (x - c[i][0] + nx) % nx, sy = (y - c[i][1] + ny) % ny;
            int sz = z - c[i][2];
            double value;
            if (walls_z && (sz < 0 || sz >= nz))
              value = post[cell(x, y, z) * Q + lattice::opposite[i]];  // eq. 27
            else
              value = post[cell(sx, sy, (sz + nz) % nz) * Q + i];
            f[cell(x, y, z) * Q + i] = value;
          }
  }
};

}  // namespace biofsi::reference
