#include "analysis/vortex.hpp"

#include <stdexcept>
#include <string>

namespace biofsi::analysis {
namespace {

// d u / d axis at node (x, y, z) of one component.
class Derivative {
public:
  explicit Derivative(const GridVelocity& v) : v_(v) {}

  double operator()(const std::vector<double>& u, std::array<int, 3> at, int axis) const {
    const int n = v_.nodes[axis], i = at[axis];
    auto value = [&](int k) {
      at[axis] = v_.periodic[axis] ? (k % n + n) % n : k;
      return u[index(at)];
    };
    if (v_.periodic[axis] || (i > 0 && i < n - 1)) return 0.5 * (value(i + 1) - value(i - 1));
    if (i == 0) return 0.5 * (-3.0 * value(0) + 4.0 * value(1) - value(2));
    return 0.5 * (3.0 * value(n - 1) - 4.0 * value(n - 2) + value(n - 3));
  }

  std::size_t index(const std::array<int, 3>& at) const {
    return std::size_t(at[0]) + std::size_t(v_.nodes[0]) * (std::size_t(at[1]) + std::size_t(v_.nodes[1]) * at[2]);
  }

private:
  const GridVelocity& v_;
};

void check(const GridVelocity& v) {
  const std::size_t count = std::size_t(v.nodes[0]) * v.nodes[1] * v.nodes[2];
  for (int a = 0; a < 3; ++a) {
    if (v.nodes[a] < 1 || (!v.periodic[a] && v.nodes[a] < 3))
      throw std::invalid_argument("vortex_fields: " + std::to_string(v.nodes[a]) + " nodes along axis " +
                                  std::to_string(a) + " (a non-periodic axis needs >= 3)");
    if (v.u[a].size() != count)
      throw std::invalid_argument("vortex_fields: velocity component " + std::to_string(a) + " has " +
                                  std::to_string(v.u[a].size()) + " values for " + std::to_string(count) + " nodes");
  }
}

}  // namespace

GridVelocity grid_velocity(const flow::Fluid& fluid) {
  const auto& e = fluid.extent();
  GridVelocity v;
  v.nodes = {e.nx, e.ny, e.nz};
  const auto& faces = fluid.setup().faces;
  for (int a = 0; a < 3; ++a)
    v.periodic[a] = faces[2 * a].type == boundary::Type::periodic && faces[2 * a + 1].type == boundary::Type::periodic;
  for (auto& c : v.u) c.resize(std::size_t(e.cells()));
  std::size_t i = 0;
  for (int z = 0; z < e.nz; ++z)
    for (int y = 0; y < e.ny; ++y)
      for (int x = 0; x < e.nx; ++x, ++i) {
        const auto m = fluid.moments(x, y, z);
        for (int c = 0; c < 3; ++c) v.u[c][i] = m.u[c];
      }
  return v;
}

VortexFields vortex_fields(const GridVelocity& v) {
  check(v);
  const Derivative d(v);
  const std::size_t count = v.u[0].size();
  VortexFields out;
  for (auto& w : out.vorticity) w.resize(count);
  out.q.resize(count);
  for (int z = 0; z < v.nodes[2]; ++z)
    for (int y = 0; y < v.nodes[1]; ++y)
      for (int x = 0; x < v.nodes[0]; ++x) {
        const std::array<int, 3> at{x, y, z};
        double g[3][3];  // g[i][j] = d u_i / d x_j
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) g[i][j] = d(v.u[i], at, j);
        const std::size_t k = d.index(at);
        out.vorticity[0][k] = g[2][1] - g[1][2];
        out.vorticity[1][k] = g[0][2] - g[2][0];
        out.vorticity[2][k] = g[1][0] - g[0][1];
        double trace_g2 = 0.0;  // G_ij G_ji
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) trace_g2 += g[i][j] * g[j][i];
        out.q[k] = -0.5 * trace_g2;
      }
  return out;
}

}  // namespace biofsi::analysis
