#include "ctc/fluid_alone.hpp"

#include <cmath>

#include "dpd/initial_state.hpp"

namespace biofsi::ctc {

dpd::Simulation fluid_alone(const CtcParameters& p, std::size_t particles) {
  dpd::Parameters f;
  f.kBT = p.fluid.kBT, f.dt = p.fluid.dt;
  f.pairs = dpd::InteractionTable(1, p.fluid.repulsion, p.fluid.friction);
  const double side = std::cbrt(double(particles) / p.fluid.number_density);
  const dpd::Box box(Eigen::Vector3d::Constant(side));
  dpd::Simulation sim(box, f, dpd::random_fluid(box, p.fluid.number_density, f.kBT, f.mass, 5));
  sim.run(20);
  return sim;
}

}  // namespace biofsi::ctc
