#include "ibm/support.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ibm/delta.hpp"

namespace biofsi::ibm {

Grid grid_of(const flow::Fluid& fluid) {
  Grid g;
  g.storage = &fluid.storage();
  const auto& e = fluid.extent();
  g.n = {e.nx, e.ny, e.nz};
  for (int a = 0; a < 3; ++a)
    g.periodic[std::size_t(a)] = fluid.setup().faces[std::size_t(2 * a)].type == boundary::Type::periodic;
  return g;
}

void Support::build_axis(const Grid& grid, int axis, double X, double h, Axis& out) const {
  const DeltaKernel kernel(h);
  const int n = grid.n[std::size_t(axis)];
  const bool periodic = grid.periodic[std::size_t(axis)];
  const double reach = kernel.support_half_width();
  const int lo = int(std::ceil(X - reach)), hi = int(std::floor(X + reach));
  out.count = 0;
  out.coord.resize(std::size_t(hi - lo + 1));
  out.weight.resize(std::size_t(hi - lo + 1));
  for (int j = lo; j <= hi; ++j) {
    const double w = kernel.weight(j - X);
    if (w == 0.0) continue;
    int c = j;
    if (periodic)
      c = ((j % n) + n) % n;
    else if (j < 0 || j >= n)
      continue;
    out.coord[std::size_t(out.count)] = c;
    out.weight[std::size_t(out.count)] = w;
    ++out.count;
  }
}

void Support::build(const Grid& grid, const Eigen::Matrix3Xd& positions, double h) {
  const auto np = positions.cols();
  begin_.resize(std::size_t(np) + 1);
  cell_.clear();
  weight_.clear();
  for (Eigen::Index p = 0; p < np; ++p) {
    begin_[std::size_t(p)] = cell_.size();
    for (int a = 0; a < 3; ++a) {
      const double X = positions(a, p);
      const int n = grid.n[std::size_t(a)];
      if (!std::isfinite(X) || (!grid.periodic[std::size_t(a)] && (X < -0.5 || X >= n - 0.5)))
        throw std::invalid_argument("Lagrangian point " + std::to_string(p) + ": coordinate " + std::to_string(a) +
                                    " = " + std::to_string(X) + " lies outside the walls [-0.5, " +
                                    std::to_string(n - 0.5) + ") of that non-periodic axis");
      build_axis(grid, a, X, h, axis_[std::size_t(a)]);
    }
    const Axis &ax = axis_[0], &ay = axis_[1], &az = axis_[2];
    for (int k = 0; k < az.count; ++k)
      for (int j = 0; j < ay.count; ++j) {
        const double wyz = az.weight[std::size_t(k)] * ay.weight[std::size_t(j)];
        const std::ptrdiff_t row = grid.storage->index(0, ay.coord[std::size_t(j)], az.coord[std::size_t(k)]);
        for (int i = 0; i < ax.count; ++i) {
          // index(x, y, z) is linear in x: row + x.
          cell_.push_back(row + ax.coord[std::size_t(i)]);
          weight_.push_back(wyz * ax.weight[std::size_t(i)]);
        }
      }
  }
  begin_[std::size_t(np)] = cell_.size();
}

}  // namespace biofsi::ibm
