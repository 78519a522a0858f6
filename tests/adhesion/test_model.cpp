// The Monte Carlo bond model: formation/rupture frequencies against 1 - exp(-k dt),
// formation only inside d_on, at most one bond per receptor and ligand, equal and opposite
// spring forces equal to minus the energy gradient, reproducibility for a seed and
// independence of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "adhesion/model.hpp"
#include "adhesion/rates.hpp"

using namespace biofsi::adhesion;

namespace {

// side x side receptors at height `gap` straight above their ligands, 1 apart laterally
// (> d_on, so each receptor has exactly one candidate ligand).
struct Pairs {
  Eigen::Matrix3Xd receptors, ligands;
};
Pairs aligned_pairs(int side, double gap) {
  Pairs p{Eigen::Matrix3Xd(3, side * side), Eigen::Matrix3Xd(3, side * side)};
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      p.ligands.col(i * side + j) = Vec3(i, j, 0.0);
      p.receptors.col(i * side + j) = Vec3(i, j, gap);
    }
  return p;
}

Eigen::Matrix3Xd random_points(int n, const Vec3& lo, const Vec3& hi, unsigned seed) {
  std::mt19937 rng(seed);
  Eigen::Matrix3Xd x(3, n);
  for (int k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a) x(a, k) = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
  return x;
}

// Fraction of trials with an event, and its 4-sigma binomial band around p.
void expect_frequency(long events, long trials, double p) {
  const double f = static_cast<double>(events) / trials;
  EXPECT_NEAR(f, p, 4.0 * std::sqrt(p * (1.0 - p) / trials) + 1e-12)
      << events << " of " << trials << " trials, expected p = " << p;
}

}  // namespace

TEST(AdhesionModel, FormationFrequencyIsOneMinusExpOfOnRateTimesStep) {
  for (double dt : {2.5e-4, 5e-5}) {
    AdhesionParameters par;
    par.dt = dt;
    const double gap = 0.05;
    const Pairs pairs = aligned_pairs(50, gap);
    long formed = 0, trials = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      par.seed = seed;
      AdhesionModel model(par, pairs.receptors.cols(), pairs.ligands);
      formed += model.step(pairs.receptors, 0).formed.size();
      trials += pairs.receptors.cols();
    }
    expect_frequency(formed, trials, 1.0 - std::exp(-on_rate(par, gap) * dt));
  }
}

TEST(AdhesionModel, RuptureFrequencyIsOneMinusExpOfOffRateTimesStep) {
  for (double dt : {0.05, 2.5e-4}) {
    AdhesionParameters par;
    par.dt = dt;
    par.k_on0 = 0.0;  // no re-formation, so every bond is tested once per step
    const double gap = 0.08;
    const Pairs pairs = aligned_pairs(50, gap);
    long broken = 0, trials = 0;
    for (std::uint64_t seed = 1; seed <= (dt > 0.01 ? 8u : 200u); ++seed) {
      par.seed = seed;
      AdhesionModel model(par, pairs.receptors.cols(), pairs.ligands);
      for (int k = 0; k < pairs.receptors.cols(); ++k) model.form_bond(k, k, 0);
      broken += model.step(pairs.receptors, 1).ruptured.size();
      trials += pairs.receptors.cols();
    }
    expect_frequency(broken, trials, 1.0 - std::exp(-off_rate(par, gap) * dt));
  }
}

TEST(AdhesionModel, SurvivalOverSeveralStepsIsExpOfMinusOffRateTimesTime) {
  AdhesionParameters par;
  par.dt = 0.02;
  par.k_on0 = 0.0;
  const double gap = 0.06;
  const Pairs pairs = aligned_pairs(100, gap);
  AdhesionModel model(par, pairs.receptors.cols(), pairs.ligands);
  for (int k = 0; k < pairs.receptors.cols(); ++k) model.form_bond(k, k, 0);
  for (int n = 1; n <= 10; ++n) model.step(pairs.receptors, n);
  const double survival = std::exp(-off_rate(par, gap) * 10 * par.dt);
  expect_frequency(model.bond_count(), pairs.receptors.cols(), survival);
}

