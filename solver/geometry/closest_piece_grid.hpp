#pragma once
// Which pieces of a piecewise curve can hold the point nearest to x, tabulated on a grid of
// cubes over a region: the DPD body force and wall of chapter 6 ask the vessel centreline for
// its closest point once per particle and step, and all but one or two of the 15 pieces of
// the three periodic copies (PiecewiseCurve::closest) are never the nearest within a cube.
//
// A pair (copy k, piece i) is a candidate for a cube of centre c and half-diagonal h when
// d_ki(c) <= min over pairs d(c) + 2h (+ round-off): the distance to a piece changes by at most
// |x - c| <= h across the cube, so a pair that is nearest at some point of the cube passes.
// PiecewiseCurve::closest then visits only the candidates, in its own order and with its own
// comparisons, so its answer is the same to the last bit; a point outside the region, or whose
// copies the cube does not cover, takes the full search.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace biofsi::geometry {

class PiecewiseCurve;

class ClosestPieceGrid {
public:
  // Bit (k - first_copy) * pieces + i set: piece i of copy k may be the nearest.
  struct Candidates {
    int first_copy = 0;
    int copies = 0;
    std::uint32_t mask = 0;
  };
  // Gives up (enabled() false) when a cube's copies times the pieces exceed 32 bits.
  ClosestPieceGrid(const PiecewiseCurve& curve, const Eigen::AlignedBox3d& region, double cell);
  bool enabled() const { return !cells_.empty(); }
  // The candidates of the cube holding x; nullptr outside the region.
  const Candidates* at(const Eigen::Vector3d& x) const;

private:
  Candidates tabulate(const PiecewiseCurve& curve, const Eigen::Vector3d& centre, double half_diagonal) const;
  Eigen::Vector3d lower_;
  double cell_ = 1.0;
  Eigen::Array3i count_ = Eigen::Array3i::Zero();
  std::vector<Candidates> cells_;
};

}  // namespace biofsi::geometry
