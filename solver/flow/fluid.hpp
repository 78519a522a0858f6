#pragma once
// The lattice Boltzmann fluid of a scene: populations (AA pattern), the
// collision variant chosen at run time from the compiled set, boundary links
// and on-node boundaries, and an optional force field (immersed bodies).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "boundary/faces.hpp"
#include "boundary/links.hpp"
#include "boundary/on_node.hpp"
#include "lattice/equilibrium.hpp"
#include "lbm/collision.hpp"
#include "lbm/lattice_storage.hpp"
#include "lbm/model.hpp"
#include "lbm/power_law_tau.hpp"

namespace biofsi::flow {

using lattice::Populations;
using lattice::Vec3;
using lbm::Extent;

struct FluidSetup {
  Extent extent;
  lbm::Collision collision = lbm::Collision::bgk;
  lbm::Forcing forcing = lbm::Forcing::none;
  lbm::Viscosity viscosity = lbm::Viscosity::newtonian;
  lbm::CollisionParams params;
  boundary::FaceConditions faces{};  // all periodic by default
};

// A cell that went unstable: where, and the local tau and Mach number.
struct Instability {
  bool found = false;
  int x = 0, y = 0, z = 0;
  double rho = 0, speed = 0, mach = 0, tau = 0;
  std::string describe(long step) const;
};

class Fluid {
public:
  explicit Fluid(FluidSetup setup);

  const FluidSetup& setup() const { return setup_; }
  const Extent& extent() const { return setup_.extent; }
  // tau of the power-law fluid as a function of gammadot * tau (the kernel's table).
  const lbm::PowerLawTau& power_law_tau() const { return power_law_tau_; }
  long time() const { return time_; }

  // Sets every cell to the equilibrium of the given density and velocity.
  void initialize(const std::function<void(int, int, int, double&, Vec3&)>& field);
  void initialize_uniform(double rho, const Vec3& u);
  // Sets one cell's current (incoming) populations.
  void set_populations(int x, int y, int z, const Populations& f);

  // One time step: stream-collide, then boundary links, then on-node boundaries
  // (solver/README.md: One time step of Fluid).
  void step();

  // The current (pre-collision) populations and their moments.
  Populations populations(int x, int y, int z) const;
  lbm::CellMoments moments(int x, int y, int z) const;  // velocity with the half force (eq. 19)
  Vec3 unforced_velocity(int x, int y, int z) const;    // u* = sum c f / rho (eq. 64-65)
  double local_tau(int x, int y, int z) const;
  // Deviatoric stress (eq. 46 with the forcing correction; INTERPRETATIONS.md: LBM: strain
  // rate and stress with a body force):
  // xx yy zz xy yz xz, in lattice units.
  std::array<double, 6> deviatoric_stress(int x, int y, int z) const;

  // The uniform force density (Forcing::uniform), or the uniform part added to the field
  // (Forcing::field: the force on a cell is force_field + this, so a drive that changes every
  // step costs nothing per cell, and the field holds only what immersed bodies spread).
  void set_uniform_force(const Vec3& force);
  // Force density field (Forcing::field), indexed by storage().index(x, y, z).
  std::vector<double>& force_field(int axis) { return force_[axis]; }
  const std::vector<double>& force_field(int axis) const { return force_[axis]; }
  Vec3 force_at(int x, int y, int z) const;

  // Scans the domain for a non-finite or runaway cell (speed above max_speed).
  Instability find_instability(double max_speed) const;

  const lbm::LatticeStorage& storage() const { return storage_; }
  lbm::LatticeStorage& storage() { return storage_; }
  using OnNodeSite = boundary::OnNodeSite;  // a boundary node rebuilt by an on-node condition
  // For checkpoints (flow/checkpoint.hpp): the on-node sites' history and the time.
  const std::vector<OnNodeSite>& on_node_sites() const { return sites_; }
  std::vector<OnNodeSite>& on_node_sites_for_restart() { return sites_; }
  void restore_time(long t) { time_ = t; }

  struct Region {
    int x0, x1, y0, y1, z0, z1;
  };

private:
  FluidSetup setup_;
  lbm::PowerLawTau power_law_tau_;  // built from setup_.params.power_law
  lbm::LatticeStorage storage_;
  boundary::LinkLists links_;
  std::vector<OnNodeSite> sites_;
  Region bulk_;
  std::array<std::vector<double>, 3> force_;
  long time_ = 0;
  using StepFunction = void (*)(Fluid&, int parity);
  StepFunction step_even_ = nullptr, step_odd_ = nullptr;

  template <class Var, int parity>
  friend void step_variant(Fluid&, int);
  friend void rebuild_sites(Fluid&, std::vector<OnNodeSite>&, int);
  void build_on_node_sites();
};

}  // namespace biofsi::flow
