#pragma once
// A (nearly) inextensible elastic filament (the primary cilium, thesis section 2.2):
//
//   rho_d X_tt = d/ds [T(s) X_s] - K_b X_ssss + f_ext            (eq. 50)
//   T = K_s (|X_s| - 1)                                            (eq. 51)
//
// discretised on N_b + 1 Lagrangian points X_0..X_N (N = N_b) with ds = L / N_b:
// tension at the segment midpoints (eq. 52-54), bending with the 5-point stencil
// (eq. 52) closed by ghost points, and advanced with the three-step SSP Runge-Kutta
// scheme (eq. 55-60). X_0 is pinned at the base position.
//
// Boundary conditions through ghost points (all derived in filament.cpp):
//  * free tip, eq. 103: X_ss = X_sss = 0 and T = 0 at s = L;
//  * base: Hinged (X_ss = 0, the pendulum of thesis 3.2), Clamped (X_s along the wall
//    normal) or RotationalSpring (K_b kappa(0) = M(theta), see basal_spring.hpp).
// With the hinged or clamped base these ghosts make the scheme the exact gradient of a
// discrete energy with the trapezoid weights w_i (w_N = 1/2: the tip point carries half
// a segment); the spring ghost sets a moment from theta and is conservative only to
// O(stretch). Every force density f_i acting on point i is a force f_i lumped_length(i);
// an IB coupling must spread point forces with the same weights.
//
// Neutral buoyancy, rho_d = 0 (eq. 50 with rho_c = rho): the filament has no inertia
// and eq. 50 becomes the force balance 0 = f_elastic + F_fluid. The filament can then
// not be advanced on its own: the IB coupling must move the points with the fluid
// velocity (Zhu & Peskin) and spread elastic_force_density(). step()/advance() refuse
// rho_d = 0 with that message; the elastic force itself is available for any rho_d.
//
// The filament is small (N_b ~ 20-100) but sub-cycled many times per fluid step, so
// step() works in preallocated storage and never allocates.
#include <cstdint>
#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of the wall frame

#include "structure/basal_spring.hpp"
#include "structure/filament_diagnostics.hpp"

namespace biofsi::structure {

enum class BaseCondition {
  Hinged,            // pinned, zero moment: X_ss(0) = 0
  Clamped,           // pinned, tangent along the wall normal
  RotationalSpring,  // pinned, K_b kappa(0) = M(theta) (eq. 76/104 read as a moment balance)
};

// Which basal angle the spring condition K_b kappa(0) = M(theta) uses.
enum class SpringAngle {
  // theta = angle between the first segment X_1 - X_0 and the wall normal (the plainest
  // reading of the basal rotation). That angle sits at s = ds/2, so the condition is only
  // first order:
  // measured tip-deflection error 5.8 % at N_b = 20 for k L^2 / K_b = 11, halving with
  // N_b. It also adds a spring stiffness (dM/dtheta)/ds^3 to the explicit step limit.
  FirstSegment,
  // theta(0) = angle of the central difference (X_1 - X_{-1}) / 2ds through the ghost
  // point at the wall itself: the ghost and theta(0) are solved together (one scalar
  // Newton solve per force evaluation). Second order in ds, tends to the clamped ghost
  // for a stiff spring, and leaves the step limit at the bending one.
  AtWall,
};

struct FilamentParameters {
  double length = 1.0;        // L [m]
  int segments = 20;          // N_b, points = N_b + 1, allowed [4, 100000]
  double stretching = 1.0e3;  // K_s [N], eq. 51; large -> nearly inextensible
  double bending = 0.0;       // K_b [N m^2]
  // rho_d = (rho_c - rho) A [kg/m], eq. 50; 0 = neutral. (Table 4.1 prints rho_c A =
  // 8.72e-12 kg/m; for d = 0.2 um, (1110 - 1000) pi d^2/4 = 3.46e-12: the caller chooses,
  // INTERPRETATIONS.md: Cilium: linear density.)
  double excess_linear_density = 1.0;
  // Numerical drag per length [N s/m^2] (force density -c U). Not in the thesis: only a
  // device to relax to a static state. 0 for physical runs.
  double damping = 0.0;
  BaseCondition base = BaseCondition::Hinged;
  BasalSpring spring;  // used with BaseCondition::RotationalSpring (needs K_b > 0)
  SpringAngle spring_angle = SpringAngle::FirstSegment;
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  // Wall normal: the direction the undeformed filament points (for the pendulum: down).
  Eigen::Vector3d base_normal = Eigen::Vector3d::UnitZ();
  // A direction in the wall plane that gives signs to angles and curvatures (positive =
  // rotation from the normal towards it, e.g. the flow direction).
  Eigen::Vector3d reference_direction = Eigen::Vector3d::UnitX();
  // advance() sub-steps at this fraction of the estimated stability limit, (0, 1].
  double substep_safety = 0.9;

  // Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
};

// Thrown when a step produces a non-finite state (an explicit step above the limit).
class FilamentUnstable : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Filament {
public:
  using Points = Eigen::Matrix3Xd;  // column i = point i

  // Straight along the wall normal, at rest.
  explicit Filament(const FilamentParameters& parameters);
  // Given initial positions (column 0 must sit at the base), at rest.
  Filament(const FilamentParameters& parameters, const Points& positions);

  const FilamentParameters& parameters() const { return p_; }
  int segments() const { return n_; }
  Eigen::Index points() const { return n_ + 1; }
  double ds() const { return ds_; }
  double time() const { return time_; }
  const Eigen::Vector3d& normal() const { return normal_; }
  const Eigen::Vector3d& reference_direction() const { return reference_; }
  // normal x reference: the axis about which positive angles turn.
  const Eigen::Vector3d& binormal() const { return binormal_; }

  const Points& positions() const { return x_; }
  const Points& velocities() const { return u_; }
  // The configuration the tip deflection is measured from (the initial one).
  const Points& reference_positions() const { return x_ref_; }
  // Replaces positions and velocities (base point checked, its velocity must be 0).
  void set_state(const Points& positions, const Points& velocities);
  void set_time(double t) { time_ = t; }
  // Makes the current positions the reference for the tip deflection.
  void reset_reference() { x_ref_ = x_; }
  // Restores a saved reference (checkpoints); the column count must match.
  void set_reference_positions(const Points& reference);

  // External force per unit length [N/m] on each point, set by the caller (hydrodynamic
  // force, gravity rho g, ...); held constant through step()/advance().
  Points& external_force_density() { return f_ext_; }
  const Points& external_force_density() const { return f_ext_; }
  void set_uniform_external_force_density(const Eigen::Vector3d& f);
  // Adds a point force [N] at point i as the density F / lumped_length(i).
  void add_point_force(Eigen::Index i, const Eigen::Vector3d& force);

  // A drag towards a given velocity, -c_i (U_i - W_i) per unit length [N s/m^2 times m/s].
  // The immersed-boundary coupling uses it for the direct-forcing force (eq. 66) as a
  // function of the filament's own velocity: c_i = 2 lambda_i rho_i dV_i / (dt l_i), W = U*.
  // For the cilium of Table 4.1 it is stiff: c / rho_d ~ 1e3 per fluid step, so RK3
  // (eq. 55-60) would need ~1e3 sub-steps. While a drag is set, step() therefore uses the
  // IMEX Euler step: drag implicit, elastic and external forces explicit,
  //     (rho_d + dt c) U' = rho_d U + dt (f_el(X) + f_ext + c W),   X' = X + dt U',
  // which is stable for dt^2 omega^2 < 4 + 2 c dt / rho_d (omega: the elastic frequency
  // of critical_time_step) and exact in the overdamped limit (U' = W + f / c: the
  // mobility of a light filament in a viscous fluid), first order in dt. The drag's
  // impulse is accumulated so the fluid can be given exactly the opposite momentum.
  void set_drag(const Eigen::VectorXd& coefficient, const Points& target_velocity);
  void clear_drag();
  bool has_drag() const { return drag_coefficient_.size() > 0; }
  // Sum over steps of dt c (W - U') per unit length [N s/m] since the last reset: exactly
  // the momentum the drag gave each point.
  const Points& drag_impulse() const { return drag_impulse_; }
  void reset_drag_impulse() { drag_impulse_.setZero(); }
  // Length of filament that point i represents: ds, ds/2 at the tip (and base).
  double lumped_length(Eigen::Index i) const;

