#pragma once
// Orthorhombic box [0, L_x) x [0, L_y) x [0, L_z), periodic per axis. On a non-periodic axis
// the interval only bounds the cell list; walls (walls.hpp) keep the fluid inside.
#include <array>
#include <cmath>

#include "dpd/parameters.hpp"

namespace biofsi::dpd {

// The minimum image of one separation component: d - L nearbyint(d / L) with the inverse
// period 1/L on a periodic axis and 0 on the others (d unchanged, no branch), so the same
// expression serves the vectorised loops of the list build and the pair kernel.
// nearbyint rounds half to even, symmetrically: the image of -d is exactly minus that of d.
inline double periodic_image(double d, double length, double inverse_period) {
  return d - length * std::nearbyint(d * inverse_period);
}

struct Box {
  Vec3 length = Vec3::Ones();
  std::array<bool, 3> periodic{true, true, true};

  Box() = default;
  Box(const Vec3& length, std::array<bool, 3> periodic = {true, true, true});

  double volume() const { return length.prod(); }
  // 1/L on periodic axes, 0 otherwise (the inverse period of periodic_image).
  double inverse_period(int axis) const { return periodic[axis] ? 1.0 / length[axis] : 0.0; }
  Vec3 minimum_image(Vec3 d) const {
    for (int a = 0; a < 3; ++a) d[a] = periodic_image(d[a], length[a], inverse_period(a));
    return d;
  }
  // Maps a position into [0, L) on every periodic axis.
  Vec3 wrap(Vec3 r) const {
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) r[a] -= length[a] * std::floor(r[a] / length[a]);
    return r;
  }
};

}  // namespace biofsi::dpd
