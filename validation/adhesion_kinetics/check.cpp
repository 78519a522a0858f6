// Bond kinetics of the adhesion model (thesis section 2.8, Table 6.1 rates) on a static
// patch: a square lattice of receptors (spacing 1/sqrt(n_r), Table 6.1 receptor density)
// held at a fixed gap h = 0.075 < d_on straight above a ligand wall with one ligand under
// each receptor (the lattice spacing 0.46 > d_on leaves each receptor exactly one
// candidate). Each pair is then a two-state system with the rates of eq. 91/92 at l = h.
//
// (1) Relaxation from no bonds: the master equation dN/dt = k_on (N_tot - N) - k_off N gives
//     N(t) = N_tot pi (1 - exp(-(k_on + k_off) t)), pi = k_on / (k_on + k_off). Measured: the
//     stationary bond fraction (time average after 20 relaxation times; mean and standard
//     error over seeds) and the relaxation rate (least squares of ln(1 - N/N_stat) = -lambda t
//     through the origin while 1 - N/N_stat > 0.05, on the seed-averaged curve; jackknife
//     error over seeds).
//     The Monte Carlo rule (eq. 89/90, P = 1 - exp(-k dt) for each direction, one transition
//     per step) is a discrete-time chain with p = 1 - exp(-k_on dt), q = 1 - exp(-k_off dt):
//     stationary fraction p/(p+q), rate -ln(1-p-q)/dt. Both differ from the continuum by
//     O(k dt): at the thesis dt, k_on dt = 0.42, the bound fraction is 5e-4 low (relative),
//     the unbound fraction 20% high. The rows therefore compare the simulation with the
//     discrete-chain values at 4 standard errors (does the code implement the rule?) and
//     with the continuum values at 4 standard errors plus the computed O(dt) bias of the
//     rule (is the rule close to the master equation?), and give the observed order of the
//     bias over dt, dt/2, dt/4.
// (2) Lifetimes at fixed extension: all N_tot bonds formed at t = 0 (re-formation allowed,
//     only the first bonds counted); their survival is exp(-k_off t) at the sample times
//     t = n dt for any dt (geometric distribution). Fitted k_off = maximum likelihood with
//     censoring at the end of the run, against eq. 92 at l = h for the Table 6.1 rates, for
//     sigma_off x 20 (so that the extension dependence, 1.5% for Table 6.1, becomes 34%
//     and is resolved), and for the Bell option; plus the Kolmogorov distance of the
//     empirical survival from exp(-k_off t) (sqrt(N) D < 1.63: 1% level).
// (3) dt -> dt/2: fitted k_off and relaxation rate must agree within 4 combined standard
//     errors; the stationary fraction changes by the O(dt) rule bias (reported in units of
//     its standard error, required below 1e-3 relative).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "adhesion/model.hpp"
#include "adhesion/rates.hpp"
#include "summary.hpp"

using namespace biofsi::adhesion;
namespace bv = biofsi::validation;

namespace {

constexpr double kGap = 0.075;

struct Patch {
  Eigen::Matrix3Xd receptors, ligands;
};

Patch facing_patch(int side, double spacing) {
  Patch p{Eigen::Matrix3Xd(3, side * side), Eigen::Matrix3Xd(3, side * side)};
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      p.ligands.col(i * side + j) = Vec3(i * spacing, j * spacing, 0.0);
      p.receptors.col(i * side + j) = Vec3(i * spacing, j * spacing, kGap);
    }
  return p;
}

struct MeanError {
  double mean = 0.0, error = 0.0;
};

MeanError mean_error(const std::vector<double>& x) {
  double m = 0.0, v = 0.0;
  for (double xi : x) m += xi;
  m /= x.size();
  for (double xi : x) v += (xi - m) * (xi - m);
  return {m, std::sqrt(v / (x.size() - 1.0) / x.size())};
}

// Discrete-time chain of the rule at l = kGap.
struct Chain {
  double k_on, k_off, p, q;
  double continuum_fraction() const { return k_on / (k_on + k_off); }
  double discrete_fraction() const { return p / (p + q); }
  double continuum_rate() const { return k_on + k_off; }
  double discrete_rate(double dt) const { return -std::log(1.0 - p - q) / dt; }
};

