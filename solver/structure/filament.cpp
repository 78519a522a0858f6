#include "structure/filament.hpp"

#include "core/checks.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include <Eigen/Geometry>

namespace biofsi::structure {

namespace {

void require(bool ok, std::string_view name, double value, std::string_view range) {
  require_in_range(ok, "FilamentParameters", name, value, range);
}

// The wall frame: unit normal n, unit e in the wall plane (Gram-Schmidt), b = n x e.
void wall_frame(const FilamentParameters& p, Eigen::Vector3d& n, Eigen::Vector3d& e, Eigen::Vector3d& b) {
  n = p.base_normal.normalized();
  e = p.reference_direction - p.reference_direction.dot(n) * n;
  e.normalize();
  b = n.cross(e);
}

// theta / sin(theta), smooth through theta = 0.
double theta_over_sin(double theta) {
  return std::abs(theta) < 1e-4 ? 1.0 + theta * theta / 6.0 : theta / std::sin(theta);
}

}  // namespace

void FilamentParameters::validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  require(finite(length) && length > 0, "length (L)", length, "(0, inf)");
  require(segments >= 4 && segments <= 100000, "segments (N_b)", segments, "[4, 100000]");
  require(finite(stretching) && stretching >= 0, "stretching (K_s)", stretching, "[0, inf)");
  require(finite(bending) && bending >= 0, "bending (K_b)", bending, "[0, inf)");
  require(finite(excess_linear_density) && excess_linear_density >= 0, "excess_linear_density (rho_d)",
          excess_linear_density, "[0, inf) (0 = neutrally buoyant; a negative excess mass has no explicit dynamics)");
  require(finite(damping) && damping >= 0, "damping", damping, "[0, inf)");
  require(finite(substep_safety) && substep_safety > 0 && substep_safety <= 1, "substep_safety", substep_safety,
          "(0, 1]");
  require(base_position.allFinite(), "base_position (a component)", base_position.sum(), "finite");
  require(base_normal.allFinite() && base_normal.norm() > 0, "|base_normal|", base_normal.norm(), "(0, inf)");
  const Eigen::Vector3d n = base_normal.normalized();
  const double in_plane = (reference_direction - reference_direction.dot(n) * n).norm();
  require(reference_direction.allFinite() && in_plane > 1e-8 * reference_direction.norm(),
          "|reference_direction projected on the wall plane|", in_plane,
          "(0, inf): it must not be parallel to base_normal");
  if (base == BaseCondition::RotationalSpring) {
    require(bending > 0, "bending (K_b) with a rotational-spring base", bending,
            "(0, inf): the moment balance K_b kappa(0) = M(theta) needs K_b > 0");
    require(std::isfinite(spring.k) && std::isfinite(spring.alpha), "spring.k + spring.alpha", spring.k + spring.alpha,
            "finite");
  }
}

Filament::Points straight_configuration(const FilamentParameters& p, const Eigen::Vector3d& direction) {
  p.validate();
  if (!(direction.allFinite() && direction.norm() > 0))
    throw std::invalid_argument("straight_configuration: direction must be finite and non-zero");
  const Eigen::Vector3d d = direction.normalized();
  Filament::Points x(3, p.segments + 1);
  const double ds = p.length / p.segments;
  for (int i = 0; i <= p.segments; ++i) x.col(i) = p.base_position + (i * ds) * d;
  return x;
}

// Segment j carries the load of everything beyond its midpoint, F_j = q (L - s_{j+1/2})
// (the tip point carries half a segment), and eq. 54 gives F = K_s (lambda - 1) lambda.
Filament::Points prestretched_configuration(const FilamentParameters& p, const Eigen::Vector3d& direction,
                                            double axial_load_density) {
  Filament::Points x = straight_configuration(p, direction);
  if (!(std::isfinite(axial_load_density) && axial_load_density >= 0 && p.stretching > 0))
    throw std::invalid_argument("prestretched_configuration: axial_load_density = " +
                                std::to_string(axial_load_density) + " must be >= 0 (and K_s > 0)");
  const Eigen::Vector3d d = direction.normalized();
  const double ds = p.length / p.segments;
  for (int j = 0; j < p.segments; ++j) {
    const double load = axial_load_density * (p.length - (j + 0.5) * ds);
    const double stretch = 0.5 * (1.0 + std::sqrt(1.0 + 4.0 * load / p.stretching));
    x.col(j + 1) = x.col(j) + (stretch * ds) * d;
  }
  return x;
}

