#include "cilium/equilibrium.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "structure/static_shape.hpp"

namespace biofsi::cilium {

namespace {

double largest_column(const Eigen::Matrix3Xd& m) { return m.colwise().norm().maxCoeff(); }

// Steps the channel with the cilium held until the load is steady to `tolerance`
// (relative change over one chunk); returns the viscous times taken.
double settle_flow(CiliumChannel& channel, long chunk, double tolerance, Eigen::Matrix3Xd& load) {
  const double start = channel.phase_time();  // viscous times for a steady drive
  for (long k = 0; k < chunk; ++k) channel.step_held();
  load = channel.cilium_load();
  for (;;) {
    for (long k = 0; k < chunk; ++k) channel.step_held();
    Eigen::Matrix3Xd next = channel.cilium_load();
    const double change = largest_column(next - load) / largest_column(next);
    load = std::move(next);
    if (change <= tolerance) break;
  }
  return channel.phase_time() - start;
}

// The load model of the structure step: resistive-force theory (normal and tangential drag
// coefficients of a slender body, Gray & Hancock 1955) in the undisturbed channel flow,
// plus the difference between the measured load and that model at X_k:
//     f(X) = RFT(X) + (f_k - RFT(X_k)),
// so f(X_k) = f_k exactly and the fixed point is the coupled equilibrium whatever the
// model, while a shape that moves into slower flow or turns along it is unloaded already
// inside the structure step. Why: under the dead load f_k alone the static shape
// over-responds (measured on N = 10: the vertical cilium's load bends it past the wall;
// a quasi-Newton update, IQN-ILS, then took 97 iterations and Aitken relaxation 183).
// With the model, the plain update X_{k+1} = S(X_k) contracts the residual ~10x per
// iteration (N = 10: 8 iterations, 10 viscous times, to 4e-7 L).
class FlowLoad {
public:
  explicit FlowLoad(const CiliumChannel& channel) {
    const auto& s = channel.setup();
    u0_ = s.peak_velocity;
    height_ = s.extent.nz;  // the wall at z = -1/2, the symmetry plane H above it
    const double nu = s.units.lattice_viscosity(), slender = std::log(s.filament.length / s.h);
    normal_ = 4 * M_PI * nu / (slender + 0.5);
    tangential_ = 2 * M_PI * nu / std::max(slender - 0.5, 0.5);
  }
  Eigen::Matrix3Xd operator()(const Eigen::Matrix3Xd& x) const {
    Eigen::Matrix3Xd f(3, x.cols());
    const Eigen::Index last = x.cols() - 1;
    for (Eigen::Index i = 0; i <= last; ++i) {
      const Eigen::Index ahead = std::min(i + 1, last), behind = std::max<Eigen::Index>(i - 1, 0);
      const Eigen::Vector3d t = (x.col(ahead) - x.col(behind)).normalized();
      const double z = std::clamp(x(2, i) + 0.5, 0.0, height_);
      const Eigen::Vector3d u(u0_ * z * (2 * height_ - z) / (height_ * height_), 0, 0);
      const Eigen::Vector3d along = u.dot(t) * t;
      f.col(i) = tangential_ * along + normal_ * (u - along);
    }
    return f;
  }

private:
  double u0_ = 0, height_ = 1, normal_ = 0, tangential_ = 0;
};

}  // namespace

EquilibriumResult solve_equilibrium(CiliumChannel& channel, const EquilibriumOptions& options) {
  if (!channel.has_cilium()) throw std::invalid_argument("solve_equilibrium: the channel has no cilium");
  if (channel.setup().period > 0)
    throw std::invalid_argument("solve_equilibrium: needs a steady drive (womersley = 0), the drive oscillates");
  const auto t0 = std::chrono::steady_clock::now();
  const double length = channel.filament().parameters().length;  // cells
  const double nu = channel.setup().units.lattice_viscosity(), h = channel.setup().extent.nz;
  const long chunk = std::max(1L, std::lround(options.fluid_chunk * h * h / nu));

  EquilibriumResult out;
  // The channel flow develops first (about 4 viscous times from rest) around the cilium
  // as it stands, so that the iteration starts from a settled load.
  Eigen::Matrix3Xd x = channel.filament().positions(), load;
  channel.place_cilium(x);
  out.fluid_time = settle_flow(channel, chunk, options.load_floor, load);
  const FlowLoad model(channel);
  double residual = 1;
  for (int k = 0; k < options.max_iterations; ++k) {
    EquilibriumIteration it;
    if (k > 0) {
      it.fluid_time = settle_flow(channel, chunk, std::max(options.load_floor, options.load_factor * residual), load);
      out.fluid_time += it.fluid_time;
    }
    const Eigen::Matrix3Xd correction = load - model(x);
    const auto shape = structure::static_shape(
        channel.filament(), [&](const Eigen::Matrix3Xd& y) -> Eigen::Matrix3Xd { return model(y) + correction; });
    if (!shape.converged)
      throw std::runtime_error("solve_equilibrium: the static shape did not converge at iteration " +
                               std::to_string(k) + " (relative residual " + std::to_string(shape.residual) + ")");
    it.static_iterations = shape.iterations;
    residual = largest_column(shape.positions - x) / length;
    it.tip_deflection = channel.filament().diagnostics().tip_deflection_signed / length;
    it.residual = residual;
    out.history.push_back(it);
    if (options.progress)
      fmt::print(stderr,
                 "equilibrium: iteration {:3}  tip deflection {:.7f} L  residual {:.2e} L  fluid {:.2f} t_v  "
                 "static {} it, residual {:.1e}\n",
                 k, it.tip_deflection, residual, out.fluid_time, shape.iterations, shape.residual);
    if (residual <= options.shape_tolerance) {
      out.converged = true;
      break;
    }
    // A step cap: no point moves more than max_update L at once.
    Eigen::Matrix3Xd move = options.relaxation * (shape.positions - x);
    const double largest = largest_column(move) / length;
    if (largest > options.max_update) move *= options.max_update / largest;
    x += move;  // column 0 (the base) moves by exactly 0: both shapes start there
    channel.place_cilium(x);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace biofsi::cilium
