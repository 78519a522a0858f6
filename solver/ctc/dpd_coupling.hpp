#pragma once
// Membrane vertices as DPD particles: the vertices are particles of the DPD system
// (thesis section 2.7, "a spring-based network model is integrated into the DPD"), held by
// their stable ids because dpd::Simulation reorders particles. These helpers gather the
// vertex positions and add the membrane forces to the particles' force arrays, from
// dpd::Simulation::set_external_forces (called at every force evaluation).
// Positions are taken as stored: a membrane that crosses a periodic face must be unwrapped
// first (positions_unwrapped).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "dpd/box.hpp"
#include "dpd/particles.hpp"

namespace biofsi::ctc {

// Appends one particle per vertex (at rest, of the given type) and returns their ids.
std::vector<std::uint32_t> add_vertex_particles(dpd::Particles& particles, const Eigen::Matrix3Xd& vertices, int type);

// Vertex positions, column k from the particle with id ids[k].
Eigen::Matrix3Xd gather_positions(const dpd::Particles& particles, const std::vector<std::uint32_t>& ids);
// The same, each vertex moved by whole periods to the minimum image of vertex 0.
Eigen::Matrix3Xd positions_unwrapped(const dpd::Particles& particles, const std::vector<std::uint32_t>& ids,
                                     const dpd::Box& box);

// particles.f[id of vertex k] += forces.col(k).
void add_forces_to_particles(dpd::Particles& particles, const std::vector<std::uint32_t>& ids,
                             const Eigen::Matrix3Xd& forces);

}  // namespace biofsi::ctc
