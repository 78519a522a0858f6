#pragma once
// A DPD fluid advanced with the modified velocity-Verlet scheme of Groot & Warren (1997)
// (thesis eq. 82 and refs. [149, 150]):
//   r(t+dt) = r + dt v + dt^2/2 f/m
//   v~      = v + lambda dt f/m                (predicted velocity, lambda = 0.5 here)
//   f(t+dt) = f(r(t+dt), v~(t+dt))
//   v(t+dt) = v + dt/2 (f(t) + f(t+dt))/m
// Frozen particles (walls) take part in the forces but are never moved.
#include <functional>
#include <memory>
#include <vector>

#include "dpd/box.hpp"
#include "dpd/neighbour_list.hpp"
#include "dpd/pair_force.hpp"
#include "dpd/parameters.hpp"
#include "dpd/particles.hpp"

namespace biofsi::dpd {

class WallGeometry;

class Simulation {
public:
  Simulation(const Box& box, const Parameters& params, Particles particles);

  // External force per mobile particle (F_e of eq. 77): a uniform vector ...
  void set_body_force(const Vec3& force) { body_force_ = force; }
  // ... plus an optional field of position (e.g. along a curved vessel's centreline). It is
  // called once per particle and step, from several threads: it must be thread-safe.
  void set_body_force_field(std::function<Vec3(const Vec3&)> field) { field_ = std::move(field); }
  // Stops mobile particles from entering phi > 0 of the geometry: a particle that crossed
  // phi = 0 is mirrored back and its velocity reversed (bounce-back, no slip). nullptr: none.
  void set_reflecting_boundary(std::shared_ptr<const WallGeometry> geometry);
  // Particles of these types are reflected specularly instead (only the normal velocity
  // reverses): the vertices of a membrane, whose bounce-back at a fast-moving contact would
  // throw one vertex against the flow while its neighbours follow it, tearing the springs.
  void set_specular_types(const std::vector<int>& types);
  // Forces of other models (a cell membrane on its vertex particles, adhesion bonds):
  // called after the pair and body forces at every force evaluation, it adds to
  // particles.fx/fy/fz (find particles by id: the order changes). Empty: none.
  using ForceHook = std::function<void(Particles&)>;
  void set_external_forces(ForceHook hook) {
    hook_ = std::move(hook);
    forces_current_ = false;
  }
  // Stiff forces on a few particles (a membrane and its bonds), sub-cycled inside each step
  // (impulse r-RESPA, Tuckerman, Berne & Martyna 1992): the particles with these ids get
  // their slow forces (pair, body, the external hook) as half kicks at the two ends of the
  // step and, in between, `substeps` velocity-Verlet steps of dt/substeps under the fast
  // forces alone. `fast` gets their positions (columns in the order of `ids`, wrapped into
  // the box) and sets their forces. The rest of the fluid steps as before.
  using FastForces = std::function<void(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& f)>;
  void set_fast_forces(std::vector<std::uint32_t> ids, int substeps, FastForces fast);
  // The same with the number of sub-steps adapted to the fast forces at every step:
  // `frequency` returns an upper bound of their highest angular frequency at the positions
  // x (as `fast` gets them), and the step takes n = ceil(omega dt / phase) sub-steps,
  // clamped to [minimum, maximum]. A step whose fast forces throw std::domain_error (a
  // spring past its limit) is redone from its start with twice the sub-steps, up to
  // maximum; at maximum the error propagates. A membrane then pays for its stiffest
  // moments (a spring near l_max, where the WLC stiffness grows as (1 - x)^-3) only while
  // they last.
  struct AdaptiveSubsteps {
    int minimum = 1;
    int maximum = 1;
    double phase = 0.1;  // omega h per sub-step (velocity Verlet is stable below 2)
  };
  using FastFrequency = std::function<double(const Eigen::Matrix3Xd& x)>;
  void set_fast_forces(std::vector<std::uint32_t> ids, AdaptiveSubsteps substeps, FastForces fast,
                       FastFrequency frequency);
  // Sub-steps of the last step (after any retry), and the most any step took.
  int last_fast_substeps() const { return last_substeps_; }
  int most_fast_substeps() const { return most_substeps_; }
  // A moving impermeable surface (a cell membrane between plasma and cytoplasm): called
  // after every position update, before the forces, it lists the particles whose paths over
  // the step (from step_start_position to the present position) met it, with their new
  // positions and velocities v -> factor v + shift (the same for the predicted velocity):
  // one bounce-back relative to a surface moving at u is factor -1, shift 2 u; riding with
  // the surface is factor 0, shift u.
  struct Bounce {
    std::size_t index;
    Vec3 position;
    Vec3 shift;
    double factor = -1.0;
  };
  using BounceHook = std::function<void(const Particles&, std::vector<Bounce>&)>;
  void set_moving_boundary(BounceHook hook) { bounce_hook_ = std::move(hook); }
  // Where particle i (present index) was at the start of the step in progress, as stored
  // (wrapped); kept only while a moving boundary is set, for its hook.
  Vec3 step_start_position(std::size_t i) const { return Vec3(sx_[i], sy_[i], sz_[i]); }