Chain chain(const AdhesionParameters& par) {
  return {on_rate(par, kGap), off_rate(par, kGap), on_probability(par, kGap), off_probability(par, kGap)};
}

// Bond count after each step 1..steps (index 0: the empty start) for one seed.
std::vector<double> relax(const AdhesionParameters& par, const Patch& patch, long steps) {
  AdhesionModel model(par, patch.receptors.cols(), patch.ligands);
  std::vector<double> bonds(steps + 1, 0.0);
  for (long n = 1; n <= steps; ++n) {
    model.step(patch.receptors, n);
    bonds[n] = model.bond_count();
  }
  return bonds;
}

struct Relaxation {
  MeanError fraction;  // stationary bound fraction
  MeanError rate;      // fitted relaxation rate
};

// Least squares of ln(1 - N/N_stat) = -lambda t through the origin while 1 - N/N_stat > 0.05.
double fit_rate(const std::vector<double>& bonds, double stationary, double dt) {
  double st = 0.0, tt = 0.0;
  for (std::size_t n = 1; n < bonds.size(); ++n) {
    const double deficit = 1.0 - bonds[n] / stationary;
    if (deficit <= 0.05) break;
    const double t = n * dt;
    st += t * std::log(deficit), tt += t * t;
  }
  return -st / tt;
}

// Seeds seed_base, seed_base + 1, ...: each (law, dt) gets its own, so that the rows are
// statistically independent.
Relaxation measure_relaxation(AdhesionParameters par, const Patch& patch, int seeds, double duration,
                              std::uint64_t seed_base) {
  const long steps = std::lround(duration / par.dt);
  const double settle = 20.0 / chain(par).continuum_rate();
  const long first = std::lround(settle / par.dt);
  std::vector<std::vector<double>> curves;
  std::vector<double> fractions;
  for (int s = 0; s < seeds; ++s) {
    par.seed = seed_base + s;
    curves.push_back(relax(par, patch, steps));
    double sum = 0.0;
    for (long n = first; n <= steps; ++n) sum += curves.back()[n];
    fractions.push_back(sum / (steps - first + 1) / patch.receptors.cols());
  }
  const MeanError fraction = mean_error(fractions);
  // Jackknife over seeds for the rate fitted to the averaged curve.
  auto rate_without = [&](int left_out) {
    std::vector<double> mean(steps + 1, 0.0);
    int used = 0;
    for (int s = 0; s < seeds; ++s) {
      if (s == left_out) continue;
      for (long n = 0; n <= steps; ++n) mean[n] += curves[s][n];
      ++used;
    }
    for (double& m : mean) m /= used;
    double f = 0.0;
    for (int s = 0; s < seeds; ++s)
      if (s != left_out) f += fractions[s];
    return fit_rate(mean, f / used * patch.receptors.cols(), par.dt);
  };
  const double all = rate_without(-1);
  double jack = 0.0, var = 0.0;
  std::vector<double> partial;
  for (int s = 0; s < seeds; ++s) partial.push_back(rate_without(s)), jack += partial.back();
  jack /= seeds;
  for (double r : partial) var += (r - jack) * (r - jack);
  return {fraction, {all, std::sqrt(var * (seeds - 1.0) / seeds)}};
}

struct Lifetimes {
  double k_off = 0.0, error = 0.0;  // maximum likelihood estimate
  double ks_statistic = 0.0;        // sqrt(N) max |S_emp(n dt) - exp(-k_off_formula n dt)|
  long bonds = 0, ruptured = 0;
};

