#include "ctc/membrane_sweep.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace biofsi::ctc {

using Vec3 = Eigen::Vector3d;

// Grid cells of one r_c: a swept triangle (edge ~0.3, moved < 0.1 per step) spans one to
// eight of them, a particle's path one or two.
MembraneSweep::MembraneSweep(const membrane::TriangleMesh& mesh) : triangles_(mesh.triangles()), grid_(1.0) {
  update(mesh.vertices(), mesh.vertices(), 1.0);
}

void MembraneSweep::update(const Eigen::Matrix3Xd& start, const Eigen::Matrix3Xd& end, double dt) {
  start_ = start, end_ = end, dt_ = dt;
  std::vector<Vec3> lower(triangles_.size()), upper(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    Vec3 lo = start.col(triangles_[t][0]), hi = lo;
    for (int k : triangles_[t])
      for (const Eigen::Matrix3Xd* x : {&start, &end}) lo = lo.cwiseMin(x->col(k)), hi = hi.cwiseMax(x->col(k));
    lower[t] = lo.array() - on_triangle, upper[t] = hi.array() + on_triangle;
  }
  grid_.build(lower, upper);
  // A swept triangle's points are convex combinations of its six vertex positions, so the
  // ball around the start centroid through the furthest vertex position holds them all.
  centre_ = start.rowwise().mean();
  radius_ = std::sqrt(std::max((start.colwise() - centre_).colwise().squaredNorm().maxCoeff(),
                               (end.colwise() - centre_).colwise().squaredNorm().maxCoeff()));
}

bool MembraneSweep::may_touch(const Vec3& p0, const Vec3& p1) const {
  return (p0 - centre_).norm() - (p1 - p0).norm() <= radius_ + on_triangle;
}

SweptTriangle MembraneSweep::swept(int triangle, double t0) const {
  const auto at = [&](int corner) -> Vec3 {
    const int k = triangles_[triangle][corner];
    return start_.col(k) + t0 * (end_.col(k) - start_.col(k));
  };
  const auto& tri = triangles_[triangle];
  return {at(0), at(1), at(2), end_.col(tri[0]), end_.col(tri[1]), end_.col(tri[2])};
}

Vec3 MembraneSweep::unit_normal(int triangle, double t, int side) const {
  const SweptTriangle s = swept(triangle, t);
  return side * (s.b0 - s.a0).cross(s.c0 - s.a0).normalized();
}

MembraneSweep::Hit MembraneSweep::first_hit(const Vec3& q0, const Vec3& q1, double t0, int side,
                                            std::vector<int>& candidates) const {
  grid_.overlapping(q0.cwiseMin(q1).array() - on_triangle, q0.cwiseMax(q1).array() + on_triangle, candidates);
  Hit best;
  best.contact.tau = INFINITY;
  for (int t : candidates) {  // ascending: the lowest triangle wins a tie, on any thread count
    SweptContact c;
    if (earliest_contact(q0, q1, swept(t, t0), side, c) && c.tau < best.contact.tau) best = {t, c};
  }
  return best;
}

MembraneSweep::Path MembraneSweep::resolve(const Vec3& p0, const Vec3& p1, int side) const {
  Path path;
  Vec3 q0 = p0, q1 = p1;
  double t0 = 0.0;  // the piece q0 -> q1 spans [t0, 1] of the step
  std::vector<int> candidates;
  while (t0 < 1.0) {
    const Hit hit = first_hit(q0, q1, t0, side, candidates);
    if (hit.triangle < 0) break;
    const auto& tri = triangles_[hit.triangle];
    const Vec3& w = hit.contact.weights;
    Vec3 u = Vec3::Zero();  // the membrane's velocity at the contact, of the linear motion
    path.riding_position = contact_offset * unit_normal(hit.triangle, 1.0, side);
    for (int c = 0; c < 3; ++c) {
      u += w[c] * (end_.col(tri[c]) - start_.col(tri[c])) / dt_;
      path.riding_position += w[c] * end_.col(tri[c]);
    }
    path.membrane_velocity = u;
    if (path.contacts == max_contacts) {
      path.pinned = true;
      path.ride();
      return path;
    }
    ++path.contacts;
    const double tc = t0 + hit.contact.tau * (1.0 - t0);
    const Vec3 s = (q1 - q0) / ((1.0 - t0) * dt_);  // the particle's velocity along this piece
    const Vec3 at = q0 + hit.contact.tau * (q1 - q0) + contact_offset * unit_normal(hit.triangle, tc, side);
    path.factor = -path.factor;  // v -> 2u - v, composed with the earlier bounces
    path.shift = 2.0 * u - path.shift;
    q0 = at, q1 = at + (1.0 - tc) * dt_ * (2.0 * u - s), t0 = tc;
  }
  path.position = q1;
  return path;
}

void MembraneSweep::Path::ride() {
  position = riding_position;
  factor = 0.0;
  shift = membrane_velocity;
}

}  // namespace biofsi::ctc