TEST(AdhesionModel, BondsFormOnlyInsideTheAssociationDistance) {
  AdhesionParameters par;
  par.dt = 1.0;  // P_on ~ 1 inside d_on: anything allowed to form does
  // Just outside d_on: never; just inside: nearly always.
  for (double gap : {par.d_on, par.d_on * (1 + 1e-9), 1.5 * par.d_on}) {
    const Pairs pairs = aligned_pairs(10, gap);
    AdhesionModel model(par, pairs.receptors.cols(), pairs.ligands);
    for (int n = 0; n < 50; ++n) EXPECT_TRUE(model.step(pairs.receptors, n).formed.empty());
  }
  const Pairs inside = aligned_pairs(10, std::nextafter(par.d_on, 0.0));
  AdhesionModel model(par, inside.receptors.cols(), inside.ligands);
  EXPECT_EQ(model.step(inside.receptors, 0).formed.size(), 100u);
  // A random cloud: each bond formed with l < d_on; each bond at l >= d_off breaks.
  par.dt = 2.5e-4;
  const Eigen::Matrix3Xd ligands = random_points(2000, Vec3(0, 0, 0), Vec3(3, 3, 0), 1);
  Eigen::Matrix3Xd receptors = random_points(2000, Vec3(0, 0, 0.0), Vec3(3, 3, 0.15), 2);
  AdhesionModel cloud(par, receptors.cols(), ligands);
  long formed = 0;
  for (int n = 0; n < 20; ++n) {
    for (const Bond& b : cloud.step(receptors, n).formed) {
      EXPECT_LT(cloud.bond_vector(b, receptors).norm(), par.d_on);
      ++formed;
    }
  }
  EXPECT_GT(formed, 50);
  const int alive = cloud.bond_count();
  receptors.row(2).array() += par.d_off;  // every bond now longer than d_off
  const StepEvents events = cloud.step(receptors, 20);
  EXPECT_EQ(static_cast<int>(events.ruptured.size()), alive);
  EXPECT_EQ(cloud.bond_count(), 0);
}

TEST(AdhesionModel, EachReceptorAndLigandHoldsAtMostOneBond) {
  AdhesionParameters par;
  par.dt = 1.0;      // every candidate succeeds: maximal competition
  par.k_off0 = 0.3;  // some bonds break each step, freeing ends for new competitions
  // Many receptors around few ligands and the other way round.
  const Eigen::Matrix3Xd ligands = random_points(300, Vec3(0, 0, 0), Vec3(1, 1, 0), 3);
  const Eigen::Matrix3Xd receptors = random_points(900, Vec3(0, 0, 0), Vec3(1, 1, 0.09), 4);
  AdhesionModel model(par, receptors.cols(), ligands);
  for (int n = 0; n < 30; ++n) {
    model.step(receptors, n);
    std::vector<int> per_receptor(receptors.cols()), per_ligand(ligands.cols());
    for (const Bond& b : model.bonds()) {
      ++per_receptor[b.receptor], ++per_ligand[b.ligand];
      EXPECT_EQ(model.ligand_of(b.receptor), b.ligand);
      EXPECT_EQ(model.receptor_of(b.ligand), b.receptor);
    }
    EXPECT_LE(*std::max_element(per_receptor.begin(), per_receptor.end()), 1);
    EXPECT_LE(*std::max_element(per_ligand.begin(), per_ligand.end()), 1);
  }
  EXPECT_GT(model.bond_count(), 100);
}

TEST(AdhesionModel, ForcesAreEqualOppositeAndMinusTheEnergyGradient) {
  AdhesionParameters par;
  par.dt = 1.0;
  const Eigen::Matrix3Xd ligands = random_points(400, Vec3(0, 0, 0), Vec3(2, 2, 0), 5);
  Eigen::Matrix3Xd receptors = random_points(400, Vec3(0, 0, 0), Vec3(2, 2, 0.09), 6);
  AdhesionModel model(par, receptors.cols(), ligands);
  model.step(receptors, 0);
  ASSERT_GT(model.bond_count(), 20);
  Eigen::Matrix3Xd fr = Eigen::Matrix3Xd::Zero(3, receptors.cols());
  Eigen::Matrix3Xd fl = Eigen::Matrix3Xd::Zero(3, ligands.cols());
  model.add_forces(receptors, fr, &fl);
  const double scale = par.spring_constant * par.d_on;
  for (const Bond& b : model.bonds()) EXPECT_LT((fr.col(b.receptor) + fl.col(b.ligand)).norm(), 1e-12 * scale);
  EXPECT_LT((fr.rowwise().sum() + fl.rowwise().sum()).norm(), 1e-9 * scale);
  // Central differences of the total spring energy in every receptor coordinate.
  const double h = 1e-7;
  for (const Bond& b : model.bonds())
    for (int a = 0; a < 3; ++a) {
      Eigen::Matrix3Xd plus = receptors, minus = receptors;
      plus(a, b.receptor) += h, minus(a, b.receptor) -= h;
      const double grad = (model.energy(plus) - model.energy(minus)) / (2 * h);
      EXPECT_NEAR(fr(a, b.receptor), -grad, 1e-5 * scale);
    }
  // Unbonded receptors feel nothing.
  for (int r = 0; r < receptors.cols(); ++r) {
    if (model.ligand_of(r) < 0) {
      EXPECT_EQ(fr.col(r).norm(), 0.0);
    }
  }
}