Lifetimes measure_lifetimes(AdhesionParameters par, const Patch& patch, int seeds, double duration,
                            std::uint64_t seed_base) {
  const long steps = std::lround(duration / par.dt);
  std::vector<long> survivors(steps + 1, 0);  // first bonds still alive after step n
  long exposure = 0, ruptured = 0, total = 0;
  for (int s = 0; s < seeds; ++s) {
    par.seed = seed_base + s;
    AdhesionModel model(par, patch.receptors.cols(), patch.ligands);
    for (int k = 0; k < patch.receptors.cols(); ++k) model.form_bond(k, k, 0);
    long alive = patch.receptors.cols();
    total += alive;
    survivors[0] += alive;
    for (long n = 1; n <= steps; ++n) {
      exposure += alive;  // rupture checks of first bonds in this step
      for (const Rupture& r : model.step(patch.receptors, n).ruptured)
        if (r.bond.formed_step == 0) --alive, ++ruptured;
      survivors[n] += alive;
    }
  }
  Lifetimes out;
  out.bonds = total, out.ruptured = ruptured;
  const double q = static_cast<double>(ruptured) / exposure;  // geometric MLE with censoring
  out.k_off = -std::log1p(-q) / par.dt;
  out.error = out.k_off / std::sqrt(static_cast<double>(ruptured));
  const double k = off_rate(par, kGap);
  for (long n = 0; n <= steps; ++n) {
    const double d = std::abs(static_cast<double>(survivors[n]) / total - std::exp(-k * n * par.dt));
    out.ks_statistic = std::max(out.ks_statistic, d);
  }
  out.ks_statistic *= std::sqrt(static_cast<double>(total));
  return out;
}

std::string with_dt(const std::string& what, int halvings) {
  static const char* names[] = {"dt", "dt/2", "dt/4"};
  return what + " [" + names[halvings] + "]";
}

}  // namespace

