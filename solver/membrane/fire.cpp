#include "membrane/fire.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace biofsi::membrane {

namespace {
double max_column_norm(const Eigen::Matrix3Xd& m) { return m.cols() == 0 ? 0.0 : m.colwise().norm().maxCoeff(); }
}  // namespace

void FireOptions::validate() const {
  const std::pair<const char*, double> positive[] = {
      {"dt_start", dt_start}, {"dt_max", dt_max}, {"max_move", max_move}, {"force_tolerance", force_tolerance}};
  for (const auto& [name, value] : positive)
    if (!(value > 0.0))
      throw std::invalid_argument(std::string("FireOptions: ") + name + " = " + std::to_string(value) + " must be > 0");
  if (!(dt_grow > 1.0 && dt_shrink > 0.0 && dt_shrink < 1.0 && alpha_start > 0.0 && alpha_start < 1.0 &&
        alpha_shrink > 0.0 && alpha_shrink < 1.0 && delay_steps >= 0 && max_steps > 0))
    throw std::invalid_argument("FireOptions: need dt_grow > 1, 0 < dt_shrink < 1, 0 < alpha_start < 1, "
                                "0 < alpha_shrink < 1, delay_steps >= 0, max_steps > 0");
}

FireResult fire_minimise(const ForceField& field, Eigen::Matrix3Xd& x, const FireOptions& o) {
  o.validate();
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::Zero(3, x.cols()), f(3, x.cols());
  FireResult result;
  result.energy = field(x, f);
  double dt = o.dt_start, alpha = o.alpha_start;
  long since_uphill = 0;
  for (result.steps = 0; result.steps < o.max_steps; ++result.steps) {
    result.max_force = max_column_norm(f);
    if (result.max_force <= o.force_tolerance) {
      result.converged = true;
      break;
    }
    const double power = (f.array() * v.array()).sum();
    if (power > 0.0) {
      if (++since_uphill > o.delay_steps) {
        dt = std::min(dt * o.dt_grow, o.dt_max);
        alpha *= o.alpha_shrink;
      }
    } else {  // going uphill: step half back, stop, restart slowly
      since_uphill = 0;
      dt *= o.dt_shrink;
      alpha = o.alpha_start;
      x -= 0.5 * dt * v;
      v.setZero();
    }
    v += dt * f;
    if (power > 0.0) v = (1.0 - alpha) * v + alpha * v.norm() / f.norm() * f;
    Eigen::Matrix3Xd step = dt * v;
    const double largest = max_column_norm(step);
    if (largest > o.max_move) step *= o.max_move / largest;
    x += step;
    result.energy = field(x, f);
  }
  result.max_force = max_column_norm(f);
  return result;
}

double largest_curvature(const ForceField& field, const Eigen::Matrix3Xd& x, int iterations) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  Eigen::Matrix3Xd v = Eigen::Matrix3Xd::NullaryExpr(3, x.cols(), [&] { return normal(rng); });
  Eigen::Matrix3Xd f0(3, x.cols()), f1(3, x.cols());
  field(x, f0);
  const double h = 1e-6 * std::max(1.0, x.cwiseAbs().maxCoeff());
  double lambda = 0.0;
  for (int k = 0; k < iterations; ++k) {
    v.normalize();
    field(x + h * v, f1);
    const Eigen::Matrix3Xd hv = -(f1 - f0) / h;  // Hessian times v
    lambda = v.cwiseProduct(hv).sum();
    v = hv;
  }
  return std::abs(lambda);
}

}  // namespace biofsi::membrane