  void step();
  void run(long steps);
  // Forces at the current positions and velocities (done by step() when needed).
  void compute_forces();

  const Particles& particles() const { return p_; }
  // For changes between steps (velocities, new particles): forces and the neighbour list are
  // rebuilt at the next step.
  Particles& modify_particles();
  const Box& box() const { return box_; }
  const Parameters& parameters() const { return params_; }
  long step_count() const { return step_; }
  double time() const { return step_ * params_.dt; }
  long neighbour_list_builds() const { return builds_; }
  const NeighbourList& neighbour_list() const { return list_; }

  // Everything between two steps that decides the next ones (simulation_state.cpp): with it a
  // fresh Simulation of the same box, parameters and hooks continues bit for bit. The
  // neighbour list is not stored: it is rebuilt from the positions of its last build, in the
  // same particle order, which gives the same pairs in the same order.
  struct Resumable {
    Particles particles;                         // present order, forces at the present positions
    std::vector<double> list_x, list_y, list_z;  // positions at the last neighbour-list build
    Eigen::Matrix3Xd fast_x, fast_f;             // the fast forces' last positions and forces
    double largest_move2 = 0.0;
    long step = 0, builds = 0;
    int last_substeps = 0, most_substeps = 0;
    bool fast_forces_current = false;
  };
  // Only between steps, after at least one (the forces are current).
  Resumable resumable() const;
  void resume(Resumable state);

private:
  void advance_positions();
  void finish_velocities();
  void evaluate_forces();
  bool list_is_stale() const;
  void rebuild_neighbour_list();
  void pair_forces();
  void add_body_forces();
  bool reflect(std::size_t i);  // true when particle i was in the wall and got reflected
  void size_wall_clearance();
  void apply_bounces();
  void locate_fast_particles();
  void compute_fast_forces();
  void advance_fast_particles();
  int fast_substeps_for_step() const;
  void integrate_fast(int substeps, const Eigen::Matrix3Xd& start, const Eigen::Matrix3Xd& v_start, Eigen::Matrix3Xd& x,
                      Eigen::Matrix3Xd& v);
  void check_types() const;

  Box box_;
  Parameters params_;
  Particles p_;
  std::vector<PairCoefficients> coefficients_;  // [type_i * types + type_j]
  std::vector<double> wx_, wy_, wz_;            // predicted velocities v~ (same order as p_)
  std::vector<double> x0_, y0_, z0_;            // positions at the last list build
  double largest_move2_ = 0.0;                  // largest squared displacement since then
  CellList cells_;
  NeighbourList list_;
  Vec3 body_force_ = Vec3::Zero();
  std::function<Vec3(const Vec3&)> field_;
  ForceHook hook_;
  BounceHook bounce_hook_;
  FastForces fast_hook_;
  std::vector<std::uint32_t> fast_ids_, fast_index_;  // ids, and their current indices
  std::vector<std::uint8_t> is_fast_;                 // [index]
  AdaptiveSubsteps fast_substeps_;
  FastFrequency fast_frequency_;  // empty: always fast_substeps_.minimum
  int last_substeps_ = 0, most_substeps_ = 0;
  Eigen::Matrix3Xd fast_x_, fast_f_;
  bool fast_forces_current_ = false;
  bool fast_stale_ = true;  // indices to be looked up again (new or reordered particles)
  std::vector<Bounce> bounces_;
  std::vector<double> sx_, sy_, sz_;  // positions at the start of the step (moving boundary only)
  std::shared_ptr<const WallGeometry> wall_;
  std::vector<std::uint8_t> specular_;  // [type]: 1 = specular reflection
  // Where each particle last had its wall distance evaluated, and that distance (0: unknown).
  // signed_distance is 1-Lipschitz (a distance), so a particle still closer than this to that
  // point is in the fluid without evaluating it again: most steps skip the geometry.
  struct WallClearance {
    Vec3 at = Vec3::Zero();
    double distance = 0.0;
  };
  std::vector<WallClearance> clearance_;  // [index]; cleared when particles are reordered
  long step_ = 0;
  long builds_ = 0;
  bool forces_current_ = false;
  bool list_current_ = false;
};

}  // namespace biofsi::dpd
