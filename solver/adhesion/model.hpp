#pragma once
// The probabilistic receptor-ligand adhesion model of Hammer & Apte (thesis section 2.8):
// receptors on the cell (Eigen::Matrix3Xd, one column per receptor, e.g. chosen membrane
// vertices, see sites.hpp) and ligands on the wall (fixed at construction) form and break
// bonds by the Monte Carlo rule of eq. 89/90 with the rates of eq. 91/92; a bond is a
// Hookean spring (eq. 93) pulling receptor and ligand together.
//
// One step, at step index n (decisions use the state at the start of the step, so each
// receptor and ligand makes at most one transition per step):
//   * rupture: every existing bond of length l breaks if l >= d_off, otherwise if
//     xi_2 < P_off(l) (eq. 90);
//   * formation: every receptor that was free at the start of the step draws xi_1 for every
//     ligand free at the start of the step within l < d_on (found with LigandGrid);
//     the pair succeeds if xi_1 < P_on(l) (eq. 89). "At most one bond per receptor and per
//     ligand" (our choice; the thesis speaks of "free" ligands only, and one bond per
//     receptor keeps a receptor site a single molecule): successful pairs are accepted in
//     increasing order of the priority xi_1 / P_on, uniform on [0, 1) for every success so
//     no pair is favoured, ties broken by ids; a pair whose receptor or ligand is already
//     taken in this step is dropped.
// xi_1, xi_2 are counter-based (random.hpp): the bonds depend only on the seed, the step
// index, the positions and the bond state, not on the thread count or the visiting order.
#include <Eigen/Core>
#include <vector>

#include "adhesion/ligand_grid.hpp"
#include "adhesion/parameters.hpp"

namespace biofsi::adhesion {

struct Bond {
  int receptor = -1;
  int ligand = -1;
  long formed_step = 0;  // step index at which it formed
  bool operator==(const Bond&) const = default;
};

struct Rupture {
  Bond bond;
  long step = 0;        // step index at which it broke: lifetime = (step - formed_step) dt
  double length = 0.0;  // bond length at rupture
};

struct StepEvents {
  std::vector<Bond> formed;
  std::vector<Rupture> ruptured;
};

class AdhesionModel {
public:
  // `periods`: see LigandGrid (0 = open axis). Parameters are validated.
  AdhesionModel(const AdhesionParameters& parameters, int receptor_count, const Eigen::Matrix3Xd& ligands,
                const Vec3& periods = Vec3::Zero());

  // One Monte Carlo step at step index `step` with the receptors at `receptors`
  // (3 x receptor_count). Returns what formed and what broke.
  StepEvents step(const Eigen::Matrix3Xd& receptors, long step);

  // Adds the bond spring forces (eq. 93) to receptor_forces (3 x receptor_count) and, when
  // given, the opposite forces to ligand_forces (3 x ligand_count).
  void add_forces(const Eigen::Matrix3Xd& receptors, Eigen::Matrix3Xd& receptor_forces,
                  Eigen::Matrix3Xd* ligand_forces = nullptr) const;
  // Total spring energy of the bonds.
  double energy(const Eigen::Matrix3Xd& receptors) const;

  // Puts a bond in by hand (initial states, tests); both ends must be free.
  void form_bond(int receptor, int ligand, long step);

  const std::vector<Bond>& bonds() const { return bonds_; }  // sorted by receptor
  int bond_count() const { return static_cast<int>(bonds_.size()); }
  int ligand_of(int receptor) const { return ligand_of_[receptor]; }  // -1 if free
  int receptor_of(int ligand) const { return receptor_of_[ligand]; }  // -1 if free
  int receptor_count() const { return static_cast<int>(ligand_of_.size()); }
  int ligand_count() const { return static_cast<int>(receptor_of_.size()); }
  const Eigen::Matrix3Xd& ligands() const { return grid_.ligands(); }
  const AdhesionParameters& parameters() const { return parameters_; }
  // Receptor-minus-ligand separation of a bond (minimum image).
  Vec3 bond_vector(const Bond& b, const Eigen::Matrix3Xd& receptors) const;

  // The formation search runs on OpenMP threads from this many free receptors on (a
  // parallel region costs more than a small search); the result does not depend on it.
  void set_parallel_threshold(int free_receptors) { parallel_threshold_ = free_receptors; }

private:
  struct Candidate {
    double priority;
    int receptor, ligand;
  };
  void require_receptors(const Eigen::Matrix3Xd& receptors) const;
  std::vector<Rupture> decide_ruptures(const Eigen::Matrix3Xd& receptors, long step) const;
  std::vector<Candidate> formation_candidates(const Eigen::Matrix3Xd& receptors, long step) const;
  void candidates_of(int receptor, const Vec3& x, long step, std::vector<Candidate>& out) const;

  AdhesionParameters parameters_;
  LigandGrid grid_;
  std::vector<Bond> bonds_;
  std::vector<int> ligand_of_, receptor_of_;
  int parallel_threshold_ = 2048;
};

}  // namespace biofsi::adhesion
