#include "ibm/coupling.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "ibm/direct_forcing.hpp"
#include "ibm/transfer.hpp"

namespace biofsi::ibm {

namespace {
bool same_positions(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return a.cols() == b.cols() && (a.array() == b.array()).all();
}
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Coupling::Coupling(flow::Fluid& fluid, CouplingOptions options)
    : fluid_(fluid), grid_(grid_of(fluid)), options_(options) {
  if (fluid.setup().forcing != lbm::Forcing::field)
    throw std::invalid_argument("immersed bodies need FluidSetup.forcing = field (got " +
                                lbm::to_string(fluid.setup().forcing) +
                                "); give a uniform force as the coupling's background force");
  scratch_.assign(std::size_t(fluid.storage().padded_cells()), 0.0);
}

std::size_t Coupling::add_body(LagrangianPoints points) {
  points.check();
  Body body{std::move(points), Support{}, Eigen::Matrix3Xd(), Eigen::Matrix3Xd()};
  refresh_support(body);  // rejects points outside the walls before the body is kept
  bodies_.push_back(std::move(body));
  return bodies_.size() - 1;
}

void Coupling::set_background_force(const Eigen::Vector3d& g) {
  if (!g.allFinite()) throw std::invalid_argument("background force must be finite");
  background_ = g;
  fluid_.set_uniform_force({g[0], g[1], g[2]});  // the field's uniform part: no per-cell work
}

void Coupling::refresh_support(Body& b) {
  if (same_positions(b.support_at, b.points.position)) return;
  b.support.build(grid_, b.points.position, b.points.h);
  b.support_at = b.points.position;
}

void Coupling::refresh_lambda() {
  bool moved = false;
  for (const Body& b : bodies_) moved = moved || !same_positions(b.lambda_at, b.points.position);
  if (!moved) return;
  if (!options_.tao_correction) {
    for (Body& b : bodies_) b.points.lambda.setOnes(b.points.size());
  } else {
    lambda_supports_.clear();
    lambda_bodies_.clear();
    for (Body& b : bodies_) {
      lambda_supports_.push_back(&b.support);
      lambda_bodies_.push_back(&b.points);
    }
    tao_lambda(lambda_supports_, lambda_bodies_, scratch_);
  }
  for (Body& b : bodies_) b.lambda_at = b.points.position;
}

void Coupling::compute_forces() {
  for (Body& b : bodies_) {
    b.points.check();
    refresh_support(b);
    interpolate_unforced(fluid_, b.support, b.points.unforced, b.points.density);
    // The velocity the fluid would have without the IB force includes the half
    // background force (eq. 19): without it a driven flow slips by g/2rho at the body.
    if (!background_.isZero())
      for (Eigen::Index n = 0; n < b.points.size(); ++n)
        b.points.unforced.col(n) += background_ / (2.0 * b.points.density[n]);
  }
  refresh_lambda();
  for (Body& b : bodies_) direct_force(b.points);
}

// The field holds only the spread forces (the background is its uniform part, set on the
// fluid), so after the first reset only the cells the last spread touched need clearing.
void Coupling::reset_field() {
  if (!field_is_clear_) {
    for (int a = 0; a < 3; ++a) std::fill(fluid_.force_field(a).begin(), fluid_.force_field(a).end(), 0.0);
    field_is_clear_ = true;
  } else {
    for (int a = 0; a < 3; ++a) {
      auto& f = fluid_.force_field(a);
      for (const std::ptrdiff_t c : touched_) f[std::size_t(c)] = 0.0;
    }
  }
  touched_.clear();
}

void Coupling::spread_forces() {
  reset_field();
  const FieldRef field = {fluid_.force_field(0).data(), fluid_.force_field(1).data(), fluid_.force_field(2).data()};
  for (Body& b : bodies_) {
    b.points.check();
    refresh_support(b);
    spread(b.support, b.points.force, b.points.volume, field);
    touched_.insert(touched_.end(), b.support.cells().begin(), b.support.cells().end());
  }
}

void Coupling::interpolate_fluid_velocity(std::size_t b, Eigen::Matrix3Xd& out) {
  Body& body = bodies_.at(b);
  refresh_support(body);
  interpolate_velocity(fluid_, body.support, out);
}

void Coupling::step(const StructureUpdate& update) {
  const auto t0 = std::chrono::steady_clock::now();
  compute_forces();
  if (update)
    for (std::size_t b = 0; b < bodies_.size(); ++b) update(b, bodies_[b].points);
  spread_forces();
  const auto t1 = std::chrono::steady_clock::now();
  timing_.ib_seconds += seconds_since(t0);
  fluid_.step();
  timing_.fluid_seconds += seconds_since(t1);
  ++timing_.steps;
}

}  // namespace biofsi::ibm
