#pragma once
// The immersed bodies of a scene and their coupling with the fluid, in the
// order of thesis Fig. 2.7 (the second strategy of 2.4, Huang et al.):
//   1. interpolate the unforced velocity U*(X) and rho(X) (eq. 65),
//   2. boundary force by direct forcing with Tao's lambda (eq. 66-67),
//   3. structure update (elastic bodies; a hook, nothing for prescribed motion),
//   4. spread the forces into the fluid force field (eq. 62), at the positions
//      the update left (supports are rebuilt only if a point moved),
//   5. fluid stream-collide with that field (Guo forcing: u = u* + F/2rho, eq. 19).
// The coupling owns the fluid's force field (Forcing::field): it rewrites it
// every spread, and an optional uniform background force goes to the field's
// uniform part (Fluid::set_uniform_force), so an oscillating drive costs no
// per-cell work (a scene with immersed bodies cannot also use Forcing::uniform).
// Lattice units (dx = dt = 1). Per step it visits only the supports: about
// 64 cells per point for h = 1 (4h per axis), and it does not allocate once
// the number of points is fixed.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "flow/fluid.hpp"
#include "ibm/points.hpp"
#include "ibm/support.hpp"

namespace biofsi::ibm {

struct CouplingOptions {
  // false: the explicit direct forcing of eq. 64 (lambda = 1), for comparison.
  bool tao_correction = true;
};

class Coupling {
public:
  // Hook for step 3: may move the points and set their velocities.
  using StructureUpdate = std::function<void(std::size_t body, LagrangianPoints&)>;
  struct Timing {
    double ib_seconds = 0, fluid_seconds = 0;
    long steps = 0;
  };

  // Throws std::invalid_argument unless the fluid uses Forcing::field.
  explicit Coupling(flow::Fluid& fluid, CouplingOptions options = {});

  std::size_t add_body(LagrangianPoints body);  // returns its index
  std::size_t body_count() const { return bodies_.size(); }
  LagrangianPoints& body(std::size_t b) { return bodies_.at(b).points; }
  const LagrangianPoints& body(std::size_t b) const { return bodies_.at(b).points; }

  void set_background_force(const Eigen::Vector3d& g);
  const Eigen::Vector3d& background_force() const { return background_; }

  // Steps 1-2: supports, U*, rho, lambda (recomputed when any point moved), F.
  void compute_forces();
  // Step 4: force field = sum over bodies of the spread forces (+ the uniform background).
  void spread_forces();
  // Steps 1-5.
  void step(const StructureUpdate& update = {});

  // Sum_n F_n dV_n = the total force body b put into the fluid this step
  // (equal to the sum of its spread field). The hydrodynamic force on the
  // body is minus this plus d/dt of the momentum of the fluid inside it (eq. 97).
  Eigen::Vector3d force_on_fluid(std::size_t b) const { return body(b).total_force(); }
  // The fluid velocity with the half force at body b's points (after
  // spread_forces: the no-slip residual is this minus body(b).velocity).
  void interpolate_fluid_velocity(std::size_t b, Eigen::Matrix3Xd& out);
  const Timing& timing() const { return timing_; }

private:
  struct Body {
    LagrangianPoints points;
    Support support;
    Eigen::Matrix3Xd support_at;  // positions the support was built for
    Eigen::Matrix3Xd lambda_at;   // positions lambda was computed for
  };
  void refresh_support(Body& b);
  void refresh_lambda();
  void reset_field();

  flow::Fluid& fluid_;
  Grid grid_;
  CouplingOptions options_;
  std::vector<Body> bodies_;
  Eigen::Vector3d background_ = Eigen::Vector3d::Zero();
  bool field_is_clear_ = false;          // false: the whole field must be zeroed once
  std::vector<std::ptrdiff_t> touched_;  // cells written by the last spread
  std::vector<double> scratch_;          // zero field for lambda
  std::vector<const Support*> lambda_supports_;
  std::vector<LagrangianPoints*> lambda_bodies_;
  Timing timing_;
};

}  // namespace biofsi::ibm