Filament::Filament(const FilamentParameters& parameters)
    : Filament(parameters, straight_configuration(parameters, parameters.base_normal)) {}

Filament::Filament(const FilamentParameters& parameters, const Points& positions)
    : p_(parameters), n_(parameters.segments), ds_(parameters.length / parameters.segments) {
  p_.validate();
  wall_frame(p_, normal_, reference_, binormal_);
  const Eigen::Index np = n_ + 1;
  for (Points* m : {&x_, &u_, &f_ext_, &xn_, &un_, &x1_, &u1_, &a_, &f_int_, &drag_impulse_}) m->setZero(3, np);
  flux_.setZero(3, n_);
  curv_.setZero(3, n_ + 2);
  set_state(positions, Points::Zero(3, np));
  x_ref_ = x_;
}

void Filament::set_state(const Points& positions, const Points& velocities) {
  const Eigen::Index np = n_ + 1;
  if (positions.cols() != np || velocities.cols() != np)
    throw std::invalid_argument("Filament::set_state: expected " + std::to_string(np) + " points (N_b + 1), got " +
                                std::to_string(positions.cols()) + " positions and " +
                                std::to_string(velocities.cols()) + " velocities");
  if (!positions.allFinite() || !velocities.allFinite())
    throw std::invalid_argument("Filament::set_state: non-finite positions or velocities");
  const double offset = (positions.col(0) - p_.base_position).norm();
  if (offset > 1e-12 * p_.length)
    throw std::invalid_argument("Filament::set_state: point 0 must sit at base_position (it is " +
                                std::to_string(offset) + " away); the base is pinned");
  if (velocities.col(0).norm() != 0.0)
    throw std::invalid_argument("Filament::set_state: the pinned base must have zero velocity");
  x_ = positions;
  x_.col(0) = p_.base_position;
  u_ = velocities;
}

void Filament::set_reference_positions(const Points& reference) {
  if (reference.cols() != n_ + 1 || !reference.allFinite())
    throw std::invalid_argument("Filament::set_reference_positions: expected " + std::to_string(n_ + 1) +
                                " finite points, got " + std::to_string(reference.cols()));
  x_ref_ = reference;
}

void Filament::set_uniform_external_force_density(const Eigen::Vector3d& f) { f_ext_.colwise() = f; }

double Filament::lumped_length(Eigen::Index i) const {
  if (i < 0 || i > n_)
    throw std::out_of_range("Filament::lumped_length: point " + std::to_string(i) + " outside [0, " +
                            std::to_string(n_) + "]");
  return (i == 0 || i == n_) ? 0.5 * ds_ : ds_;
}

void Filament::add_point_force(Eigen::Index i, const Eigen::Vector3d& force) {
  f_ext_.col(i) += force / lumped_length(i);
}

double Filament::basal_angle(const Points& x) const {
  const Eigen::Vector3d d = x.col(1) - x.col(0);
  return std::atan2(normal_.cross(d).norm(), normal_.dot(d));
}

// X_ss(0) imposed by the base condition; C_0 = ds^2 X_ss(0) = X_1 - 2 X_0 + X_{-1}
// defines the ghost point X_{-1}.
//  * Hinged: X_{-1} = 2 X_0 - X_1 (zero moment).
//  * Clamped: X_{-1} is the mirror image of X_1 in the wall plane, so the central
//    difference (X_1 - X_{-1}) / 2ds lies along n and C_0 = 2 P (X_1 - X_0) with
//    P = I - n n^T carries no spurious curvature from stretching of the first segment.
//  * RotationalSpring: |X_ss(0)| = M(theta) / K_b (the moment balance), directed along
//    the in-plane normal N of the tangent that points away from n (a positive moment
//    bends the filament further in the direction it rotated: a cantilever with a tip
//    load has kappa(0) = F L / K_b > 0). theta per SpringAngle.
Eigen::Vector3d Filament::base_curvature_vector(const Points& x) const {
  const Eigen::Vector3d d = x.col(1) - x.col(0);
  switch (p_.base) {
  case BaseCondition::Hinged:
    return Eigen::Vector3d::Zero();
  case BaseCondition::Clamped:
    return 2.0 * (d - d.dot(normal_) * normal_) / (ds_ * ds_);
  case BaseCondition::RotationalSpring:
    return p_.spring_angle == SpringAngle::AtWall ? spring_curvature_at_wall(d) : spring_curvature_first_segment(d);
  }
  return Eigen::Vector3d::Zero();
}

