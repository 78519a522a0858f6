#pragma once
// Bending energy of eq. 86: E = sum over pairs of adjacent triangles of
// k_b [1 - cos(theta - theta0)], theta the angle between their normals (dihedral_angle.hpp).
// By default theta0 is taken per pair from the reference (spontaneous) state, so the reference
// shape is free of bending stress: the thesis's "spontaneous angle" of each pair. F10 instead
// uses one theta0 for all pairs (that of a triangulated sphere); passing uniform_theta0 gives
// that form (F10's closed formula for it is not reproduced here: it could not be checked).
// F10 relates k_b to the Helfrich bending modulus k_c by k_b = 2 k_c / sqrt(3); it is offered
// as dihedral_stiffness_from_bending_modulus and used for the red cell. Caution, measured
// (tests/membrane/test_bending.cpp): with theta0 = 0 a triangulated sphere stores
// sum k_b (1 - cos theta) = 4 pi k_b / sqrt3 (7.26 k_b; 7.5 k_b on the icosphere), so
// matching the Helfrich sphere energy 8 pi k_c would instead need k_b = 2 sqrt3 k_c, three
// times F10's value. The thesis gives K_b of eq. 86 directly (Table 6.1), so its CTC does not
// depend on this relation.
#include <cmath>
#include <vector>

#include "membrane/energy_term.hpp"
#include "membrane/triangle_mesh.hpp"

namespace biofsi::membrane {

inline double dihedral_stiffness_from_bending_modulus(double kc) { return 2.0 * kc / std::sqrt(3.0); }

class DihedralBending final : public EnergyTerm {
public:
  // Throws std::invalid_argument for k_b < 0 or a mesh without interior edges. A NaN
  // uniform_theta0 means: theta0 per pair from the mesh vertices.
  DihedralBending(const TriangleMesh& mesh, double k_b, double uniform_theta0 = NAN);

  std::string name() const override { return "dihedral bending (eq. 86)"; }
  double add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const override;
  // Each pair adds curvature_factor sqrt3 k_b |g_v| sum_w |g_w| to its vertex v (g the
  // gradient of its angle): see the .cpp for why, and for what it bounds.
  void add_stiffness_bound(const Eigen::Matrix3Xd& x, Eigen::VectorXd& rows) const override;

  double spontaneous_angle(int dihedral) const { return std::atan2(sin_theta0_[dihedral], cos_theta0_[dihedral]); }
  double stiffness() const { return k_b_; }

private:
  int vertex_count_;
  std::vector<Dihedral> dihedrals_;
  std::vector<double> cos_theta0_, sin_theta0_;  // of each pair's theta0
  double k_b_;
};

}  // namespace biofsi::membrane
