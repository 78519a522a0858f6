#pragma once
// The cell membrane as the impermeable surface between plasma (outside) and cytoplasm
// (inside) (thesis section 6.1: "both the blood plasma and cytoplasm are modeled as DPD fluid
// of the same property", kept apart by the membrane, which no particle may cross;
// INTERPRETATIONS.md: CTC: membrane particles and the plasma/cytoplasm separation).
//
// Closest-point queries on the current triangulation: the triangles are bucketed by their
// bounding boxes into cubic cells of side `reach` (sorted keys, as adhesion::LigandGrid), so
// a query looks at the 27 cells around the point and finds every triangle closer than
// `reach`. The side of a point is the sign of (x - p) . n(p), with p the closest surface
// point and n(p) the vertex normals interpolated with p's barycentric weights: this smooth
// normal field gives the correct side at edges and corners of a fine, smooth mesh, where the
// face normal of the closest triangle is ambiguous. Positions are unwrapped (the caller maps
// a particle to the minimum image near the cell's centroid).
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "membrane/triangle_mesh.hpp"

namespace biofsi::ctc {

using Vec3 = Eigen::Vector3d;

struct SurfacePoint {
  Vec3 point;            // closest point on the membrane
  Vec3 normal;           // interpolated outward unit normal there
  Vec3 velocity;         // interpolated membrane velocity there
  double distance = 0;   // signed: > 0 outside the cell, < 0 inside
};

class MembraneSurface {
public:
  MembraneSurface(const membrane::TriangleMesh& mesh, double reach);

  // Current vertex positions (unwrapped, 3 x vertex_count) and velocities.
  void update(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v);

  // The closest membrane point within `reach` of x; false when no triangle is that close.
  bool nearest(const Vec3& x, SurfacePoint& out) const;
  // The closest membrane point at any distance (all triangles: for the rare points of
  // inside() between the inner and outer radius but further than reach from the surface).
  SurfacePoint nearest_anywhere(const Vec3& x) const;
  // Inside the cell: by the side of the nearest membrane point, which is found among the
  // triangles within reach, else among all of them; a point closer to the centroid than
  // inner - reach is inside without a search.
  bool inside(const Vec3& x) const;

  const Vec3& centroid() const { return centroid_; }
  // Smallest and largest vertex distance from the centroid: points outside
  // [inner - reach, outer + reach] are far from the surface.
  double inner_radius() const { return inner_; }
  double outer_radius() const { return outer_; }
  double reach() const { return reach_; }
  bool near_surface(const Vec3& x) const;

private:
  using Cell = std::array<long, 3>;
  Cell cell_of(const Vec3& x) const;
  static std::uint64_t key(const Cell& c);
  SurfacePoint interpolate(int triangle, const Vec3& x, const Vec3& point, const Vec3& weights) const;

  std::vector<membrane::Triangle> triangles_;
  double reach_;
  Eigen::Matrix3Xd x_, v_, vertex_normal_;
  Vec3 centroid_ = Vec3::Zero();
  double inner_ = 0, outer_ = 0;
  std::vector<std::pair<std::uint64_t, int>> buckets_;  // (cell key, triangle), sorted
};

// Closest point on triangle (a, b, c) to p; returns it and its barycentric weights.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                               Vec3& weights);

}  // namespace biofsi::ctc
