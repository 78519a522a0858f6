#include "ctc/membrane_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace biofsi::ctc {

// Ericson, Real-Time Collision Detection (2005), 5.1.5: the Voronoi regions of the
// vertices, edges and face, in that order.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& w) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return w = Vec3(1, 0, 0), a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return w = Vec3(0, 1, 0), b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return w = Vec3(1 - t, t, 0), a + t * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return w = Vec3(0, 0, 1), c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return w = Vec3(1 - t, 0, t), a + t * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return w = Vec3(0, 1 - t, t), b + t * (c - b);
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, u = vc * denominator;
  return w = Vec3(1 - v - u, v, u), a + v * ab + u * ac;
}

MembraneSurface::MembraneSurface(const membrane::TriangleMesh& mesh, double reach)
    : triangles_(mesh.triangles()), reach_(reach), grid_(reach > 0 ? reach : 1.0) {
  if (!(reach > 0)) throw std::invalid_argument("MembraneSurface: reach must be > 0");
  update(mesh.vertices(), Eigen::Matrix3Xd::Zero(3, mesh.vertex_count()));
}

void MembraneSurface::update(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v) {
  x_ = x, v_ = v;
  centroid_ = x.rowwise().mean();
  const Eigen::VectorXd r = (x.colwise() - centroid_).colwise().norm();
  inner_ = r.minCoeff(), outer_ = r.maxCoeff();
  vertex_normal_.setZero(3, x.cols());
  std::vector<Vec3> lower(triangles_.size()), upper(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto& tri = triangles_[t];
    const Vec3 a = x.col(tri[0]), b = x.col(tri[1]), c = x.col(tri[2]);
    const Vec3 area_vector = (b - a).cross(c - a);  // area-weighted normal
    for (int k : tri) vertex_normal_.col(k) += area_vector;
    lower[t] = a.cwiseMin(b).cwiseMin(c), upper[t] = a.cwiseMax(b).cwiseMax(c);
  }
  vertex_normal_.colwise().normalize();
  grid_.build(lower, upper);
  centroid_inside_ = odd_crossings(centroid_);
}

bool MembraneSurface::nearest(const Vec3& x, SurfacePoint& out) const {
  thread_local std::vector<int> candidates;
  grid_.overlapping(x.array() - reach_, x.array() + reach_, candidates);
  double best = reach_ * reach_;
  int best_triangle = -1;
  Vec3 best_point, best_weights;
  for (int t : candidates) {
    const auto& tri = triangles_[t];
    Vec3 w;
    const Vec3 p = closest_point_on_triangle(x, x_.col(tri[0]), x_.col(tri[1]), x_.col(tri[2]), w);
    const double d2 = (x - p).squaredNorm();
    if (d2 < best) best = d2, best_triangle = t, best_point = p, best_weights = w;
  }
  if (best_triangle < 0) return false;
  out = interpolate(best_triangle, x, best_point, best_weights);
  return true;
}

SurfacePoint MembraneSurface::interpolate(int triangle, const Vec3& x, const Vec3& point, const Vec3& weights) const {
  const auto& tri = triangles_[triangle];
  Vec3 n = Vec3::Zero(), u = Vec3::Zero();
  for (int c = 0; c < 3; ++c) {
    n += weights[c] * vertex_normal_.col(tri[c]);
    u += weights[c] * v_.col(tri[c]);
  }
  SurfacePoint out;
  out.point = point;
  out.normal = n.normalized();
  out.velocity = u;
  out.distance = (x - point).dot(out.normal);
  return out;
}

bool MembraneSurface::near_surface(const Vec3& x) const {
  const double r = (x - centroid_).norm();
  return r > inner_ - reach_ && r < outer_ + reach_;
}

namespace {

// The sign of the (y, z) edge function of u -> v at p; exactly on the edge, the sign of the
// edge's direction, which is opposite for the two triangles that share it (consistently
// oriented), so a ray through an edge counts one of them.
int edge_sign(const Vec3& p, const Vec3& u, const Vec3& v, double& e) {
  e = (u.y() - p.y()) * (v.z() - p.z()) - (u.z() - p.z()) * (v.y() - p.y());
  if (e != 0.0) return e > 0.0 ? 1 : -1;
  return (v.y() > u.y() || (v.y() == u.y() && v.z() > u.z())) ? 1 : -1;
}

}  // namespace

bool MembraneSurface::odd_crossings(const Vec3& x) const {
  thread_local std::vector<int> candidates;
  const Vec3 far(centroid_.x() + outer_ + reach_, x.y(), x.z());
  grid_.overlapping(x, x.cwiseMax(far), candidates);
  bool odd = false;
  for (int t : candidates) {
    const auto& tri = triangles_[t];
    const Vec3 a = x_.col(tri[0]), b = x_.col(tri[1]), c = x_.col(tri[2]);
    double wa, wb, wc;  // the (y, z) projection's barycentric weights, unnormalised
    const int sa = edge_sign(x, b, c, wa), sb = edge_sign(x, c, a, wb), sc = edge_sign(x, a, b, wc);
    if (sa != sb || sb != sc) continue;  // the ray misses the triangle
    const double sum = wa + wb + wc;
    if (sum == 0.0) continue;  // seen edge-on
    if ((wa * a.x() + wb * b.x() + wc * c.x()) / sum > x.x()) odd = !odd;
  }
  return odd;
}

bool MembraneSurface::inside(const Vec3& x) const {
  const double r = (x - centroid_).norm();
  if (r < inner_ - reach_) return centroid_inside_;
  if (r > outer_ + reach_) return false;
  return odd_crossings(x);
}

}  // namespace biofsi::ctc
