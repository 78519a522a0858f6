#include "adhesion/ligand_grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace biofsi::adhesion {

namespace {
constexpr long kOffset = 1L << 20;  // cell indices are stored in 21 bits each
}

LigandGrid::LigandGrid(const Eigen::Matrix3Xd& ligands, double radius, const Vec3& periods)
    : ligands_(ligands), radius_(radius), periods_(periods) {
  if (!(radius > 0.0 && std::isfinite(radius)))
    throw std::invalid_argument("adhesion: search radius = " + std::to_string(radius) +
                                " is outside the allowed range (0, inf)");
  if (!ligands_.allFinite()) throw std::invalid_argument("adhesion: ligand positions must be finite");
  for (int a = 0; a < 3; ++a) {
    if (periods_[a] < 0.0 || (periods_[a] > 0.0 && periods_[a] <= 2.0 * radius)) {
      std::ostringstream s;
      s << "adhesion: period along axis " << a << " = " << periods_[a]
        << " is outside the allowed range 0 (open) or (2 radius, inf) = (" << 2.0 * radius << ", inf)";
      throw std::invalid_argument(s.str());
    }
    if (periods_[a] > 0.0) {
      count_[a] = std::max(1L, static_cast<long>(std::floor(periods_[a] / radius)));
      width_[a] = periods_[a] / static_cast<double>(count_[a]);
      origin_[a] = 0.0;
    } else {
      width_[a] = radius;
      origin_[a] = ligands_.cols() > 0 ? ligands_.row(a).minCoeff() : 0.0;
      const double extent = ligands_.cols() > 0 ? ligands_.row(a).maxCoeff() - origin_[a] : 0.0;
      count_[a] = static_cast<long>(std::floor(extent / width_[a]));
      if (count_[a] > kOffset - 2)
        throw std::invalid_argument("adhesion: ligands span too many search cells along axis " + std::to_string(a));
    }
  }
  std::vector<std::pair<std::uint64_t, int>> keyed(ligands_.cols());
  for (int i = 0; i < ligands_.cols(); ++i) keyed[i] = {key(cell_of(ligands_.col(i))), i};
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k == 0 || keyed[k].first != keyed[k - 1].first) {
      keys_.push_back(keyed[k].first);
      starts_.push_back(static_cast<int>(k));
    }
    ligand_order_.push_back(keyed[k].second);
  }
  starts_.push_back(static_cast<int>(keyed.size()));
}

Vec3 LigandGrid::separation(const Vec3& x, const Vec3& y) const {
  Vec3 d = x - y;
  for (int a = 0; a < 3; ++a)
    if (periods_[a] > 0.0) d[a] -= periods_[a] * std::round(d[a] / periods_[a]);
  return d;
}

LigandGrid::Cell LigandGrid::cell_of(const Vec3& x) const {
  Cell c;
  for (int a = 0; a < 3; ++a) {
    if (periods_[a] > 0.0) {
      const double wrapped = x[a] - periods_[a] * std::floor(x[a] / periods_[a]);
      c[a] = std::min(count_[a] - 1, static_cast<long>(std::floor(wrapped / width_[a])));
    } else {
      // Far outside the ligands' extent: any index beyond one cell away finds nothing.
      const double i = std::floor((x[a] - origin_[a]) / width_[a]);
      c[a] = static_cast<long>(std::clamp(i, -2.0, static_cast<double>(count_[a] + 2)));
    }
  }
  return c;
}

int LigandGrid::neighbour_indices(int a, long c, long out[3]) const {
  int n = 0;
  for (long d = -1; d <= 1; ++d) {
    long i = c + d;
    if (periods_[a] > 0.0) {
      i = ((i % count_[a]) + count_[a]) % count_[a];
      if (std::find(out, out + n, i) != out + n) continue;  // fewer than 3 cells per period
    } else if (i < 0 || i > count_[a]) {
      continue;
    }
    out[n++] = i;
  }
  return n;
}

std::uint64_t LigandGrid::key(const Cell& c) {
  return static_cast<std::uint64_t>(c[0] + kOffset) | static_cast<std::uint64_t>(c[1] + kOffset) << 21 |
         static_cast<std::uint64_t>(c[2] + kOffset) << 42;
}

std::pair<int, int> LigandGrid::cell_range(const Cell& c) const {
  const std::uint64_t k = key(c);
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), k);
  if (it == keys_.end() || *it != k) return {0, 0};
  const auto i = it - keys_.begin();
  return {starts_[i], starts_[i + 1]};
}

}  // namespace biofsi::adhesion
