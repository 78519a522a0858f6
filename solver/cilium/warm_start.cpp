#include "cilium/warm_start.hpp"

#include <gsl/gsl_interp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "lattice/equilibrium.hpp"

namespace biofsi::cilium {

namespace {

using lattice::cs2;
using lattice::Q;
namespace dim = units::dim;

// The lattice coordinate of the cilium's base (LatticeSetup: centre of the bottom plate,
// on the half-way wall); both boxes are measured from it.
Eigen::Vector3d base_of(const CiliumChannel& ch) {
  const auto& e = ch.setup().extent;
  return {0.5 * e.nx, 0.5 * e.ny, -0.5};
}

// One source cell's state in SI: pressure deviation, velocity, deviatoric stress, viscosity.
struct CellState {
  std::array<double, 11> v{};  // dp, ux, uy, uz, sxx, syy, szz, sxy, syz, sxz, nu
};
constexpr int kVelocity = 1, kStress = 4, kViscosity = 10;

std::vector<CellState> source_states(const CiliumChannel& source) {
  const auto& f = source.fluid();
  const auto& u = source.setup().units;
  const auto& e = f.extent();
  const double ps = u.scale(dim::pressure), vs = u.scale(dim::velocity), nus = u.scale(dim::kinematic_viscosity);
  std::vector<CellState> s(std::size_t(e.cells()));
  for (int z = 0; z < e.nz; ++z)
    for (int y = 0; y < e.ny; ++y)
      for (int x = 0; x < e.nx; ++x) {
        auto& c = s[std::size_t(x + e.nx * (y + e.ny * z))].v;
        const auto m = f.moments(x, y, z);
        const auto sigma = f.deviatoric_stress(x, y, z);
        c[0] = cs2 * (m.rho - 1.0) * ps;
        for (int a = 0; a < 3; ++a) c[kVelocity + a] = m.u[a] * vs;
        for (int k = 0; k < 6; ++k) c[kStress + k] = sigma[k] * ps;
        c[kViscosity] = lattice::viscosity_of_tau(f.local_tau(x, y, z)) * nus;
      }
  return s;
}

// Trilinear interpolation of the source states at source lattice coordinate xi;
// zc: the z coordinate the weights use (below 0 they extrapolate from nodes 0 and 1).
CellState trilinear(const std::vector<CellState>& s, const lbm::Extent& e, const Eigen::Vector3d& xi, double zc) {
  auto wrap = [](long i, int n) { return int(((i % n) + n) % n); };
  const long ix = long(std::floor(xi.x())), iy = long(std::floor(xi.y()));
  const double fx = xi.x() - double(ix), fy = xi.y() - double(iy);
  const int iz = std::clamp(int(std::floor(zc)), 0, std::max(0, e.nz - 2));
  const double fz = e.nz > 1 ? zc - double(iz) : 0.0;
  CellState out;
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
        if (w == 0) continue;
        const int z = std::min(iz + dz, e.nz - 1);
        const auto& c = s[std::size_t(wrap(ix + dx, e.nx) + e.nx * (wrap(iy + dy, e.ny) + e.ny * z))].v;
        for (std::size_t k = 0; k < c.size(); ++k) out.v[k] += w * c[k];
      }
  return out;
}

// In z: between the first and the last node, trilinear. Below the first node (a finer
// target's wall cells) the density, stress and viscosity are extrapolated linearly from
// the first two nodes (as the WSS itself is, analysis/wall_shear.hpp) and the velocity
// falls linearly to 0 at the half-way wall (xi = -1/2). Above the last node everything is
// held (the symmetry plane: no gradient).
CellState interpolate(const std::vector<CellState>& s, const lbm::Extent& e, const Eigen::Vector3d& xi) {
  if (xi.z() >= 0) return trilinear(s, e, xi, std::min(xi.z(), double(e.nz - 1)));
  CellState out = trilinear(s, e, xi, xi.z());
  const CellState first = trilinear(s, e, xi, 0.0);
  const double to_wall = std::max(0.0, (xi.z() + 0.5) / 0.5);
  for (int a = 0; a < 3; ++a) out.v[kVelocity + a] = to_wall * first.v[kVelocity + a];
  return out;
}

// f = f^eq(rho, u) + w_i Q_i:Pi / (2 c_s^4), Pi = -sigma / (1 - 1/(2 tau)), in target units.
lattice::Populations populations_of(const CellState& c, const units::LatticeUnits& u) {
  const double ps = u.scale(dim::pressure), vs = u.scale(dim::velocity);
  const double rho = 1.0 + c.v[0] / (cs2 * ps);
  const lattice::Vec3 vel{c.v[kVelocity] / vs, c.v[kVelocity + 1] / vs, c.v[kVelocity + 2] / vs};
  const double tau = lattice::tau_of_viscosity(c.v[kViscosity] / u.scale(dim::kinematic_viscosity));
  std::array<double, 6> pi;  // xx yy zz xy yz xz
  for (int k = 0; k < 6; ++k) pi[std::size_t(k)] = -c.v[kStress + k] / ps / (1.0 - 0.5 / tau);
  lattice::Populations f = lattice::equilibrium(rho, vel);
  for (int i = 0; i < Q; ++i) {
    const auto& ci = lattice::c[std::size_t(i)];
    const double cx = ci[0], cy = ci[1], cz = ci[2];
    // Q_i:Pi with Pi traceless: the c_s^2 delta part drops out.
    const double qpi =
        cx * cx * pi[0] + cy * cy * pi[1] + cz * cz * pi[2] + 2 * (cx * cy * pi[3] + cy * cz * pi[4] + cx * cz * pi[5]);
    f[std::size_t(i)] += lattice::w[std::size_t(i)] * qpi / (2 * cs2 * cs2);
  }
  return f;
}

void resample_fluid(const CiliumChannel& source, CiliumChannel& target) {
  const auto states = source_states(source);
  const auto& es = source.fluid().extent();
  const auto& et = target.fluid().extent();
  const double ratio = target.setup().units.dx() / source.setup().units.dx();
  const Eigen::Vector3d bs = base_of(source), bt = base_of(target);
  for (int z = 0; z < et.nz; ++z)
    for (int y = 0; y < et.ny; ++y)
      for (int x = 0; x < et.nx; ++x) {
        const Eigen::Vector3d xi = bs + ratio * (Eigen::Vector3d(x, y, z) - bt);
        target.fluid().set_populations(x, y, z, populations_of(interpolate(states, es, xi), target.setup().units));
      }
}

// Cubic splines of each coordinate over the nominal arclength s in [0, 1].
class ArclengthSpline {
public:
  explicit ArclengthSpline(const Eigen::Matrix3Xd& points) : n_(std::size_t(points.cols())), s_(n_) {
    for (std::size_t k = 0; k < n_; ++k) s_[k] = double(k) / double(n_ - 1);
    for (int a = 0; a < 3; ++a) {
      y_[a].resize(n_);
      for (std::size_t k = 0; k < n_; ++k) y_[a][k] = points(a, Eigen::Index(k));
      spline_[a].reset(gsl_interp_alloc(gsl_interp_cspline, n_));
      gsl_interp_init(spline_[a].get(), s_.data(), y_[a].data(), n_);
    }
  }
  Eigen::Vector3d at(double s) const {
    Eigen::Vector3d r;
    for (int a = 0; a < 3; ++a) r[a] = gsl_interp_eval(spline_[a].get(), s_.data(), y_[a].data(), s, nullptr);
    return r;
  }

private:
  struct Free {
    void operator()(gsl_interp* p) const { gsl_interp_free(p); }
  };
  std::size_t n_;
  std::vector<double> s_;
  std::array<std::vector<double>, 3> y_;
  std::array<std::unique_ptr<gsl_interp, Free>, 3> spline_;
};

void resample_filament(const CiliumChannel& source, CiliumChannel& target) {
  const double dxs = source.setup().units.dx(), dxt = target.setup().units.dx();
  const double vs = source.setup().units.scale(dim::velocity), vt = target.setup().units.scale(dim::velocity);
  const auto& fs = source.filament();
  const Eigen::Vector3d bs = fs.parameters().base_position;
  const Eigen::Matrix3Xd r = (fs.positions().colwise() - bs) * dxs;  // SI, from the base
  const ArclengthSpline shape(r), speed(fs.velocities() * vs);
  const auto& ft = target.filament();
  const Eigen::Index n = ft.points();
  const double ds = ft.parameters().length / double(ft.parameters().segments);  // target cells
  Eigen::Matrix3Xd x(3, n), u(3, n);
  x.col(0) = ft.parameters().base_position;
  u.col(0) = speed.at(0) / vt;
  for (Eigen::Index j = 1; j < n; ++j) {
    const double s = double(j) / double(n - 1);
    const Eigen::Vector3d towards = ft.parameters().base_position + shape.at(s) / dxt;
    x.col(j) = x.col(j - 1) + ds * (towards - x.col(j - 1)).normalized();
    u.col(j) = speed.at(s) / vt;
  }
  target.set_cilium(x, u);
}

}  // namespace

void warm_start(const CiliumChannel& source, CiliumChannel& target) {
  if (!(source.physical() == target.physical()))
    throw std::invalid_argument("warm start: the source run is another case (its physical parameters differ)");
  if (source.setup().period <= 0) throw std::invalid_argument("warm start: needs an oscillating drive (womersley > 0)");
  resample_fluid(source, target);
  if (target.has_cilium()) resample_filament(source, target);
}

}  // namespace biofsi::cilium
