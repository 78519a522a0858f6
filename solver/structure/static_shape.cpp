#include "structure/static_shape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

namespace biofsi::structure {

namespace {

// The free points X_1..X_N as one vector (the unknowns) and back.
Eigen::VectorXd free_points(const Filament::Points& x) {
  return Eigen::Map<const Eigen::VectorXd>(x.col(1).data(), 3 * (x.cols() - 1));
}

double largest_point_norm(const Eigen::VectorXd& v) {
  return Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, v.size() / 3).colwise().norm().maxCoeff();
}

void check_load(const Filament& filament, const Filament::Points& load) {
  if (load.cols() != filament.points() || !load.allFinite())
    throw std::invalid_argument("static_shape: the load needs " + std::to_string(filament.points()) +
                                " finite columns (one per point), got " + std::to_string(load.cols()));
}

// f_elastic(X) + f_load(X) - c (X - X_prev) at the free points: the static balance plus,
// for c > 0, the drag of an implicit pseudo-time step from X_prev.
class Residual {
public:
  Residual(Filament& filament, const LoadModel& load)
      : filament_(filament), load_(load), still_(Filament::Points::Zero(3, filament.points())) {}

  Filament::Points shape(const Eigen::VectorXd& z) const {
    Filament::Points x = filament_.positions();
    Eigen::Map<Eigen::VectorXd>(x.col(1).data(), z.size()) = z;
    return x;
  }
  // f_elastic at the free points of the shape z.
  Eigen::VectorXd elastic(const Eigen::VectorXd& z) {
    filament_.set_state(shape(z), still_);
    filament_.elastic_force_density(force_);
    return free_points(force_);
  }
  Eigen::VectorXd load(const Eigen::VectorXd& z) {
    const Filament::Points f = load_(shape(z));
    check_load(filament_, f);
    return free_points(f);
  }
  Eigen::VectorXd balance(const Eigen::VectorXd& z) { return elastic(z) + load(z); }
  Eigen::VectorXd operator()(const Eigen::VectorXd& z) { return balance(z) - drag * (z - previous); }

  double drag = 0;
  Eigen::VectorXd previous;

private:
  Filament& filament_;
  const LoadModel& load_;
  Filament::Points still_, force_;
};

// Central differences, one column per coordinate (eps = 1e-7 ds).
Eigen::MatrixXd jacobian(Residual& residual, const Eigen::VectorXd& z, double eps) {
  Eigen::MatrixXd j(z.size(), z.size());
  Eigen::VectorXd zp = z;
  for (Eigen::Index c = 0; c < z.size(); ++c) {
    zp[c] = z[c] + eps;
    const Eigen::VectorXd plus = residual(zp);
    zp[c] = z[c] - eps;
    j.col(c) = (plus - residual(zp)) / (2 * eps);
    zp[c] = z[c];
  }
  return j;
}

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0;
};

// Newton's method on residual(z) = 0 from z, z updated in place. Converged: the residual
// relative to the load below the tolerance, or a step below step_tolerance ds: the
// round-off floor of the tension (K_s / ds^2 times 1e-16 of a segment length: measured
// 6e-8 of a load 1e-3 K_b / L^3 with K_s = 1e4 K_b / L^2), where quadratic convergence stops.
NewtonResult newton(Residual& residual, Eigen::VectorXd& z, double ds, const StaticShapeOptions& o,
                    int max_iterations) {
  const double scale = std::max(largest_point_norm(residual.load(z)), 1e-300);
  NewtonResult out;
  Eigen::VectorXd r = residual(z);
  out.residual = largest_point_norm(r) / scale;
  bool at_floor = false;
  while (out.residual > o.residual_tolerance && out.iterations < max_iterations && !at_floor) {
    const Eigen::VectorXd step = -jacobian(residual, z, 1e-7 * ds).partialPivLu().solve(r);
    ++out.iterations;
    z += step;
    r = residual(z);
    out.residual = largest_point_norm(r) / scale;
    if (!std::isfinite(out.residual)) return out;
    at_floor = largest_point_norm(step) <= o.step_tolerance * ds;
  }
  out.converged = out.residual <= o.residual_tolerance || at_floor;
  return out;
}

}  // namespace

StaticShape static_shape(Filament filament, const LoadModel& load, const StaticShapeOptions& options) {
  Residual residual(filament, load);
  const auto& p = filament.parameters();
  const double ds = filament.ds();
  Eigen::VectorXd z = free_points(filament.positions());
  // Pseudo-transient continuation (Kelley & Keyes 1998): implicit overdamped pseudo-time
  // steps c (X - X_prev) = f_elastic(X) + f_load(X), each solved by Newton, with c falling
  // as the static residual falls (switched evolution relaxation) down to the plain static
  // solve. Why: with a stiff K_s a full Newton step from a straight filament under a large
  // transverse load stretches it by many ds (the linearised tension cannot see
  // inextensibility) and no line search recovers (measured); the drag term keeps each step
  // near X_prev where Newton converges. c starts at the stiffness of the softest bending
  // mode, K_b / L^4.
  const double c0 = p.bending / std::pow(p.length, 4);
  double c = c0, balance = largest_point_norm(residual.balance(z));
  const double scale = std::max(largest_point_norm(residual.load(z)), 1e-300);
  StaticShape out;
  while (out.iterations < options.max_iterations) {
    residual.drag = c;
    residual.previous = z;
    Eigen::VectorXd trial = z;
    const NewtonResult n = newton(residual, trial, ds, options, 12);
    out.iterations += n.iterations;
    if (!n.converged) {
      c *= 10;
      continue;
    }
    const double next = largest_point_norm(residual.balance(trial));
    const bool static_solve = c == 0;
    z = trial;
    out.residual = next / scale;
    if (static_solve || out.residual <= options.residual_tolerance) {
      out.converged = true;
      break;
    }
    // SER: c scales with the residual, and at least halves (at the round-off floor the
    // residual stops falling); below 1e-6 c0 the next step is the static solve.
    c *= std::min(next / std::max(balance, 1e-300), 0.5);
    if (c < 1e-6 * c0) c = 0;
    balance = next;
  }
  out.positions = residual.shape(z);
  return out;
}

StaticShape static_shape(Filament filament, const Filament::Points& load, const StaticShapeOptions& options) {
  check_load(filament, load);
  return static_shape(
      std::move(filament), [&load](const Filament::Points&) { return load; }, options);
}

}  // namespace biofsi::structure
