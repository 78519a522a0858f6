#pragma once
// The biconcave resting shape of a red blood cell (Evans & Fung, Microvasc. Res. 4:335, 1972,
// as used by Fedosov et al. 2010):
//   z = +-D0 sqrt(1 - 4 rho^2/D0^2) [a0 + a1 rho^2/D0^2 + a2 rho^4/D0^4],  rho^2 = x^2 + y^2,
// D0 = 7.82 um, a0 = 0.0518, a1 = 2.0026, a2 = -4.491 (area ~135 um^2, volume ~94 um^3).
// The mesh is a unit icosphere mapped onto it: (x, y, z) -> (D0/2 x, D0/2 y, Z) with
// Z = D0 z (a0 + a1 u + a2 u^2), u = (x^2 + y^2)/4, which is the formula above because
// sqrt(1 - 4 rho^2/D0^2) = |z| on the unit sphere. The map keeps the orientation (outward).
// The disc lies in the x-y plane.
#include "membrane/triangle_mesh.hpp"

namespace biofsi::membrane {

struct EvansFungShape {
  double diameter = 7.82;  // D0 [um]
  double a0 = 0.0518, a1 = 2.0026, a2 = -4.491;
  // Half thickness z(rho) >= 0 for 0 <= rho <= D0/2.
  double half_thickness(double rho) const;
};

// Throws std::invalid_argument for a level outside [0, 8] or a non-positive diameter.
TriangleMesh red_cell_mesh(int level, const EvansFungShape& shape = {});

}  // namespace biofsi::membrane