namespace {

// 300 steps of receptors oscillating above a ligand wall; returns every event.
std::vector<Bond> history(std::uint64_t seed, int threads) {
  omp_set_num_threads(threads);
  AdhesionParameters par;
  par.seed = seed;
  par.dt = 1e-3;
  const Eigen::Matrix3Xd ligands = random_points(1500, Vec3(0, 0, 0), Vec3(4, 4, 0), 7);
  const Eigen::Matrix3Xd base = random_points(3000, Vec3(0, 0, 0.0), Vec3(4, 4, 0.1), 8);
  AdhesionModel model(par, base.cols(), ligands);
  model.set_parallel_threshold(0);  // use the threads even for a handful of free receptors
  std::vector<Bond> all;
  for (long n = 0; n < 300; ++n) {
    Eigen::Matrix3Xd x = base;
    for (int k = 0; k < x.cols(); ++k) x(2, k) += 0.04 * std::sin(0.05 * n + k);
    const StepEvents e = model.step(x, n);
    all.insert(all.end(), e.formed.begin(), e.formed.end());
    for (const Rupture& r : e.ruptured) all.push_back({r.bond.receptor, r.bond.ligand, -r.step});
  }
  all.insert(all.end(), model.bonds().begin(), model.bonds().end());
  return all;
}

}  // namespace

TEST(AdhesionModel, SameSeedSameBondsAndThreadCountDoesNotMatter) {
  const int saved = omp_get_max_threads();
  const std::vector<Bond> one = history(11, 1);
  const std::vector<Bond> two = history(11, 2);
  const std::vector<Bond> four = history(11, 4);
  const std::vector<Bond> again = history(11, 1);
  const std::vector<Bond> other = history(12, 1);
  omp_set_num_threads(saved);
  EXPECT_GT(one.size(), 500u);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, four);
  EXPECT_EQ(one, again);
  EXPECT_NE(one, other);
}

TEST(AdhesionModel, BondsAcrossAPeriodicBoundaryUseTheMinimumImage) {
  AdhesionParameters par;
  par.dt = 1.0;
  const Eigen::Matrix3Xd ligands = (Eigen::Matrix3Xd(3, 1) << 0.5, 0.01, 0.0).finished();
  const Eigen::Matrix3Xd receptors = (Eigen::Matrix3Xd(3, 1) << 0.5, 9.97, 0.05).finished();
  AdhesionModel model(par, 1, ligands, Vec3(0, 10.0, 0));
  EXPECT_EQ(model.step(receptors, 0).formed.size(), 1u);
  EXPECT_NEAR(model.bond_vector(model.bonds()[0], receptors).norm(), std::hypot(0.04, 0.05), 1e-12);
  AdhesionModel open(par, 1, ligands);
  EXPECT_TRUE(open.step(receptors, 0).formed.empty());
}

TEST(AdhesionModel, BadInputIsRejected) {
  AdhesionParameters par;
  const Pairs pairs = aligned_pairs(3, 0.05);
  AdhesionModel model(par, 9, pairs.ligands);
  EXPECT_THROW(model.step(Eigen::Matrix3Xd::Zero(3, 8), 0), std::invalid_argument);
  EXPECT_THROW(model.form_bond(9, 0, 0), std::invalid_argument);
  model.form_bond(0, 0, 0);
  EXPECT_THROW(model.form_bond(0, 1, 0), std::invalid_argument);
  EXPECT_THROW(model.form_bond(1, 0, 0), std::invalid_argument);
  EXPECT_THROW(AdhesionModel(par, -1, pairs.ligands), std::invalid_argument);
}
