#pragma once
// Where the receptors and ligands sit (thesis section 2.8, Table 6.1 densities n_r, n_l).
//
// Receptors are a subset of membrane vertices, ligands are points on the wall. Both are
// placed with a prescribed mean number per unit area:
//   * from weighted samples (membrane vertices with their areas, or wall sample points with
//     the areas they stand for): systematic sampling in a random order (Madow's
//     probability-proportional-to-size design): sample i is taken with probability exactly
//     density * area_i, which requires density * area_i <= 1 (each sample carries at most
//     one site), so the expected number per unit area is the density everywhere; the count
//     is floor or ceil of density * total area;
//   * on a parametrised patch r(u, v): rejection sampling of uniform points (acceptance
//     |r_u x r_v| / bound), round(density * area) of them.
// Both are reproducible for a seed (counter-based random numbers, random.hpp).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace biofsi::adhesion {

// Area of a vertex of a triangle mesh: one third of the area of each triangle around it
// (barycentric dual area), so the vertex areas sum to the mesh area.
Eigen::VectorXd vertex_areas(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles);

// Indices (increasing) of the samples taken, sample i with probability density * areas[i].
// Throws std::invalid_argument if density * areas[i] > 1 for some i (a coarser mesh than
// the site density allows) or for density <= 0 / negative areas.
std::vector<int> systematic_sample(const Eigen::VectorXd& areas, double density, std::uint64_t seed);

// Receptor sites: vertex indices of the mesh chosen by area at density n_r.
std::vector<int> receptor_sites(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles, double density,
                                std::uint64_t seed);

// The columns `indices` of `points` (e.g. the receptor positions of the current vertices).
Eigen::Matrix3Xd select_columns(const Eigen::Matrix3Xd& points, const std::vector<int>& indices);

// Ligands on a surface given by sample points that each stand for an area.
Eigen::Matrix3Xd ligands_from_samples(const Eigen::Matrix3Xd& samples, const Eigen::VectorXd& sample_areas,
                                      double density, std::uint64_t seed);

// A parametrised surface patch r(u, v), u in [u_min, u_max], v in [v_min, v_max].
struct SurfacePatch {
  std::function<Eigen::Vector3d(double u, double v)> map;
  double u_min = 0.0, u_max = 1.0, v_min = 0.0, v_max = 1.0;
};

// Area element |r_u x r_v| by central differences.
double area_element(const SurfacePatch& patch, double u, double v);
// Patch area by the midpoint rule on n x n cells (second order).
double patch_area(const SurfacePatch& patch, int n = 256);
// round(density * area) ligands, uniformly distributed over the patch (by area).
Eigen::Matrix3Xd ligands_on_patch(const SurfacePatch& patch, double density, std::uint64_t seed);

}  // namespace biofsi::adhesion
