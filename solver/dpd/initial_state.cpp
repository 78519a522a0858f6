#include "dpd/initial_state.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "dpd/simulation.hpp"

namespace biofsi::dpd {

Particles random_fluid(const Box& box, double density, double kBT, double mass, std::uint64_t seed, int type) {
  if (!(density > 0.0))
    throw std::invalid_argument("dpd: density = " + std::to_string(density) + " is outside the allowed range (0, inf)");
  const auto n = static_cast<std::size_t>(std::llround(density * box.volume()));
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, std::sqrt(kBT / mass));
  Particles p;
  p.reserve(n);
  Vec3 momentum = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 r(unit(engine) * box.length.x(), unit(engine) * box.length.y(), unit(engine) * box.length.z());
    const Vec3 v(gauss(engine), gauss(engine), gauss(engine));
    momentum += v;
    p.add(r, v, type);
  }
  const Vec3 mean = momentum / std::max<std::size_t>(n, 1);
  for (std::size_t i = 0; i < n; ++i) p.set_velocity(i, p.velocity(i) - mean);
  return p;
}

Particles equilibrated_fluid(const Vec3& box_length, double density, const Parameters& params, long steps) {
  const Box box(box_length);
  Simulation sim(box, params, random_fluid(box, density, params.kBT, params.mass, params.seed));
  sim.run(steps);
  return sim.particles();
}

}  // namespace biofsi::dpd
