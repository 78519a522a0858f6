#include "ctc/dpd_coupling.hpp"

#include <stdexcept>
#include <string>

namespace biofsi::ctc {

std::vector<std::uint32_t> add_vertex_particles(dpd::Particles& particles, const Eigen::Matrix3Xd& vertices, int type) {
  std::vector<std::uint32_t> ids;
  for (Eigen::Index k = 0; k < vertices.cols(); ++k) {
    const std::size_t index = particles.add(vertices.col(k), dpd::Vec3::Zero(), type);
    ids.push_back(particles.id[index]);
  }
  return ids;
}

Eigen::Matrix3Xd gather_positions(const dpd::Particles& particles, const std::vector<std::uint32_t>& ids) {
  const std::vector<std::uint32_t> index = particles.index_by_id();
  Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(ids.size()));
  for (std::size_t k = 0; k < ids.size(); ++k)
    x.col(static_cast<Eigen::Index>(k)) = particles.position(index.at(ids[k]));
  return x;
}

Eigen::Matrix3Xd positions_unwrapped(const dpd::Particles& particles, const std::vector<std::uint32_t>& ids,
                                     const dpd::Box& box) {
  Eigen::Matrix3Xd x = gather_positions(particles, ids);
  for (Eigen::Index k = 1; k < x.cols(); ++k) x.col(k) = x.col(0) + box.minimum_image(x.col(k) - x.col(0));
  return x;
}

void add_forces_to_particles(dpd::Particles& particles, const std::vector<std::uint32_t>& ids,
                             const Eigen::Matrix3Xd& forces) {
  if (forces.cols() != static_cast<Eigen::Index>(ids.size()))
    throw std::invalid_argument("add_forces_to_particles: " + std::to_string(forces.cols()) + " forces for " +
                                std::to_string(ids.size()) + " vertices");
  const std::vector<std::uint32_t> index = particles.index_by_id();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::uint32_t i = index.at(ids[k]);
    const Eigen::Vector3d f = forces.col(static_cast<Eigen::Index>(k));
    particles.fx[i] += f.x(), particles.fy[i] += f.y(), particles.fz[i] += f.z();
  }
}

}  // namespace biofsi::ctc
