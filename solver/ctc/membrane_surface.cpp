#include "ctc/membrane_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace biofsi::ctc {

// Ericson, Real-Time Collision Detection (2005), 5.1.5: the Voronoi regions of the
// vertices, edges and face, in that order.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                               Vec3& w) {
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
    : triangles_(mesh.triangles()), reach_(reach) {
  if (!(reach > 0)) throw std::invalid_argument("MembraneSurface: reach must be > 0");
  update(mesh.vertices(), Eigen::Matrix3Xd::Zero(3, mesh.vertex_count()));
}

MembraneSurface::Cell MembraneSurface::cell_of(const Vec3& x) const {
  return {static_cast<long>(std::floor(x.x() / reach_)), static_cast<long>(std::floor(x.y() / reach_)),
          static_cast<long>(std::floor(x.z() / reach_))};
}

// 21 bits per axis, offset so that negative cells map to distinct keys.
std::uint64_t MembraneSurface::key(const Cell& c) {
  const auto k = [](long i) { return static_cast<std::uint64_t>(i + (1L << 20)) & 0x1FFFFF; };
  return (k(c[0]) << 42) | (k(c[1]) << 21) | k(c[2]);
}

void MembraneSurface::update(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v) {
  x_ = x, v_ = v;
  centroid_ = x.rowwise().mean();
  const Eigen::VectorXd r = (x.colwise() - centroid_).colwise().norm();
  inner_ = r.minCoeff(), outer_ = r.maxCoeff();
  vertex_normal_.setZero(3, x.cols());
  buckets_.clear();
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    const auto& tri = triangles_[t];
    const Vec3 a = x.col(tri[0]), b = x.col(tri[1]), c = x.col(tri[2]);
    const Vec3 area_vector = (b - a).cross(c - a);  // area-weighted normal
    for (int k : tri) vertex_normal_.col(k) += area_vector;
    const Cell lo = cell_of(a.cwiseMin(b).cwiseMin(c)), hi = cell_of(a.cwiseMax(b).cwiseMax(c));
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) buckets_.emplace_back(key({i, j, k}), t);
  }
  vertex_normal_.colwise().normalize();
  std::sort(buckets_.begin(), buckets_.end());
}

bool MembraneSurface::nearest(const Vec3& x, SurfacePoint& out) const {
  const Cell home = cell_of(x);
  double best = reach_ * reach_;
  int best_triangle = -1;
  Vec3 best_point, best_weights;
  for (long i = home[0] - 1; i <= home[0] + 1; ++i)
    for (long j = home[1] - 1; j <= home[1] + 1; ++j)
      for (long k = home[2] - 1; k <= home[2] + 1; ++k) {
        const std::uint64_t cell = key({i, j, k});
        auto it = std::lower_bound(buckets_.begin(), buckets_.end(), std::make_pair(cell, -1));
        for (; it != buckets_.end() && it->first == cell; ++it) {
          const auto& tri = triangles_[it->second];
          Vec3 w;
          const Vec3 p = closest_point_on_triangle(x, x_.col(tri[0]), x_.col(tri[1]), x_.col(tri[2]), w);
          const double d2 = (x - p).squaredNorm();
          if (d2 < best) best = d2, best_triangle = it->second, best_point = p, best_weights = w;
        }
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

SurfacePoint MembraneSurface::nearest_anywhere(const Vec3& x) const {
  double best = INFINITY;
  int best_triangle = 0;
  Vec3 best_point, best_weights;
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    const auto& tri = triangles_[t];
    Vec3 w;
    const Vec3 p = closest_point_on_triangle(x, x_.col(tri[0]), x_.col(tri[1]), x_.col(tri[2]), w);
    const double d2 = (x - p).squaredNorm();
    if (d2 < best) best = d2, best_triangle = t, best_point = p, best_weights = w;
  }
  return interpolate(best_triangle, x, best_point, best_weights);
}

bool MembraneSurface::near_surface(const Vec3& x) const {
  const double r = (x - centroid_).norm();
  return r > inner_ - reach_ && r < outer_ + reach_;
}

bool MembraneSurface::inside(const Vec3& x) const {
  const double r = (x - centroid_).norm();
  if (r < inner_ - reach_) return true;
  if (r > outer_ + reach_) return false;
  SurfacePoint s;
  if (!nearest(x, s)) s = nearest_anywhere(x);
  return s.distance < 0;
}

}  // namespace biofsi::ctc
