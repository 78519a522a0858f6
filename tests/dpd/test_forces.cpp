// The optimised force path (cell list, Verlet list, blocked kernel, particle sorting)
// against a plain O(N^2) loop over all pairs; Newton's third law; momentum conservation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/pair_random.hpp"
#include "dpd/diagnostics.hpp"
#include "dpd/initial_state.hpp"
#include "dpd/simulation.hpp"

using namespace biofsi::dpd;

namespace {

Parameters two_type_parameters() {
  Parameters p;
  p.pairs = InteractionTable(2, 25.0, 4.5);
  p.pairs.set(0, 1, 40.0, 9.0);
  p.pairs.set(1, 1, 10.0, 2.0);
  return p;
}

// Every pair, minimum image, scalar formula; frozen particles get no force.
std::vector<Vec3> brute_force(const Particles& p, const Box& box, const Parameters& par, long step) {
  std::vector<Vec3> f(p.size(), Vec3::Zero());
  const auto key = biofsi::core::step_key(par.seed, step);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.frozen[i]) continue;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      const Vec3 rij = box.minimum_image(p.position(i) - p.position(j));
      const double r = rij.norm();
      if (r >= par.cutoff) continue;
      const double gamma = par.pairs.gamma(p.type[i], p.type[j]);
      const PairCoefficients c{par.pairs.a(p.type[i], p.type[j]), gamma, std::sqrt(2 * gamma * par.kBT / par.dt)};
      const double rv = rij.dot(p.velocity(i) - p.velocity(j)) / r;
      const double xi = biofsi::core::pair_random(p.id[i], p.id[j], key);
      f[i] += pair_force_magnitude(1 - r / par.cutoff, rv, xi, c, WeightGeneral{0.5 * par.weight_exponent}) * rij / r;
    }
  }
  return f;
}

Particles mixed_particles(const Box& box, int n_wall) {
  Particles p = random_fluid(box, 3.0, 1.0, 1.0, 11);
  for (std::size_t i = 0; i < p.size(); i += 3) p.type[i] = 1;
  for (int k = 0; k < n_wall; ++k) p.frozen[k * 7] = 1;
  return p;
}

}  // namespace

TEST(DpdForces, OptimisedPathEqualsAllPairsLoop) {
  for (double s : {0.5, 2.0}) {
    Parameters par = two_type_parameters();
    par.weight_exponent = s;
    const Box box(Vec3(5, 4, 6), {true, true, false});  // z bounded: no image along z
    Simulation sim(box, par, mixed_particles(box, 10));
    sim.run(3);              // the list now has a skin in use and the particles were sorted
    sim.modify_particles();  // forces at the current state with v~ = v:
    sim.compute_forces();
    const auto reference = brute_force(sim.particles(), box, par, sim.step_count());
    double worst = 0;
    for (std::size_t i = 0; i < reference.size(); ++i)
      worst = std::max(worst, (sim.particles().force(i) - reference[i]).norm());
    EXPECT_LT(worst, 1e-10) << "s = " << s;
  }
}

TEST(DpdForces, NewtonsThirdLawSumsToZero) {
  Parameters par = two_type_parameters();
  const Box box(Vec3(6, 6, 6));
  Simulation sim(box, par, random_fluid(box, 3.0, 1.0, 1.0, 5));
  sim.compute_forces();
  Vec3 sum = Vec3::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    sum += sim.particles().force(i);
    scale += sim.particles().force(i).norm();
  }
  EXPECT_LT(sum.norm(), 1e-13 * scale);
}

TEST(DpdForces, TotalMomentumConservedWithoutBodyForceOrWalls) {
  Parameters par;
  const Box box(Vec3(6, 6, 6));
  Particles start = random_fluid(box, 3.0, 1.0, 1.0, 9);
  for (std::size_t i = 0; i < start.size(); ++i) start.vx[i] += 0.3;  // a drift to keep
  const Vec3 p0 = total_momentum(start, 1.0);
  Simulation sim(box, par, start);
  sim.run(300);
  const Vec3 p1 = total_momentum(sim.particles(), 1.0);
  // Round-off only: ~N * steps * eps * |F| dt.
  EXPECT_LT((p1 - p0).norm(), 1e-9) << p1.transpose() << " vs " << p0.transpose();
  EXPECT_GT(p0.x(), 100.0);
}

// The external-force hook (membrane, adhesion): an equal-and-opposite pair added to two
// particles keeps the momentum; a net force G on one particle (by id) adds G t exactly.
TEST(DpdForces, ExternalForceHookActsOnParticlesById) {
  Parameters par;
  const Box box(Vec3(6, 6, 6));
  Particles start = random_fluid(box, 3.0, 1.0, 1.0, 11);
  const Vec3 p0 = total_momentum(start, 1.0);
  const Vec3 G(0.5, -0.25, 1.0);
  const std::uint32_t target = start.id[7];
  auto find = [](const Particles& p, std::uint32_t id) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.id[i] == id) return i;
    return std::size_t(-1);
  };
  Simulation sim(box, par, start);
  long calls = 0;
  sim.set_external_forces([&](Particles& p) {
    ++calls;
    const std::size_t i = find(p, target);
    p.fx[i] += G.x(), p.fy[i] += G.y(), p.fz[i] += G.z();
  });
  sim.run(200);
  const Vec3 p1 = total_momentum(sim.particles(), 1.0);
  EXPECT_LT((p1 - p0 - G * sim.time()).norm(), 1e-9) << (p1 - p0).transpose();
  EXPECT_EQ(calls, 201);  // the first evaluation plus one per step
}
