#pragma once
// The cell membrane as the surface between plasma (outside) and cytoplasm (inside) (thesis
// section 6.1: "both the blood plasma and cytoplasm are modeled as DPD fluid of the same
// property", kept apart by the membrane, which no particle may cross; INTERPRETATIONS.md:
// CTC: membrane particles and the plasma/cytoplasm separation). MembraneSweep keeps the
// particles on their sides; this class answers where a point is.
//
// Closest-point queries on the current triangulation: the triangles are bucketed by their
// bounding boxes into cubic cells of side `reach` (TriangleGrid), so a query finds every
// triangle closer than `reach`. The signed distance takes the side of (x - p) . n(p), with p
// the closest surface point and n(p) the vertex normals interpolated with p's barycentric
// weights (a smooth normal field, right at edges and corners of a fine, smooth mesh).
// Inside or outside is decided exactly, by the parity of the triangles a ray from the point
// crosses, for any closed triangulation however it is folded. Positions are unwrapped (the
// caller maps a particle to the minimum image near the cell's centroid).
#include <vector>

#include <Eigen/Core>

#include "ctc/triangle_grid.hpp"
#include "membrane/triangle_mesh.hpp"

namespace biofsi::ctc {

using Vec3 = Eigen::Vector3d;

struct SurfacePoint {
  Vec3 point;           // closest point on the membrane
  Vec3 normal;          // interpolated outward unit normal there
  Vec3 velocity;        // interpolated membrane velocity there
  double distance = 0;  // signed: > 0 outside the cell, < 0 inside
};

class MembraneSurface {
public:
  MembraneSurface(const membrane::TriangleMesh& mesh, double reach);

  // Current vertex positions (unwrapped, 3 x vertex_count) and velocities.
  void update(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v);

  // The closest membrane point within `reach` of x; false when no triangle is that close.
  bool nearest(const Vec3& x, SurfacePoint& out) const;
  // Inside the cell: an odd number of triangles crossed by the ray from x along +x (edges
  // shared by two triangles count for one of them). A point closer to the centroid than the
  // nearest vertex less reach, or further than the furthest plus reach, needs no ray: the
  // flat triangles lie within reach of the spheres through their vertices (edges < reach),
  // so the first ball is on the centroid's side and the second outside.
  bool inside(const Vec3& x) const;

  const Vec3& centroid() const { return centroid_; }
  // Smallest and largest vertex distance from the centroid: points outside
  // [inner - reach, outer + reach] are far from the surface.
  double inner_radius() const { return inner_; }
  double outer_radius() const { return outer_; }
  double reach() const { return reach_; }
  bool near_surface(const Vec3& x) const;

private:
  bool odd_crossings(const Vec3& x) const;  // the ray parity of inside()
  SurfacePoint interpolate(int triangle, const Vec3& x, const Vec3& point, const Vec3& weights) const;

  std::vector<membrane::Triangle> triangles_;
  double reach_;
  Eigen::Matrix3Xd x_, v_, vertex_normal_;
  Vec3 centroid_ = Vec3::Zero();
  double inner_ = 0, outer_ = 0;
  bool centroid_inside_ = true;
  TriangleGrid grid_;
};

// Closest point on triangle (a, b, c) to p; returns it and its barycentric weights.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& weights);

}  // namespace biofsi::ctc
