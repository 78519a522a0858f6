#include "dpd/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/pair_random.hpp"
#include "dpd/pair_kernel.hpp"
#include "dpd/parallel.hpp"
#include "dpd/permutation.hpp"
#include "dpd/walls.hpp"

namespace biofsi::dpd {

namespace {

std::vector<PairCoefficients> coefficient_table(const Parameters& p) {
  const int t = p.pairs.types();
  std::vector<PairCoefficients> c(static_cast<std::size_t>(t) * t);
  for (int a = 0; a < t; ++a)
    for (int b = 0; b < t; ++b) {
      const double gamma = p.pairs.gamma(a, b);
      c[a * t + b] = {p.pairs.a(a, b), gamma, std::sqrt(2.0 * gamma * p.kBT / p.dt)};
    }
  return c;
}

}  // namespace

Simulation::Simulation(const Box& box, const Parameters& params, Particles particles)
    : box_(box), params_(params), p_(std::move(particles)), cells_(box, params.cutoff + params.skin),
      list_(params.cutoff + params.skin) {
  params_.validate();
  check_types();
  coefficients_ = coefficient_table(params_);
  for (std::size_t i = 0; i < p_.size(); ++i) p_.set_position(i, box_.wrap(p_.position(i)));
}

void Simulation::check_types() const {
  for (int t : p_.type)
    if (t >= params_.pairs.types())
      throw std::invalid_argument(
          "dpd: particle type " + std::to_string(t) +
          " has no row in the InteractionTable (types = " + std::to_string(params_.pairs.types()) + ")");
}

void Simulation::set_reflecting_boundary(std::shared_ptr<const WallGeometry> geometry) {
  wall_ = std::move(geometry);
  clearance_.clear();
}

void Simulation::set_specular_types(const std::vector<int>& types) {
  specular_.assign(static_cast<std::size_t>(params_.pairs.types()), 0);
  for (int t : types) {
    if (t < 0 || t >= params_.pairs.types())
      throw std::invalid_argument("dpd: specular type " + std::to_string(t) + " is outside [0, " +
                                  std::to_string(params_.pairs.types()) + ")");
    specular_[t] = 1;
  }
}

void Simulation::set_fast_forces(std::vector<std::uint32_t> ids, int substeps, FastForces fast) {
  set_fast_forces(std::move(ids), AdaptiveSubsteps{substeps, substeps, 0.1}, std::move(fast), {});
}

void Simulation::set_fast_forces(std::vector<std::uint32_t> ids, AdaptiveSubsteps substeps, FastForces fast,
                                 FastFrequency frequency) {
  if (substeps.minimum < 1)
    throw std::invalid_argument("dpd: fast-force substeps " + std::to_string(substeps.minimum) + " < 1");
  if (substeps.maximum < substeps.minimum)
    throw std::invalid_argument("dpd: most fast-force substeps " + std::to_string(substeps.maximum) +
                                " below the least, " + std::to_string(substeps.minimum));
  if (!(substeps.phase > 0.0))
    throw std::invalid_argument("dpd: fast-force phase per substep " + std::to_string(substeps.phase) + " <= 0");
  fast_ids_ = std::move(ids), fast_substeps_ = substeps, fast_hook_ = std::move(fast);
  fast_frequency_ = std::move(frequency);
  fast_forces_current_ = false;
  locate_fast_particles();
}

void Simulation::locate_fast_particles() {
  if (!fast_hook_) return;
  fast_stale_ = false;
  const std::vector<std::uint32_t> index = p_.index_by_id();
  fast_index_.resize(fast_ids_.size());
  is_fast_.assign(p_.size(), 0);
  for (std::size_t k = 0; k < fast_ids_.size(); ++k) {
    fast_index_[k] = index.at(fast_ids_[k]);
    is_fast_[fast_index_[k]] = 1;
  }
}

void Simulation::compute_fast_forces() {
  const auto n = static_cast<Eigen::Index>(fast_index_.size());
  fast_x_.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) fast_x_.col(k) = p_.position(fast_index_[k]);
  fast_f_.setZero(3, n);
  fast_hook_(fast_x_, fast_f_);
  fast_forces_current_ = true;
}

int Simulation::fast_substeps_for_step() const {
  const AdaptiveSubsteps& a = fast_substeps_;
  if (!fast_frequency_ || a.maximum == a.minimum) return a.minimum;
  const double n = std::ceil(fast_frequency_(fast_x_) * params_.dt / a.phase);
  return n >= a.maximum ? a.maximum : std::max(a.minimum, static_cast<int>(n));
}

// `substeps` velocity-Verlet steps of dt/substeps under the fast forces, from the positions
// `start` and the half-kicked velocities `v_start`, whose fast forces fast_f_ holds.
void Simulation::integrate_fast(int substeps, const Eigen::Matrix3Xd& start, const Eigen::Matrix3Xd& v_start,
                                Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& v) {
  const double h = params_.dt / substeps, im = 1.0 / params_.mass;
  x = start, v = v_start;
  for (int sub = 0; sub < substeps; ++sub) {
    v += 0.5 * h * im * fast_f_;
    x += h * v;
    for (Eigen::Index k = 0; k < x.cols(); ++k) p_.set_position(fast_index_[k], box_.wrap(x.col(k)));
    compute_fast_forces();
    v += 0.5 * h * im * fast_f_;
  }
}

