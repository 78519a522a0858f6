#pragma once
// Wall geometry for the DPD fluid, given by a signed distance phi: phi < 0 in the fluid,
// phi > 0 in the wall. Two ingredients make a no-slip wall (thesis section 6.1: "rigid,
// impermeable and imposed with a no-slip condition"):
//   * frozen wall particles in a layer 0 <= phi < r_c, at the fluid density and cut from an
//     equilibrated fluid snapshot, so the fluid near the wall sees a fluid-like neighbourhood
//     and is damped towards the wall velocity (0) by the dissipative force;
//   * reflection (bounce-back) at phi = 0 (Simulation::set_reflecting_boundary), because the
//     soft DPD repulsion alone does not stop penetration.
// The geometry is evaluated once per particle and step, never in the pair loop, so a virtual
// interface costs nothing measurable; the curved vessel implements the same interface.
#include <cstdint>

#include "dpd/box.hpp"
#include "dpd/particles.hpp"

namespace biofsi::dpd {

class WallGeometry {
public:
  virtual ~WallGeometry() = default;
  // Must be 1-Lipschitz, |phi(x) - phi(y)| <= |x - y| (true of an exact signed distance):
  // Simulation skips evaluating it for a particle that cannot have reached the wall.
  virtual double signed_distance(const Vec3& x) const = 0;
  // Unit vector along grad phi (out of the fluid). Default: central differences of phi.
  virtual Vec3 outward_normal(const Vec3& x) const;
};

// Fluid between two planes normal to `axis`: lower < x[axis] < upper.
class PlanarWalls : public WallGeometry {
public:
  PlanarWalls(int axis, double lower, double upper);
  double signed_distance(const Vec3& x) const override;
  Vec3 outward_normal(const Vec3& x) const override;

private:
  int axis_;
  double lower_, upper_;
};

// Fluid inside a circular cylinder of the given radius whose axis is parallel to the
// coordinate axis `axis` and passes through `point`.
class StraightTube : public WallGeometry {
public:
  StraightTube(int axis, const Vec3& point, double radius);
  double signed_distance(const Vec3& x) const override;
  Vec3 outward_normal(const Vec3& x) const override;
  double radial_distance(const Vec3& x) const { return radial(x).norm(); }
  double radius() const { return radius_; }

private:
  Vec3 radial(const Vec3& x) const;
  int axis_;
  Vec3 point_;
  double radius_;
};

// Tiles a periodic snapshot (box snapshot_box, e.g. from equilibrated_fluid) over `box`;
// particles at phi < 0 become mobile fluid (type fluid_type, snapshot velocity), those at
// 0 <= phi < wall_thickness frozen wall particles (type wall_type, zero velocity), the rest
// are dropped. On periodic axes box.length must be a multiple of snapshot_box so the tiling
// has no seam.
Particles fill_with_walls(const Particles& snapshot, const Vec3& snapshot_box, const Box& box,
                          const WallGeometry& geometry, double wall_thickness, int fluid_type = 0, int wall_type = 1);

}  // namespace biofsi::dpd
