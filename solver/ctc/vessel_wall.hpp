#pragma once
// The chapter-6 microvessel (geometry::Vessel) as the DPD wall geometry: it forwards the
// signed distance and normal, so the frozen wall layer, the bounce-back and the body force
// along the centreline (flow_direction) all use the one exact geometry.
#include "dpd/walls.hpp"
#include "geometry/vessel.hpp"

namespace biofsi::ctc {

class VesselWall final : public dpd::WallGeometry {
public:
  // The per-particle queries of each step visit only the centreline pieces that can be
  // nearest (Vessel::index_closest_points: the same answers to the last bit).
  explicit VesselWall(geometry::Vessel vessel) : vessel_(std::move(vessel)) { vessel_.index_closest_points(); }
  double signed_distance(const Vec3& x) const override { return vessel_.signed_distance(x); }
  Vec3 outward_normal(const Vec3& x) const override { return vessel_.outward_normal(x); }
  const geometry::Vessel& vessel() const { return vessel_; }

private:
  geometry::Vessel vessel_;
};

}  // namespace biofsi::ctc