// Slow half kick, the fast velocity-Verlet sub-steps, then (as for every particle) the
// velocity is left at v(t) + dt/2 a_slow(t) + fast impulses, which finish_velocities()
// completes with the slow half kick at t + dt; the predicted velocity is that velocity.
void Simulation::advance_fast_particles() {
  if (!fast_forces_current_) compute_fast_forces();
  const double dt = params_.dt, im = 1.0 / params_.mass;
  const auto n = static_cast<Eigen::Index>(fast_index_.size());
  Eigen::Matrix3Xd v_start(3, n), start(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::size_t i = fast_index_[k];
    start.col(k) = p_.position(i);
    v_start.col(k) = p_.velocity(i) + 0.5 * dt * im * p_.force(i);
  }
  Eigen::Matrix3Xd x, v;
  int substeps = fast_substeps_for_step();
  for (;;) {
    try {
      integrate_fast(substeps, start, v_start, x, v);
      break;
    } catch (const std::domain_error&) {
      if (substeps >= fast_substeps_.maximum) throw;
      substeps = std::min(2 * substeps, fast_substeps_.maximum);  // redo the step, finer
      for (Eigen::Index k = 0; k < n; ++k) p_.set_position(fast_index_[k], start.col(k));
      compute_fast_forces();
    }
  }
  last_substeps_ = substeps;
  most_substeps_ = std::max(most_substeps_, substeps);
  const bool track = std::isfinite(largest_move2_);
  bool reflected = false;
  size_wall_clearance();
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::size_t i = fast_index_[k];
    p_.set_velocity(i, v.col(k));
    wx_[i] = v(0, k), wy_[i] = v(1, k), wz_[i] = v(2, k);
    if (wall_ && reflect(i)) reflected = true;
    if (track)
      largest_move2_ =
          std::max(largest_move2_, box_.minimum_image(p_.position(i) - Vec3(x0_[i], y0_[i], z0_[i])).squaredNorm());
  }
  if (reflected) fast_forces_current_ = false;  // the last fast forces are for the unreflected positions
}

Particles& Simulation::modify_particles() {
  forces_current_ = list_current_ = fast_forces_current_ = false;
  clearance_.clear();
  fast_stale_ = true;
  return p_;
}

void Simulation::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

void Simulation::compute_forces() {
  wx_ = p_.vx, wy_ = p_.vy, wz_ = p_.vz;
  evaluate_forces();
}

void Simulation::step() {
  if (fast_hook_ && fast_stale_) locate_fast_particles();
  if (!forces_current_) compute_forces();
  if (bounce_hook_) sx_ = p_.x, sy_ = p_.y, sz_ = p_.z;
  advance_positions();
  if (fast_hook_) advance_fast_particles();
  if (bounce_hook_) apply_bounces();
  ++step_;
  evaluate_forces();
  finish_velocities();
}

// r += dt v + dt^2/2 a;  v~ = v + lambda dt a;  v += dt/2 a (the f(t) half of the update).
// The same loop finds the largest displacement since the last list build (one parallel
// region less per step).
void Simulation::advance_positions() {
  const double dt = params_.dt, im = 1.0 / params_.mass, lambda = params_.lambda;
  const std::size_t n = p_.size();
  wx_.resize(n), wy_.resize(n), wz_.resize(n);
  const bool track = list_current_ && x0_.size() == n;
  size_wall_clearance();
  double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest) if (use_threads(n))
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.frozen[i] || (!is_fast_.empty() && is_fast_[i])) {  // fast ones: advance_fast_particles
      wx_[i] = p_.vx[i], wy_[i] = p_.vy[i], wz_[i] = p_.vz[i];
      continue;
    }
    const Vec3 a = p_.force(i) * im, v = p_.velocity(i);
    p_.set_position(i, box_.wrap(p_.position(i) + dt * v + 0.5 * dt * dt * a));
    const Vec3 w = v + lambda * dt * a, v_half = v + 0.5 * dt * a;
    wx_[i] = w.x(), wy_[i] = w.y(), wz_[i] = w.z();
    p_.set_velocity(i, v_half);
    if (wall_) reflect(i);
    if (track)
      largest = std::max(largest, box_.minimum_image(p_.position(i) - Vec3(x0_[i], y0_[i], z0_[i])).squaredNorm());
  }
  largest_move2_ = track ? largest : INFINITY;
}

void Simulation::size_wall_clearance() {
  if (wall_ && clearance_.size() != p_.size()) clearance_.assign(p_.size(), WallClearance{});
}

