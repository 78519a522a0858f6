// Simulation::resumable/resume: the state between steps (simulation.hpp), for checkpoints.
#include <stdexcept>

#include "dpd/simulation.hpp"

namespace biofsi::dpd {

Simulation::Resumable Simulation::resumable() const {
  if (!forces_current_ || !list_current_)
    throw std::logic_error("dpd: the state is resumable only between steps, after the first");
  return {p_,
          x0_,
          y0_,
          z0_,
          fast_x_,
          fast_f_,
          largest_move2_,
          step_,
          builds_,
          last_substeps_,
          most_substeps_,
          fast_forces_current_};
}

void Simulation::resume(Resumable s) {
  const std::size_t n = s.particles.size();
  if (s.list_x.size() != n || s.list_y.size() != n || s.list_z.size() != n)
    throw std::invalid_argument("dpd: resumed list positions do not match the particle count");
  p_ = std::move(s.particles);
  check_types();
  // The list as it was built: the same particles, in the same order, at the build's positions.
  Particles at_build = p_;
  at_build.x = s.list_x, at_build.y = s.list_y, at_build.z = s.list_z;
  cells_.build(at_build);
  list_.build(box_, cells_, at_build);
  x0_ = std::move(s.list_x), y0_ = std::move(s.list_y), z0_ = std::move(s.list_z);
  largest_move2_ = s.largest_move2;
  step_ = s.step, builds_ = s.builds;
  last_substeps_ = s.last_substeps, most_substeps_ = s.most_substeps;
  clearance_.clear();  // a cache only: reflect() gives the same result without it
  locate_fast_particles();
  fast_x_ = std::move(s.fast_x), fast_f_ = std::move(s.fast_f);
  fast_forces_current_ = s.fast_forces_current && fast_hook_;
  forces_current_ = list_current_ = true;
}

}  // namespace biofsi::dpd
