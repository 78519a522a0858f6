#pragma once
// The volume constraint of eq. 88: K_v (V - V0)^2 / (2 V0), V the enclosed volume and V0
// its reference value. The mesh must be closed. Table 6.1 gives K_v in N/m like the area
// constants, which is not an energy per volume; in its DPD units (C_l = 1 um, C_e = kBT) the
// number 7.83e5 is used as kBT/um^3, the reading that makes eq. 88 an energy.
#include "membrane/energy_term.hpp"
#include "membrane/triangle_mesh.hpp"

namespace biofsi::membrane {

class VolumeConstraint final : public EnergyTerm {
public:
  // Throws std::invalid_argument for K_v < 0, an open mesh or a non-positive volume.
  VolumeConstraint(const TriangleMesh& mesh, double K_v);
  std::string name() const override { return "volume constraint (eq. 88)"; }
  double add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const override;
  double reference_volume() const { return V0_; }

private:
  TriangleMesh mesh_;
  double K_v_, V0_;
};

}  // namespace biofsi::membrane