bool Simulation::reflect(std::size_t i) {
  const Vec3 r = p_.position(i);
  WallClearance& clear = clearance_[i];
  if (box_.minimum_image(r - clear.at).squaredNorm() < clear.distance * clear.distance) return false;
  const double phi = wall_->signed_distance(r);
  if (phi <= 0.0) {
    clear = {r, -phi};
    return false;
  }
  clear.distance = 0.0;
  // Mirror through the surface along its normal; bounce-back reverses every component.
  const Vec3 n = wall_->outward_normal(r);
  Vec3 mirrored = box_.wrap(r - 2.0 * phi * n);
  if (wall_->signed_distance(mirrored) > 0.0) mirrored = box_.wrap(r - phi * n);
  p_.set_position(i, mirrored);
  if (!specular_.empty() && specular_[p_.type[i]]) {
    const Vec3 v = p_.velocity(i), w(wx_[i], wy_[i], wz_[i]);
    // Reverse the normal part when it points out of the fluid (it may already point back in).
    const Vec3 w_reflected = w - 2.0 * std::max(0.0, w.dot(n)) * n;
    p_.set_velocity(i, v - 2.0 * std::max(0.0, v.dot(n)) * n);
    wx_[i] = w_reflected.x(), wy_[i] = w_reflected.y(), wz_[i] = w_reflected.z();
    return true;
  }
  p_.set_velocity(i, -p_.velocity(i));
  wx_[i] = -wx_[i], wy_[i] = -wy_[i], wz_[i] = -wz_[i];
  return true;
}

void Simulation::apply_bounces() {
  bounces_.clear();
  bounce_hook_(p_, bounces_);
  const bool track = std::isfinite(largest_move2_);
  for (const Bounce& b : bounces_) {
    const std::size_t i = b.index;
    p_.set_position(i, box_.wrap(b.position));
    p_.set_velocity(i, b.factor * p_.velocity(i) + b.shift);
    wx_[i] = b.factor * wx_[i] + b.shift.x();
    wy_[i] = b.factor * wy_[i] + b.shift.y();
    wz_[i] = b.factor * wz_[i] + b.shift.z();
    if (track)
      largest_move2_ =
          std::max(largest_move2_, box_.minimum_image(p_.position(i) - Vec3(x0_[i], y0_[i], z0_[i])).squaredNorm());
  }
}

void Simulation::finish_velocities() {
  const double half_dt_over_m = 0.5 * params_.dt / params_.mass;
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) if (use_threads(n))
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.frozen[i]) continue;
    p_.vx[i] += half_dt_over_m * p_.fx[i];
    p_.vy[i] += half_dt_over_m * p_.fy[i];
    p_.vz[i] += half_dt_over_m * p_.fz[i];
  }
}

void Simulation::evaluate_forces() {
  if (list_is_stale()) rebuild_neighbour_list();
  pair_forces();
  add_body_forces();
  if (hook_) hook_(p_);
  forces_current_ = true;
}

// Rebuild when some particle moved more than skin/2 since the last build: two particles
// can then have closed in by more than the skin.
bool Simulation::list_is_stale() const {
  if (!list_current_ || x0_.size() != p_.size()) return true;
  return largest_move2_ > 0.25 * params_.skin * params_.skin;
}

void Simulation::rebuild_neighbour_list() {
  if (!list_current_) check_types();
  cells_.build(p_);
  const bool sort = params_.sort_every > 0 && builds_ % params_.sort_every == 0;
  if (sort) {
    // Cell order keeps neighbours close in memory; the pair random numbers are keyed by id,
    // so the physics does not depend on the order.
    const std::vector<std::uint32_t> order = cells_.sorted();
    p_.permute(order);
    clearance_.clear();
    locate_fast_particles();
    for (auto* w : {&wx_, &wy_, &wz_})
      if (w->size() == order.size()) apply_permutation(*w, order);
    cells_.build(p_);
  }
  list_.build(box_, cells_, p_);
  x0_ = p_.x, y0_ = p_.y, z0_ = p_.z;
  largest_move2_ = 0.0;
  ++builds_;
  list_current_ = true;
}

void Simulation::pair_forces() {
  const PairLoopInput in{p_.size(),
                         p_.x.data(),
                         p_.y.data(),
                         p_.z.data(),
                         wx_.data(),
                         wy_.data(),
                         wz_.data(),
                         p_.type.data(),
                         p_.id.data(),
                         coefficients_.data(),
                         params_.pairs.types(),
                         box_.length.x(),
                         box_.length.y(),
                         box_.length.z(),
                         box_.inverse_period(0),
                         box_.inverse_period(1),
                         box_.inverse_period(2),
                         params_.cutoff,
                         1.0 / params_.cutoff,
                         core::step_key(params_.seed, static_cast<std::uint64_t>(step_))};
  pair_force_loop(in, list_, params_.weight_exponent, p_.fx.data(), p_.fy.data(), p_.fz.data());
}

void Simulation::add_body_forces() {
  const bool uniform = body_force_ != Vec3::Zero();
  if (!uniform && !field_) return;
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) if (use_threads(n))
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.frozen[i]) continue;
    Vec3 f = body_force_;
    if (field_) f += field_(p_.position(i));
    p_.fx[i] += f.x(), p_.fy[i] += f.y(), p_.fz[i] += f.z();
  }
}

}  // namespace biofsi::dpd