int main(int argc, char** argv) {
  bv::Summary summary("adhesion_kinetics", bv::parse_options(argc, argv));
  const bool quick = summary.quick();
  const AdhesionParameters table;  // Table 6.1
  const int side = 32;
  const Patch patch = facing_patch(side, 1.0 / std::sqrt(table.receptor_density));
  // Full: 49k lifetimes per law and dt, a 0.45% standard error, which resolves the 1.5%
  // extension dependence of k_off for the Table 6.1 rates too.
  const int relax_seeds = quick ? 8 : 32, life_seeds = quick ? 6 : 48;
  // Run lengths: relaxation in time units (~1700 relaxation times per unit); lifetimes in
  // mean lifetimes 1/k_off (survival exp(-6) = 0.25% at the end of a quick run).
  const double relax_time = quick ? 0.5 : 2.0, lifetimes = quick ? 6.0 : 10.0;
  std::printf("patch: %ld receptor-ligand pairs at gap %.3f; Table 6.1 rates at l = gap: "
              "k_on = %.2f, k_off = %.4f\n",
              static_cast<long>(patch.receptors.cols()), kGap, on_rate(table, kGap), off_rate(table, kGap));

  // (1) relaxation and stationary bond number, dt, dt/2, dt/4.
  std::vector<Relaxation> relaxations;
  std::vector<double> steps, biases;
  for (int h = 0; h < 3; ++h) {
    bv::Stopwatch clock;
    AdhesionParameters par = table;
    par.dt = table.dt / (1 << h);
    const Chain c = chain(par);
    const Relaxation r = measure_relaxation(par, patch, relax_seeds, relax_time, 1000 + 100 * h);
    relaxations.push_back(r);
    const double rule_bias = std::abs(c.discrete_fraction() - c.continuum_fraction());
    std::printf("dt = %.3g: bound fraction %.6f +- %.6f (continuum %.6f, rule %.6f); rate %.2f "
                "+- %.2f (continuum %.2f, rule %.2f); %.1f s\n",
                par.dt, r.fraction.mean, r.fraction.error, c.continuum_fraction(), c.discrete_fraction(), r.rate.mean,
                r.rate.error, c.continuum_rate(), c.discrete_rate(par.dt), clock.seconds());
    summary.error_row(with_dt("bound fraction vs rule p/(p+q) (abs)", h), r.fraction.mean, c.discrete_fraction(),
                      std::abs(r.fraction.mean - c.discrete_fraction()), 4.0 * r.fraction.error, clock.seconds());
    summary.error_row(with_dt("bound fraction vs k_on/(k_on+k_off) (abs)", h), r.fraction.mean, c.continuum_fraction(),
                      std::abs(r.fraction.mean - c.continuum_fraction()), 4.0 * r.fraction.error + rule_bias);
    summary.info_row(with_dt("bound fraction standard error", h), r.fraction.error);
    summary.info_row(with_dt("unbound fraction / continuum 1-pi", h),
                     (1.0 - r.fraction.mean) / (1.0 - c.continuum_fraction()));
    summary.error_row(with_dt("relaxation rate vs k_on+k_off (rel)", h), r.rate.mean, c.continuum_rate(),
                      std::abs(r.rate.mean / c.continuum_rate() - 1.0),
                      (4.0 * r.rate.error + std::abs(c.discrete_rate(par.dt) - c.continuum_rate())) /
                          c.continuum_rate());
    summary.info_row(with_dt("relaxation rate standard error", h), r.rate.error);
    steps.push_back(par.dt);
    biases.push_back(std::abs(r.fraction.mean - c.continuum_fraction()));
  }
  summary.order_row("bound fraction bias vs continuum, order in dt", bv::observed_order(steps, biases), 0.8);

  // (2) lifetimes at fixed extension, three rate laws, dt and dt/2.
  struct Law {
    const char* name;
    AdhesionParameters par;
  };
  AdhesionParameters amplified = table, bell = table;
  amplified.sigma_off = 20.0 * table.sigma_off;
  bell.rupture_law = RuptureLaw::bell;
  bell.bell_length = 1e-5;  // x_b K_s (l - l0) / kBT = 0.23 at l = gap
  const Law laws[] = {{"Table 6.1", table}, {"sigma_off x 20", amplified}, {"Bell x_b = 1e-5", bell}};
  for (int li = 0; li < 3; ++li) {
    const Law& law = laws[li];
    std::vector<Lifetimes> fits;
    for (int h = 0; h < 2; ++h) {
      bv::Stopwatch clock;
      AdhesionParameters par = law.par;
      par.dt = table.dt / (1 << h);
      const Lifetimes l =
          measure_lifetimes(par, patch, life_seeds, lifetimes / off_rate(par, kGap), 10000 + 1000 * li + 100 * h);
      fits.push_back(l);
      const double k = off_rate(par, kGap);
      std::printf("%s, dt = %.3g: k_off fit %.4f +- %.4f (eq. %.4f, k_off0 %.2f), %ld of %ld "
                  "ruptured, KS %.3f; %.1f s\n",
                  law.name, par.dt, l.k_off, l.error, k, par.k_off0, l.ruptured, l.bonds, l.ks_statistic,
                  clock.seconds());
      const std::string tag = std::string(law.name) + ": ";
      summary.error_row(with_dt(tag + "fitted k_off vs rate law at l = gap (rel)", h), l.k_off, k,
                        std::abs(l.k_off / k - 1.0), 4.0 * l.error / k, clock.seconds());
      summary.error_row(with_dt(tag + "survival vs exp(-k_off t), sqrt(N) KS", h), l.ks_statistic, 0.0, l.ks_statistic,
                        1.63);
      summary.info_row(with_dt(tag + "(fitted k_off - k_off0) / standard error", h), (l.k_off - par.k_off0) / l.error);
    }
    const double diff = std::abs(fits[0].k_off - fits[1].k_off);
    summary.error_row(std::string(law.name) + ": k_off(dt) - k_off(dt/2) (abs)", diff, 0.0, diff,
                      4.0 * std::hypot(fits[0].error, fits[1].error));
  }

  // (3) dt -> dt/2 for the relaxation.
  const double rate_diff = std::abs(relaxations[0].rate.mean - relaxations[1].rate.mean);
  summary.error_row("relaxation rate(dt) - rate(dt/2) (abs)", rate_diff, 0.0, rate_diff,
                    4.0 * std::hypot(relaxations[0].rate.error, relaxations[1].rate.error));
  const double frac_diff = std::abs(relaxations[0].fraction.mean - relaxations[1].fraction.mean);
  summary.error_row("bound fraction(dt) - fraction(dt/2) (abs)", frac_diff, 0.0, frac_diff, 1e-3);
  summary.info_row("bound fraction change on halving dt / its standard error",
                   frac_diff / std::hypot(relaxations[0].fraction.error, relaxations[1].fraction.error));
  return summary.finish();
}
