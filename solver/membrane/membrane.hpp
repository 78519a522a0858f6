#pragma once
// The cell membrane of section 2.7: the sum of the switched-on energy terms of eq. 84 on one
// triangulated surface, whose initial vertex positions are the stress-free reference (spring
// lengths, spontaneous angles, A0, A_j0, V0). Forces are F_i = -dE/dr_i (eq. 83).
#include <memory>
#include <vector>

#include "membrane/energy_term.hpp"
#include "membrane/parameters.hpp"
#include "membrane/triangle_mesh.hpp"

namespace biofsi::membrane {

struct TermEnergy {
  std::string name;
  double energy;
};

class Membrane {
public:
  Membrane(const TriangleMesh& reference, const MembraneParameters& parameters);

  const TriangleMesh& mesh() const { return mesh_; }
  const MembraneParameters& parameters() const { return parameters_; }
  const std::vector<std::unique_ptr<EnergyTerm>>& terms() const { return terms_; }
  int vertex_count() const { return mesh_.vertex_count(); }

  // Adds the forces of every switched-on term to forces (3 x vertex_count) and returns E.
  double add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const;
  double energy(const Eigen::Matrix3Xd& x) const;
  // Adds every term's EnergyTerm::add_stiffness_bound to rows (one entry per vertex).
  void add_stiffness_bound(const Eigen::Matrix3Xd& x, Eigen::VectorXd& rows) const;
  std::vector<TermEnergy> energies(const Eigen::Matrix3Xd& x) const;

private:
  TriangleMesh mesh_;
  MembraneParameters parameters_;
  std::vector<std::unique_ptr<EnergyTerm>> terms_;
};

}  // namespace biofsi::membrane
