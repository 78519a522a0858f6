#include "ibm/transfer.hpp"

#include "lbm/collision.hpp"

namespace biofsi::ibm {

void interpolate(const Support& s, const FieldView& u, Eigen::Matrix3Xd& out) {
  out.resize(3, s.points());
  for (Eigen::Index p = 0; p < s.points(); ++p) {
    double sum[3] = {0, 0, 0};
    for (std::size_t k = s.begin(p); k < s.end(p); ++k) {
      const auto c = std::size_t(s.cell(k));
      const double w = s.weight(k);
      for (int a = 0; a < 3; ++a) sum[a] += w * u[std::size_t(a)][c];
    }
    for (int a = 0; a < 3; ++a) out(a, p) = sum[a];
  }
}

void spread(const Support& s, const Eigen::Matrix3Xd& F, const Eigen::VectorXd& dV, const FieldRef& f) {
  for (Eigen::Index p = 0; p < s.points(); ++p) {
    const double load[3] = {F(0, p) * dV[p], F(1, p) * dV[p], F(2, p) * dV[p]};
    for (std::size_t k = s.begin(p); k < s.end(p); ++k) {
      const auto c = std::size_t(s.cell(k));
      const double w = s.weight(k);
      for (int a = 0; a < 3; ++a) f[std::size_t(a)][c] += w * load[a];
    }
  }
}

void interpolate(const Support& s, const double* u, Eigen::VectorXd& out) {
  out.resize(s.points());
  for (Eigen::Index p = 0; p < s.points(); ++p) {
    double sum = 0;
    for (std::size_t k = s.begin(p); k < s.end(p); ++k) sum += s.weight(k) * u[s.cell(k)];
    out[p] = sum;
  }
}

void spread(const Support& s, const Eigen::VectorXd& F, const Eigen::VectorXd& dV, double* f) {
  for (Eigen::Index p = 0; p < s.points(); ++p) {
    const double load = F[p] * dV[p];
    for (std::size_t k = s.begin(p); k < s.end(p); ++k) f[s.cell(k)] += s.weight(k) * load;
  }
}

namespace {

// sum_k w_k g(cell_k) for every point, g returning the cell's velocity and density.
template <class CellVelocity>
void interpolate_cells(const Support& s, Eigen::Matrix3Xd& velocity, Eigen::VectorXd* density,
                       CellVelocity cell_velocity) {
  velocity.resize(3, s.points());
  if (density) density->resize(s.points());
  for (Eigen::Index p = 0; p < s.points(); ++p) {
    double u[3] = {0, 0, 0}, rho = 0;
    for (std::size_t k = s.begin(p); k < s.end(p); ++k) {
      const lbm::CellMoments m = cell_velocity(s.cell(k));
      const double w = s.weight(k);
      for (int a = 0; a < 3; ++a) u[a] += w * m.u[a];
      rho += w * m.rho;
    }
    for (int a = 0; a < 3; ++a) velocity(a, p) = u[a];
    if (density) (*density)[p] = rho;
  }
}

}  // namespace

void interpolate_unforced(const flow::Fluid& fluid, const Support& s, Eigen::Matrix3Xd& velocity,
                          Eigen::VectorXd& density) {
  const auto& st = fluid.storage();
  const int parity = int(fluid.time() % 2);
  interpolate_cells(s, velocity, &density, [&](std::ptrdiff_t n) {
    lattice::Populations f;
    for (int i = 0; i < lattice::Q; ++i) f[std::size_t(i)] = st.at(st.incoming_index(n, i, parity));
    return lbm::cell_moments<false>(f.data(), nullptr);
  });
}

void interpolate_velocity(const flow::Fluid& fluid, const Support& s, Eigen::Matrix3Xd& velocity) {
  const auto& st = fluid.storage();
  const int parity = int(fluid.time() % 2);
  const lbm::Forcing mode = fluid.setup().forcing;
  const auto& uniform = fluid.setup().params.force;
  interpolate_cells(s, velocity, nullptr, [&](std::ptrdiff_t n) {
    lattice::Populations f;
    for (int i = 0; i < lattice::Q; ++i) f[std::size_t(i)] = st.at(st.incoming_index(n, i, parity));
    if (mode == lbm::Forcing::none) return lbm::cell_moments<false>(f.data(), nullptr);
    double F[3] = {uniform[0], uniform[1], uniform[2]};
    if (mode == lbm::Forcing::field)
      for (int a = 0; a < 3; ++a) F[a] += fluid.force_field(a)[std::size_t(n)];  // field + uniform part
    return lbm::cell_moments<true>(f.data(), F);
  });
}

}  // namespace biofsi::ibm
