#include "membrane/membrane.hpp"

#include "membrane/area_constraints.hpp"
#include "membrane/dihedral_bending.hpp"
#include "membrane/geometry.hpp"
#include "membrane/volume_constraint.hpp"
#include "membrane/wlc_pow.hpp"

namespace biofsi::membrane {

Membrane::Membrane(const TriangleMesh& reference, const MembraneParameters& parameters)
    : mesh_(reference), parameters_(parameters) {
  parameters_.validate();
  const MembraneParameters& p = parameters_;
  if (p.springs) terms_.push_back(std::make_unique<WlcPowSprings>(mesh_, p.wlc));
  if (p.bending) terms_.push_back(std::make_unique<DihedralBending>(mesh_, p.bending_stiffness, p.spontaneous_angle));
  if (p.global_area) terms_.push_back(std::make_unique<GlobalAreaConstraint>(mesh_, p.global_area_modulus));
  if (p.local_area) terms_.push_back(std::make_unique<LocalAreaConstraint>(mesh_, p.local_area_modulus));
  if (p.volume) terms_.push_back(std::make_unique<VolumeConstraint>(mesh_, p.volume_modulus));
}

double Membrane::add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const {
  check_columns(x, forces, vertex_count(), "Membrane");
  double energy = 0.0;
  for (const auto& term : terms_) energy += term->add_forces(x, forces);
  return energy;
}

void Membrane::add_stiffness_bound(const Eigen::Matrix3Xd& x, Eigen::VectorXd& rows) const {
  for (const auto& term : terms_) term->add_stiffness_bound(x, rows);
}

double Membrane::energy(const Eigen::Matrix3Xd& x) const {
  Eigen::Matrix3Xd scratch = Eigen::Matrix3Xd::Zero(3, x.cols());
  return add_forces(x, scratch);
}

std::vector<TermEnergy> Membrane::energies(const Eigen::Matrix3Xd& x) const {
  std::vector<TermEnergy> result;
  for (const auto& term : terms_) result.push_back({term->name(), term->energy(x)});
  return result;
}

}  // namespace biofsi::membrane