// theta from the first segment t: with t = cos(th) n + sin(th) e the normal is
// N = -sin(th) n + cos(th) e = (cos(th) t - n) / sin(th), written so that
// M(theta) / sin(theta) = (M / theta) (theta / sin(theta)) stays smooth at theta = 0.
Eigen::Vector3d Filament::spring_curvature_first_segment(const Eigen::Vector3d& first) const {
  const double theta = std::atan2(normal_.cross(first).norm(), normal_.dot(first));
  const double moment_over_sin = p_.spring.moment_per_angle(theta, p_.length) * theta_over_sin(theta);
  return (moment_over_sin / p_.bending) * (std::cos(theta) * first.normalized() - normal_);
}

// theta(0) at the wall. In the plane of n and the first segment D (length l, angle
// phi_s from n, in-plane unit e), the tangent at s = 0 is t0 = cos(phi) n + sin(phi) e and
// the ghost C_0 = c N0 with c = ds^2 M(phi) / K_b. Requiring the central difference
// X_1 - X_{-1} = 2 D - C_0 to lie along t0 gives 2 l sin(phi_s - phi) = ds^2 M(phi) / K_b,
// whose left side falls and right side rises on [0, phi_s] for a restoring spring: one
// root, found by safeguarded Newton. If the spring no longer restores at phi_s (the
// literal Resnick alpha beyond 2.6 deg) the root is searched on [phi_s, pi]; failing
// that the first-segment angle is used.
Eigen::Vector3d Filament::spring_curvature_at_wall(const Eigen::Vector3d& first) const {
  const Eigen::Vector3d in_plane = first - first.dot(normal_) * normal_;
  const double side = in_plane.norm();
  if (side == 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d e = in_plane / side;
  const double l = first.norm(), phi_s = std::atan2(side, first.dot(normal_));
  const double a = ds_ * ds_ / p_.bending;
  auto residual = [&](double phi) { return 2.0 * l * std::sin(phi_s - phi) - a * p_.spring.moment(phi, p_.length); };
  auto slope = [&](double phi) { return -2.0 * l * std::cos(phi_s - phi) - a * p_.spring.stiffness(phi, p_.length); };
  double lo = 0.0, hi = phi_s;
  if (residual(hi) > 0.0) {
    lo = phi_s;
    hi = M_PI;
  }
  double phi = phi_s;
  if (residual(lo) >= 0.0 && residual(hi) <= 0.0) {
    const double k0 = p_.spring.stiffness(0.0, p_.length);
    phi = std::clamp(phi_s / (1.0 + a * k0 / (2.0 * l)), lo, hi);  // the linear root
    for (int it = 0; it < 60; ++it) {
      const double r = residual(phi);
      (r > 0.0 ? lo : hi) = phi;
      double next = phi - r / slope(phi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket
      const bool converged = std::abs(next - phi) <= 1e-15 * (1.0 + phi);
      phi = next;
      if (converged || hi - lo <= 1e-15 * (1.0 + phi)) break;
    }
  }
  const Eigen::Vector3d n0 = -std::sin(phi) * normal_ + std::cos(phi) * e;
  return (p_.spring.moment(phi, p_.length) / p_.bending) * n0;
}

double Filament::basal_angle_at_wall(const Points& x) const {
  const Eigen::Vector3d central = 2.0 * (x.col(1) - x.col(0)) - ds_ * ds_ * base_curvature_vector(x);
  return std::atan2(normal_.cross(central).norm(), normal_.dot(central));
}

// Tension (eq. 52-54) and bending (eq. 52) force per length at points 1..N.
// Tension: flux_j = T_{j+1/2} (X_{j+1} - X_j) / ds on segment j; the free tip has T = 0
// at s = L, imposed at the node by the mirror ghost flux (flux_N = -flux_{N-1}), which
// gives -2 flux_{N-1} / ds there (the tip point carries half a segment).
// Bending: with C_i = X_{i+1} - 2 X_i + X_{i-1}, the 5-point stencil is
// X_{i+2} - 4 X_{i+1} + 6 X_i - 4 X_{i-1} + X_{i-2} = C_{i-1} - 2 C_i + C_{i+1}.
// The free tip (eq. 103) has the ghosts X_{N+1} = 2 X_N - X_{N-1} (X_ss = 0) and
// X_{N+2} = 2 X_{N+1} - 2 X_{N-1} + X_{N-2} (central X_sss = 0), which give C_N = 0 and
// C_{N+1} = C_{N-1}; the base enters through C_0 (base_curvature_vector).
void Filament::internal_force_density(const Points& x, Points& f) {
  const double inv_ds = 1.0 / ds_, ks_per_ds = p_.stretching * inv_ds;
  for (int j = 0; j < n_; ++j) {  // multiplications only: this loop dominates the step
    const Eigen::Vector3d d = x.col(j + 1) - x.col(j);
    flux_.col(j) = (ks_per_ds * (d.norm() * inv_ds - 1.0)) * d;
  }
  curv_.col(0) = (ds_ * ds_) * base_curvature_vector(x);
  for (int i = 1; i < n_; ++i) curv_.col(i) = x.col(i + 1) - 2.0 * x.col(i) + x.col(i - 1);
  curv_.col(n_).setZero();
  curv_.col(n_ + 1) = curv_.col(n_ - 1);

  const double bend = p_.bending * inv_ds * inv_ds * inv_ds * inv_ds;
  f.col(0).setZero();
  for (int i = 1; i <= n_; ++i) {
    const Eigen::Vector3d tension =
        (i < n_ ? flux_.col(i) - flux_.col(i - 1) : Eigen::Vector3d(-2.0 * flux_.col(n_ - 1))) * inv_ds;
    f.col(i) = tension - bend * (curv_.col(i - 1) - 2.0 * curv_.col(i) + curv_.col(i + 1));
  }
}

void Filament::elastic_force_density(Points& out) {
  out.resize(3, n_ + 1);
  internal_force_density(x_, out);
}

void Filament::set_drag(const Eigen::VectorXd& coefficient, const Points& target_velocity) {
  const Eigen::Index np = n_ + 1;
  if (coefficient.size() != np || target_velocity.cols() != np)
    throw std::invalid_argument("Filament::set_drag: expected " + std::to_string(np) +
                                " coefficients and target velocities, got " + std::to_string(coefficient.size()) +
                                " and " + std::to_string(target_velocity.cols()));
  if (!(coefficient.allFinite() && (coefficient.array() >= 0).all() && target_velocity.allFinite()))
    throw std::invalid_argument("Filament::set_drag: coefficients must be finite and >= 0, "
                                "target velocities finite");
  drag_coefficient_ = coefficient;
  drag_target_ = target_velocity;
}

void Filament::clear_drag() { drag_coefficient_.resize(0); }

void Filament::accelerations(const Points& x, const Points& u, Points& a) {
  internal_force_density(x, f_int_);
  const double inv_rho = 1.0 / p_.excess_linear_density;
  a = inv_rho * (f_int_ + f_ext_ - p_.damping * u);
  a.col(0).setZero();  // the base is pinned
}

void Filament::require_inertia() const {
  if (p_.excess_linear_density > 0) return;
  throw std::logic_error("Filament::step: rho_d = 0 (neutrally buoyant) leaves eq. 50 without inertia; the "
                         "filament cannot be advanced on its own: move its points with the IB-interpolated fluid "
                         "velocity and spread elastic_force_density() instead");
}

void Filament::check_finite(double dt) const {
  // One vectorised sum instead of a test per entry: NaN and inf propagate into it.
  if (std::isfinite(x_.sum() + u_.sum())) return;
  throw FilamentUnstable(fmt::format(
      "Filament step went non-finite at t = {:g} with dt = {:g} (estimated limit {:g}), K_s = {:g}, K_b = {:g}, "
      "rho_d = {:g}, N_b = {}: reduce dt or use advance()",
      time_, dt, critical_time_step(), p_.stretching, p_.bending, p_.excess_linear_density, n_));
}

// SSP-RK3 (Shu-Osher form, eq. 55-60) on (X, U) with dX/dt = U, dU/dt = a(X, U).
void Filament::step(double dt) {
  require_inertia();
  if (!(std::isfinite(dt) && dt > 0))
    throw std::invalid_argument("Filament::step: dt = " + std::to_string(dt) + " must be finite and > 0");
  if (has_drag())
    imex_drag_step(dt);
  else
    rk3_step(dt);
  time_ += dt;
  check_finite(dt);
}

void Filament::rk3_step(double dt) {
  xn_ = x_;
  un_ = u_;
  accelerations(x_, u_, a_);
  x1_ = xn_ + dt * un_;  // eq. 56
  u1_ = un_ + dt * a_;   // eq. 55
  accelerations(x1_, u1_, a_);
  x1_ = 0.75 * xn_ + 0.25 * (x1_ + dt * u1_);  // eq. 58 (X^(2), uses U^(1))
  u1_ = 0.75 * un_ + 0.25 * (u1_ + dt * a_);   // eq. 57
  accelerations(x1_, u1_, a_);
  x_ = (1.0 / 3.0) * xn_ + (2.0 / 3.0) * (x1_ + dt * u1_);  // eq. 60
  u_ = (1.0 / 3.0) * un_ + (2.0 / 3.0) * (u1_ + dt * a_);   // eq. 59
}

void Filament::imex_drag_step(double dt) {
  internal_force_density(x_, f_int_);
  const double rho = p_.excess_linear_density;
  for (Eigen::Index i = 1; i <= n_; ++i) {
    const double c = drag_coefficient_[i];
    const Eigen::Vector3d explicit_force = f_int_.col(i) + f_ext_.col(i) - p_.damping * u_.col(i);
    u_.col(i) = (rho * u_.col(i) + dt * (explicit_force + c * drag_target_.col(i))) / (rho + dt * c);
    drag_impulse_.col(i) += (dt * c) * (drag_target_.col(i) - u_.col(i));
    x_.col(i) += dt * u_.col(i);
  }
}

double Filament::critical_time_step() const {
  const double rho = p_.excess_linear_density;
  if (!(rho > 0)) return 0.0;
  double max_stretch = 1.0;
  for (int j = 0; j < n_; ++j) max_stretch = std::max(max_stretch, (x_.col(j + 1) - x_.col(j)).norm() / ds_);
  const double ds2 = ds_ * ds_;
  double omega2 = 16.0 * p_.bending / (ds2 * ds2) + 4.0 * p_.stretching * (2.0 * max_stretch - 1.0) / ds2;
  // The AtWall spring ghost is bounded by the clamped one (c <= 2 |P D|): no extra term.
  if (p_.base == BaseCondition::RotationalSpring && p_.spring_angle == SpringAngle::FirstSegment) {
    // dM/dtheta is linear in |theta|: its largest magnitude on [0, theta + 0.2] sits at an end.
    const double theta = basal_angle(x_);
    const double k_spring =
        std::max(std::abs(p_.spring.stiffness(0.0, p_.length)), std::abs(p_.spring.stiffness(theta + 0.2, p_.length)));
    omega2 += k_spring / (ds2 * ds_);
  }
  omega2 /= rho;
  if (has_drag()) {  // IMEX: omega^2 dt^2 < 4 + 2 (c_min / rho) dt
    const double rate = drag_coefficient_.tail(n_).minCoeff() / rho;
    return omega2 > 0 ? (rate + std::sqrt(rate * rate + 4.0 * omega2)) / omega2 : INFINITY;
  }
  const double drag_rate = p_.damping / rho;
  omega2 += drag_rate * drag_rate;
  return omega2 > 0 ? std::sqrt(3.0 / omega2) : INFINITY;
}

double Filament::stable_time_step() const { return p_.substep_safety * critical_time_step(); }

std::int64_t Filament::advance(double dt_fluid) {
  require_inertia();
  if (!(std::isfinite(dt_fluid) && dt_fluid > 0))
    throw std::invalid_argument("Filament::advance: dt_fluid = " + std::to_string(dt_fluid) +
                                " must be finite and > 0");
  const double dt_stable = stable_time_step();
  const auto n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(dt_fluid / dt_stable)));
  const double dt = dt_fluid / static_cast<double>(n);
  for (std::int64_t k = 0; k < n; ++k) step(dt);
  return n;
}

}  // namespace biofsi::structure