  // Tension + bending force per length at the current positions (column 0, the pinned
  // base, is left 0: its reaction is not computed). Valid for any rho_d, incl. 0.
  void elastic_force_density(Points& out);
  // X_ss at the base as the boundary condition imposes it through the ghost point.
  Eigen::Vector3d base_curvature_vector() const { return base_curvature_vector(x_); }
  // Unsigned basal rotation: angle between the first segment and the wall normal.
  double basal_angle() const { return basal_angle(x_); }
  // Unsigned angle of the tangent at s = 0 itself, (X_1 - X_{-1}) / 2ds through the ghost
  // point (hinged: = basal_angle(); clamped: 0; spring with AtWall: the spring's theta).
  double basal_angle_at_wall() const { return basal_angle_at_wall(x_); }

  // One SSP-RK3 step (eq. 55-60). Throws FilamentUnstable on a non-finite state and
  // std::logic_error for rho_d = 0.
  void step(double dt);
  // Estimated explicit stability limit of step() at the current state (see filament.cpp):
  //   dt_crit = sqrt(3) / omega_max, omega_max^2 = (16 K_b/ds^4 + k_spring/ds^3
  //             + 4 K_s/ds^2) / rho_d + (c/rho_d)^2   (k_spring: FirstSegment only),
  // i.e. C = sqrt(3)/4 for bending (dt = C ds^2 sqrt(rho_d/K_b)) and C = sqrt(3)/2 for
  // tension (dt = C ds sqrt(rho_d/K_s)); tests/structure measure these. With a drag (IMEX
  // step): the root of omega^2 dt^2 = 4 + 2 c_min dt / rho_d, c_min the smallest drag
  // coefficient of the free points (omega without the damping term).
  double critical_time_step() const;
  // substep_safety * critical_time_step().
  double stable_time_step() const;
  // Advances by dt_fluid in n = ceil(dt_fluid / stable_time_step()) equal sub-steps;
  // returns n.
  std::int64_t advance(double dt_fluid);

  // Computed on demand (allocates; not for the inner loop).
  FilamentDiagnostics diagnostics() const;
  // -sum_i lumped_length(i) f_ext,i . X_i: the potential energy of the external force if
  // it is a constant field (gravity), for energy balances.
  double constant_force_potential() const;

private:
  Eigen::Vector3d base_curvature_vector(const Points& x) const;
  double basal_angle(const Points& x) const;
  double basal_angle_at_wall(const Points& x) const;
  Eigen::Vector3d spring_curvature_first_segment(const Eigen::Vector3d& first) const;
  Eigen::Vector3d spring_curvature_at_wall(const Eigen::Vector3d& first) const;
  void internal_force_density(const Points& x, Points& f);
  void accelerations(const Points& x, const Points& u, Points& a);
  void check_finite(double dt) const;
  void rk3_step(double dt);
  void imex_drag_step(double dt);
  void require_inertia() const;

  FilamentParameters p_;
  int n_;
  double ds_;
  double time_ = 0.0;
  Eigen::Vector3d normal_, reference_, binormal_;
  Points x_, u_, x_ref_, f_ext_;
  // Workspace of step(): stage states, accelerations, forces, segment fluxes, moments.
  Points xn_, un_, x1_, u1_, a_, f_int_, flux_, curv_;
  // The drag of set_drag (empty coefficient: none) and its accumulated impulse.
  Eigen::VectorXd drag_coefficient_;
  Points drag_target_, drag_impulse_;
};

// N_b + 1 points on a straight line from the base along `direction`, spacing L/N_b.
Filament::Points straight_configuration(const FilamentParameters& parameters, const Eigen::Vector3d& direction);
// The same line, each segment stretched so that its tension (eq. 54) carries a uniform
// axial load density q [N/m] pulling away from the base: the static axial state of a
// hanging rope (q = rho g cos(theta)). Starting a swing from it avoids the axial ringing
// (and the compressed, K_b = 0-unstable tip segments) of releasing an unstretched rope.
Filament::Points prestretched_configuration(const FilamentParameters& parameters, const Eigen::Vector3d& direction,
                                            double axial_load_density);

}  // namespace biofsi::structure
