#include "adhesion/sites.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "adhesion/random.hpp"

namespace biofsi::adhesion {

namespace {

void require_density(double density) {
  if (!(density > 0.0 && std::isfinite(density)))
    throw std::invalid_argument("adhesion: site density = " + std::to_string(density) +
                                " is outside the allowed range (0, inf)");
}

}  // namespace

Eigen::VectorXd vertex_areas(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles) {
  Eigen::VectorXd area = Eigen::VectorXd::Zero(vertices.cols());
  for (int t = 0; t < triangles.cols(); ++t) {
    for (int k = 0; k < 3; ++k)
      if (triangles(k, t) < 0 || triangles(k, t) >= vertices.cols())
        throw std::invalid_argument("adhesion: triangle " + std::to_string(t) + " has vertex index " +
                                    std::to_string(triangles(k, t)) + " outside [0, " +
                                    std::to_string(vertices.cols() - 1) + "]");
    const Eigen::Vector3d a = vertices.col(triangles(0, t)), b = vertices.col(triangles(1, t)),
                          c = vertices.col(triangles(2, t));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area[triangles(k, t)] += third;
  }
  return area;
}

std::vector<int> systematic_sample(const Eigen::VectorXd& areas, double density, std::uint64_t seed) {
  require_density(density);
  for (int i = 0; i < areas.size(); ++i) {
    const double expected = density * areas[i];
    if (!(areas[i] >= 0.0) || !std::isfinite(areas[i]) || expected > 1.0 + 1e-12) {
      std::ostringstream s;
      s << "adhesion: density * area of sample " << i << " = " << expected
        << " is outside the allowed range [0, 1] (each sample carries at most one site; "
           "refine the mesh or the wall samples)";
      throw std::invalid_argument(s.str());
    }
  }
  // A random order, so that the systematic grid of thresholds does not follow the
  // numbering of the samples.
  std::vector<int> order(areas.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> key(areas.size());
  for (int i = 0; i < areas.size(); ++i) key[i] = uniform01(seed, 0, i, 0, Event::site_order);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  // Thresholds u, u + 1, u + 2, ... on the cumulative expected count: sample i is hit with
  // probability exactly density * areas[i] (its share of the unit interval it falls in).
  const double u = uniform01(seed, 1, 0, 0, Event::site_order);
  std::vector<int> taken;
  double cumulative = 0.0;
  for (int i : order) {
    const double before = cumulative;
    cumulative += density * areas[i];
    if (std::ceil(cumulative - u) > std::ceil(before - u)) taken.push_back(i);
  }
  std::sort(taken.begin(), taken.end());
  return taken;
}

std::vector<int> receptor_sites(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles, double density,
                                std::uint64_t seed) {
  return systematic_sample(vertex_areas(vertices, triangles), density, seed);
}

Eigen::Matrix3Xd select_columns(const Eigen::Matrix3Xd& points, const std::vector<int>& indices) {
  Eigen::Matrix3Xd out(3, indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] < 0 || indices[k] >= points.cols())
      throw std::invalid_argument("adhesion: column index " + std::to_string(indices[k]) + " is outside [0, " +
                                  std::to_string(points.cols() - 1) + "]");
    out.col(k) = points.col(indices[k]);
  }
  return out;
}

Eigen::Matrix3Xd ligands_from_samples(const Eigen::Matrix3Xd& samples, const Eigen::VectorXd& sample_areas,
                                      double density, std::uint64_t seed) {
  if (sample_areas.size() != samples.cols())
    throw std::invalid_argument("adhesion: " + std::to_string(sample_areas.size()) + " sample areas for " +
                                std::to_string(samples.cols()) + " sample points");
  return select_columns(samples, systematic_sample(sample_areas, density, seed));
}

double area_element(const SurfacePatch& patch, double u, double v) {
  const double hu = 1e-6 * (patch.u_max - patch.u_min), hv = 1e-6 * (patch.v_max - patch.v_min);
  const Eigen::Vector3d ru = (patch.map(u + hu, v) - patch.map(u - hu, v)) / (2.0 * hu);
  const Eigen::Vector3d rv = (patch.map(u, v + hv) - patch.map(u, v - hv)) / (2.0 * hv);
  return ru.cross(rv).norm();
}

namespace {

void require_patch(const SurfacePatch& patch) {
  if (!patch.map) throw std::invalid_argument("adhesion: the surface patch has no map");
  if (!(patch.u_max > patch.u_min) || !(patch.v_max > patch.v_min)) {
    std::ostringstream s;
    s << "adhesion: patch parameter ranges [" << patch.u_min << ", " << patch.u_max << "] x [" << patch.v_min << ", "
      << patch.v_max << "] must have u_max > u_min and v_max > v_min";
    throw std::invalid_argument(s.str());
  }
}

// (u, v) of cell centre (i, j) on an n x n grid.
Eigen::Vector2d cell_centre(const SurfacePatch& p, int i, int j, int n) {
  return {p.u_min + (i + 0.5) * (p.u_max - p.u_min) / n, p.v_min + (j + 0.5) * (p.v_max - p.v_min) / n};
}

}  // namespace

double patch_area(const SurfacePatch& patch, int n) {
  require_patch(patch);
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d c = cell_centre(patch, i, j, n);
      sum += area_element(patch, c[0], c[1]);
    }
  return sum * (patch.u_max - patch.u_min) * (patch.v_max - patch.v_min) / (double(n) * n);
}

Eigen::Matrix3Xd ligands_on_patch(const SurfacePatch& patch, double density, std::uint64_t seed) {
  require_patch(patch);
  require_density(density);
  const long count = std::lround(density * patch_area(patch));
  // Rejection bound: 10% above the largest area element seen on a 64 x 64 grid; a sample
  // above it means the element varies faster than the grid resolves, and is an error.
  double largest = 0.0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const Eigen::Vector2d c = cell_centre(patch, i, j, 64);
      largest = std::max(largest, area_element(patch, c[0], c[1]));
    }
  const double bound = 1.1 * largest;
  Eigen::Matrix3Xd out(3, count);
  long accepted = 0;
  for (long attempt = 0; accepted < count; ++attempt) {
    if (attempt > 1000 * count + 1000)
      throw std::runtime_error("adhesion: ligand rejection sampling does not converge");
    const double u = patch.u_min + (patch.u_max - patch.u_min) * uniform01(seed, attempt, 0, 0, Event::patch_u);
    const double v = patch.v_min + (patch.v_max - patch.v_min) * uniform01(seed, attempt, 0, 0, Event::patch_v);
    const double element = area_element(patch, u, v);
    if (element > bound)
      throw std::runtime_error("adhesion: the patch's area element exceeds the rejection bound "
                               "(it varies faster than a 64 x 64 grid resolves)");
    if (uniform01(seed, attempt, 0, 0, Event::patch_accept) * bound < element) out.col(accepted++) = patch.map(u, v);
  }
  return out;
}

}  // namespace biofsi::adhesion
