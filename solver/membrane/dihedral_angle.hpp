#pragma once
// The bending angle between two neighbouring triangles (a, b, c) and (d, c, b) sharing the
// edge b-c (see Dihedral): the angle between their outward normals n1 = (b-a)x(c-a) and
// n2 = (c-d)x(b-d). theta = 0 for a flat pair, theta > 0 where the surface is convex (d lies
// behind the plane of (a, b, c)), theta < 0 where it is concave (the dimple of a red cell).
//
// It is computed as a torsion angle of the chain a-b-c-d, phi = atan2(|b2| b1.(b2 x b3),
// (b1 x b2).(b2 x b3)) with b1 = b-a, b2 = c-b, b3 = d-c, shifted by pi:
// theta = atan2(-|b2| b1.(b2 x b3), -(b1 x b2).(b2 x b3)). atan2 of both components keeps
// full accuracy near 0 and near +-pi (acos would lose it near flat), and the gradient is the
// standard torsion gradient (Blondel & Karplus, J. Comput. Chem. 17:1132, 1996):
//   dtheta/da = -|b2| m/|m|^2,  dtheta/dd = |b2| n/|n|^2,  m = b1 x b2, n = b2 x b3,
//   dtheta/db = -(1 + b1.b2/|b2|^2) dtheta/da + (b3.b2/|b2|^2) dtheta/dd,
//   dtheta/dc = (b1.b2/|b2|^2) dtheta/da - (1 + b3.b2/|b2|^2) dtheta/dd,
// which sums to zero (translation) and has no 1/sin(theta) singularity. It diverges only for
// a degenerate (zero-area) triangle. The two atan2 components have the norm |m| |n|
// (Lagrange: |m x n| = |b2| |b1.n|), so cos(theta) and sin(theta) come without
// trigonometry: the bending force needs only them (DihedralBending).
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

namespace biofsi::membrane {

struct DihedralAngle {
  double cos_theta, sin_theta;              // (1, 0) for a degenerate pair
  std::array<Eigen::Vector3d, 4> gradient;  // dtheta/da, /db, /dc, /dd
};

double dihedral_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d);
DihedralAngle dihedral_angle_with_gradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                           const Eigen::Vector3d& d);

}  // namespace biofsi::membrane
