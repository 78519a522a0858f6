#include "membrane/red_cell.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "membrane/icosphere.hpp"

namespace biofsi::membrane {

double EvansFungShape::half_thickness(double rho) const {
  const double r2 = rho * rho / (diameter * diameter);
  return diameter * std::sqrt(std::max(0.0, 1.0 - 4.0 * r2)) * (a0 + a1 * r2 + a2 * r2 * r2);
}

TriangleMesh red_cell_mesh(int level, const EvansFungShape& shape) {
  if (!(shape.diameter > 0.0))
    throw std::invalid_argument("red_cell_mesh: diameter = " + std::to_string(shape.diameter) + " must be > 0");
  const TriangleMesh sphere = icosphere(level, 1.0);
  Eigen::Matrix3Xd x = sphere.vertices();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const double u = (x(0, i) * x(0, i) + x(1, i) * x(1, i)) / 4.0;
    x(2, i) *= shape.diameter * (shape.a0 + shape.a1 * u + shape.a2 * u * u);
    x(0, i) *= shape.diameter / 2.0;
    x(1, i) *= shape.diameter / 2.0;
  }
  return sphere.with_vertices(std::move(x));
}

}  // namespace biofsi::membrane
