// The hardest wall impact of the chapter-6 quick runs, rebuilt: the f = 45 cell reached the
// outer wall of bend 3 at 37.6 r_c per time unit, normal to the wall (series.csv of
// reproductions/chapter6/runs/quick/curved_f45_s1: vz = -37.6 at t = 10.15, membrane on the
// wall at t = 10.16-10.17). The state itself is one hour of transit away, so the small
// straight vessel's cell (D = 8, d = 5) is thrown at the wall at that speed, with its
// cytoplasm, and followed until it has come to rest on the wall, at dt and at 2 dt. No
// particle crosses the membrane, so the particles inside it (counted by the exact ray parity
// of MembraneSurface::inside, not by the sweep) stay the cytoplasm, every step. (The per-step
// closest-point check that MembraneSweep replaced counted up to 6 leaked particles here at
// dt and 7 at 2 dt.) The impact is the same on one thread and on two, bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ctc/system.hpp"

using namespace biofsi::ctc;

namespace {

constexpr double impact_speed = 37.6;  // the bend-3 event's normal speed

CtcParameters impact_case(double dt) {
  CtcParameters p = small_straight_case();
  p.fluid.dt = dt;
  p.fluid.force_density = 45.0;  // the event's drive
  return p;
}

void throw_at_the_wall(double dt) {
  const CtcParameters p = impact_case(dt);
  CtcSystem system(p);
  const double v0 = system.cell_state().volume;
  long cell_particles = 0;  // vertices and cytoplasm, of mass 1: what the launch sets moving
  for (int t : system.fluid().particles().type) cell_particles += t == vertex || t == cytoplasm;
  system.launch_cell(Vec3(0.0, 0.0, -impact_speed));  // towards the lower wall, 1.5 away
  double closest = INFINITY, fastest = 0, volume_change = 0;
  const long steps = std::lround(0.12 / dt);
  for (long n = 0; n < steps; ++n) {
    system.step();
    ASSERT_EQ(system.leaks(), 0) << "dt = " << dt << ", step " << n + 1;
    const CellState s = system.cell_state();
    closest = std::min(closest, system.wall_contact(1.0).min_distance);
    fastest = std::max(fastest, -s.velocity.z());
    volume_change = std::max(volume_change, std::abs(s.volume / v0 - 1.0));
  }
  std::printf("dt = %g: %ld steps, %ld membrane contacts, %ld pinned, closest wall approach %.3g, "
              "largest |V/V0 - 1| %.3g, fastest approach %.1f\n",
              dt, steps, system.membrane_contacts(), system.pinned_particles(), closest, volume_change, fastest);
  EXPECT_LT(closest, 0.05);  // the membrane reached the wall: this was an impact
  EXPECT_EQ(system.pinned_particles(), 0);
  // The enclosed volume is held by the volume constraint, K_v (V - V0)^2 / (2 V0) (eq. 88),
  // which can store at most the energy the impact brings: the launch's kinetic energy
  // M U^2 / 2, plus the drive's work over the run and the cell's thermal energy, each under
  // 1 % of it (f/n = 15 along the vessel over 0.12 time units: 15 x 0.11 per particle, and
  // 1.5 kBT, against U^2 / 2 = 707). So |V/V0 - 1| <= sqrt(1.01 M U^2 / (K_v V0)) (0.15 for
  // this cell). The count of particles inside is exact: 0 leaks every step.
  const double bound =
      std::sqrt(1.01 * double(cell_particles) * impact_speed * impact_speed / (p.cell.membrane.volume_modulus * v0));
  std::printf("volume change bound %.3g\n", bound);
  EXPECT_LT(volume_change, bound);
}

}  // namespace

namespace {

// The fastest fluid particle's and the fastest membrane vertex's speed now.
struct Fastest {
  double fluid = 0, membrane = 0;
};
Fastest fastest_now(const CtcSystem& system) {
  const biofsi::dpd::Particles& p = system.fluid().particles();
  Fastest f;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.frozen[i]) continue;
    double& largest = p.type[i] == vertex ? f.membrane : f.fluid;
    largest = std::max(largest, p.velocity(i).norm());
  }
  return f;
}

}  // namespace

// The same impact with the cell also sliding along the wall (the bend-3 event's cell came in
// obliquely and slid on). A plasma particle caught between the sliding membrane and the
// no-slip wall, bounced back by both at every step, gains twice their relative velocity per
// step: without the squeezed ride (CtcSystem::squeezed_against_wall) the fastest one here
// reaches 5.1 r_c per step (speed 5080, 53 times the fastest vertex), ten times the
// watchdog's bound. With it the fastest is 3.1 times the fastest vertex: a ride (u), a wall
// reversal (-u) and one bounce (2u + u) give 3u; the bound 4u leaves room for the DPD force
// kicks and for vertex speeds sampled only at step ends.
TEST(CtcImpact, SlidingImpactPumpsNoParticle) {
  const double dt = 1e-3, slide = 40.0;
  CtcSystem system(impact_case(dt));
  system.launch_cell(Vec3(0.0, slide, -impact_speed));
  Fastest largest;
  for (long n = 0, steps = std::lround(0.12 / dt); n < steps; ++n) {
    system.step();
    ASSERT_EQ(system.leaks(), 0) << "step " << n + 1;
    const Fastest now = fastest_now(system);
    largest.fluid = std::max(largest.fluid, now.fluid), largest.membrane = std::max(largest.membrane, now.membrane);
  }
  std::printf("fastest fluid particle %.4g (%.3g r_c per step), fastest vertex %.4g, %ld squeezed rides\n",
              largest.fluid, largest.fluid * dt, largest.membrane, system.squeezed_particles());
  EXPECT_GT(system.squeezed_particles(), 0);  // particles were caught between the membrane and the wall
  EXPECT_LT(largest.fluid, 4.0 * largest.membrane);
  EXPECT_LT(largest.fluid * dt, 0.5);  // the transit watchdog's bound (ctc/transit_watchdog.hpp)
}

TEST(CtcImpact, HardestImpactLeaksNothingAtDt) { throw_at_the_wall(1e-3); }
TEST(CtcImpact, HardestImpactLeaksNothingAtTwiceDt) { throw_at_the_wall(2e-3); }

namespace {

// Every particle's position and velocity, in id order, after the first 40 steps of the
// impact on `threads` threads, and the membrane contacts so far.
std::vector<double> impact_with_threads(int threads, long& contacts) {
  omp_set_num_threads(threads);
  CtcSystem system(impact_case(1e-3));
  system.launch_cell(Vec3(0.0, 0.0, -impact_speed));
  for (int n = 0; n < 40; ++n) system.step();
  contacts = system.membrane_contacts();
  const biofsi::dpd::Particles& p = system.fluid().particles();
  std::vector<double> state;
  for (std::uint32_t i : p.index_by_id())
    for (double v : {p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i]}) state.push_back(v);
  return state;
}

}  // namespace

TEST(CtcImpact, BitwiseTheSameOnOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  long contacts_one = 0, contacts_two = 0;
  const std::vector<double> one = impact_with_threads(1, contacts_one);
  const std::vector<double> two = impact_with_threads(2, contacts_two);
  omp_set_num_threads(saved);
  EXPECT_GT(contacts_one, 0);  // the sweep bounced particles in this stretch
  EXPECT_EQ(contacts_one, contacts_two);
  EXPECT_TRUE(one == two);  // bit for bit (== on doubles), every particle
}
