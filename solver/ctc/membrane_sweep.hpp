#pragma once
// The membrane's motion over one DPD step as the impermeable surface between plasma
// (outside) and cytoplasm (inside) (thesis section 6.1; INTERPRETATIONS.md: CTC: membrane
// particles and the plasma/cytoplasm separation). Each vertex moves linearly from its
// position at the start of the step to its position at the end, each fluid particle along
// the segment between its own two positions; a particle that meets a triangle on the way
// (earliest root of the coplanarity cubic that lies on the triangle: swept_triangle.hpp)
// bounces back there relative to the membrane's local velocity, v - u -> -(v - u), with u
// interpolated at the contact, and goes on for the rest of the step, checked again.
//
// Why this cannot leak: which side of the closed membrane a point is on (the parity of a
// ray's crossings, MembraneSurface::inside) changes only when the point passes through the
// surface. Along the linear interpolation between the step's two states every passage is
// a sign change of some triangle's cubic while on that triangle, and every such root is
// found (swept_triangle.hpp), so a particle that ends its path without a contact is on the
// side where it started. A contact moves the particle contact_offset off the triangle to
// its own side, so that the next piece of the path starts clear of the plane. That offset,
// along the contact triangle's normal n, keeps the particle on its side of a neighbour
// triangle (normal n') too wherever n . n' > 0, i.e. wherever the membrane folds less
// sharply than a right angle, as its bending energy keeps it (at a ridge one side's
// half-space is enough, at a valley the contact point is already on the neighbour's side).
// Left open: two sheets of the membrane closer than contact_offset (a self-contact).
//
// A particle that would bounce more than max_contacts times in one step rides with the last
// triangle instead (Path::pinned): it ends the step on the membrane, at the membrane's
// velocity. Bounces composed without end between two surfaces that move relative to each
// other add twice their relative velocity at every round trip (Fermi acceleration); the ride
// bounds the particle's speed by the membrane's. CtcSystem applies the same ride to a
// particle squeezed between the membrane and the vessel wall (ctc/system.hpp).
#include <vector>

#include <Eigen/Core>

#include "ctc/swept_triangle.hpp"
#include "ctc/triangle_grid.hpp"
#include "membrane/triangle_mesh.hpp"

namespace biofsi::ctc {

// How far off the triangle a bounced particle is put (10 plane tolerances: its next piece
// of path starts outside the plane tolerance of that triangle).
constexpr double contact_offset = 10.0 * plane_tolerance;
// Contacts one particle may make in one step; beyond them it rides with the last triangle
// it touched (MembraneSweep::Path::pinned). A path of u dt < 0.1 r_c among triangles of
// edge ~0.3 r_c meets two or three at most.
constexpr int max_contacts = 16;

class MembraneSweep {
public:
  explicit MembraneSweep(const membrane::TriangleMesh& mesh);

  // Vertex positions at the start and at the end of the step (unwrapped, the same image), dt.
  void update(const Eigen::Matrix3Xd& start, const Eigen::Matrix3Xd& end, double dt);

  // A fluid particle's path over the step, from p0 to p1 (the images near the membrane),
  // kept on its side: +1 outside (plasma), -1 inside (cytoplasm).
  struct Path {
    int contacts = 0;          // 0: the path is clear, nothing changes
    Eigen::Vector3d position;  // end of the step
    // The new velocity is factor v + shift: one bounce-back is v -> 2u - v (factor -1,
    // shift 2u), riding with the membrane v -> u (factor 0, shift u).
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    double factor = 1.0;
    bool pinned = false;  // max_contacts reached: riding with the last triangle
    // The last contact's point of the membrane carried to the end of the step
    // (contact_offset off it, on the particle's side) and the membrane's velocity there.
    Eigen::Vector3d riding_position = Eigen::Vector3d::Zero();
    Eigen::Vector3d membrane_velocity = Eigen::Vector3d::Zero();
    // Replaces the bounce by the ride: the particle at riding_position, moving at
    // membrane_velocity.
    void ride();
  };
  Path resolve(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, int side) const;

  // False when the segment p0 -> p1 stays out of a ball that holds every swept triangle.
  bool may_touch(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) const;

private:
  struct Hit {
    int triangle = -1;
    SweptContact contact;
  };
  SweptTriangle swept(int triangle, double t0) const;
  // The earliest contact over [t0, 1] of the path piece q0 (at t0) -> q1 (at 1).
  Hit first_hit(const Eigen::Vector3d& q0, const Eigen::Vector3d& q1, double t0, int side,
                std::vector<int>& candidates) const;
  Eigen::Vector3d unit_normal(int triangle, double t, int side) const;

  std::vector<membrane::Triangle> triangles_;
  Eigen::Matrix3Xd start_, end_;
  double dt_ = 0;
  TriangleGrid grid_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  double radius_ = 0;
};

}  // namespace biofsi::ctc
