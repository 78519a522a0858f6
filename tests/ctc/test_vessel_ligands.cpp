// Ligands on the curved vessel wall of solver/geometry (thesis chapter 6): the wall as a
// parametrised patch (s, phi) -> wall_point, seeded at the Table 6.1 density n_l.
#include <gtest/gtest.h>

#include <cmath>

#include "adhesion/ligand_grid.hpp"
#include "adhesion/parameters.hpp"
#include "adhesion/sites.hpp"
#include "geometry/vessel.hpp"

using namespace biofsi::adhesion;

TEST(VesselLigands, SeededOnTheCurvedWallAtTheTableDensity) {
  const biofsi::geometry::Vessel vessel = biofsi::geometry::curved_vessel();
  const SurfacePatch wall{[&](double s, double phi) { return vessel.wall_point(s, phi); }, 0.0,
                          vessel.centreline_length(), 0.0, 2.0 * M_PI};
  // Pappus: a tube of radius a < bend radius has area 2 pi a L_c, bends or not.
  const double area = 2.0 * M_PI * vessel.radius() * vessel.centreline_length();
  EXPECT_NEAR(patch_area(wall), area, 1e-4 * area);
  const AdhesionParameters table;
  const Eigen::Matrix3Xd ligands = ligands_on_patch(wall, table.ligand_density, 3);
  EXPECT_NEAR(static_cast<double>(ligands.cols()), table.ligand_density * area, 1.0);
  int inner = 0, bend = 0;
  const auto& arc = vessel.centreline().pieces()[2];  // the middle bend, R2 = 42
  for (int k = 0; k < ligands.cols(); ++k) {
    ASSERT_NEAR(vessel.signed_distance(ligands.col(k)), 0.0, 1e-9);
    // In the middle bend, uniform by area puts fewer ligands on the inner wall
    // (area element a (R - a cos phi)/R): the inner half has (pi - 2a/R)/(2 pi) of them.
    const biofsi::geometry::ClosestPoint c = vessel.closest(ligands.col(k));
    if (c.piece != 2) continue;
    ++bend;
    Eigen::Vector3d radial = ligands.col(k) - arc.centre();
    radial -= radial.dot(vessel.plane_normal()) * vessel.plane_normal();
    if (radial.norm() < arc.radius()) ++inner;
  }
  const double a = vessel.radius(), R = arc.radius();
  const double expected = (M_PI - 2.0 * a / R) / (2.0 * M_PI);
  EXPECT_NEAR(static_cast<double>(inner) / bend, expected, 4.0 * std::sqrt(0.25 / bend));
  // The periodic neighbour search accepts the wall (period along y).
  const LigandGrid grid(ligands, table.d_on, Eigen::Vector3d(0, vessel.period_length(), 0));
  EXPECT_EQ(grid.ligands().cols(), ligands.cols());
}
