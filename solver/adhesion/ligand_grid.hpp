#pragma once
// Neighbour search for receptor-ligand candidates: a cell list over the (static) ligands
// with cells of side >= the search radius, stored as cell keys sorted once (CSR layout), so
// memory is O(N_l) however large the wall's bounding box is (a dense grid over the curved
// vessel's box at d_on = 0.1 would need ~1e9 cells). A query looks up the 27 cells around
// the point by binary search: O(log N_l + ligands in those cells). One search per free
// receptor and step makes the formation step O(N_r log N_l) instead of O(N_r N_l).
//
// Optional periodicity: periods[a] > 0 makes axis a periodic with that length (minimum
// image separations, cells wrapped); 0 leaves it open.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace biofsi::adhesion {

using Vec3 = Eigen::Vector3d;

class LigandGrid {
public:
  LigandGrid(const Eigen::Matrix3Xd& ligands, double radius, const Vec3& periods = Vec3::Zero());

  // Calls visit(ligand index, separation x - ligand, distance) for every ligand closer to x
  // than the radius (strictly), in a fixed order.
  template <class Visit>
  void for_each_within(const Vec3& x, Visit&& visit) const;

  // x - y, reduced to the minimum image along periodic axes.
  Vec3 separation(const Vec3& x, const Vec3& y) const;
  double radius() const { return radius_; }
  const Vec3& periods() const { return periods_; }
  const Eigen::Matrix3Xd& ligands() const { return ligands_; }

private:
  using Cell = std::array<long, 3>;
  Cell cell_of(const Vec3& x) const;
  // The cell indices along axis a within one cell of c (wrapped and deduplicated).
  int neighbour_indices(int a, long c, long out[3]) const;
  static std::uint64_t key(const Cell& c);
  // Range [first, last) of ligand_order_ in cell c (empty when the cell holds none).
  std::pair<int, int> cell_range(const Cell& c) const;

  Eigen::Matrix3Xd ligands_;
  double radius_;
  Vec3 periods_, origin_, width_;
  std::array<long, 3> count_{};  // periodic axes: cells per period; open: last occupied cell
  std::vector<std::uint64_t> keys_;
  std::vector<int> starts_;
  std::vector<int> ligand_order_;
};

template <class Visit>
void LigandGrid::for_each_within(const Vec3& x, Visit&& visit) const {
  const Cell home = cell_of(x);
  long ix[3], iy[3], iz[3];
  const int nx = neighbour_indices(0, home[0], ix), ny = neighbour_indices(1, home[1], iy),
            nz = neighbour_indices(2, home[2], iz);
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < nz; ++c) {
        const auto [first, last] = cell_range({ix[a], iy[b], iz[c]});
        for (int k = first; k < last; ++k) {
          const int ligand = ligand_order_[k];
          const Vec3 d = separation(x, ligands_.col(ligand));
          const double distance = d.norm();
          if (distance < radius_) visit(ligand, d, distance);
        }
      }
}

}  // namespace biofsi::adhesion
