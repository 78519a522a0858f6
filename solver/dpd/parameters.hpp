#pragma once
// Parameters of a DPD fluid (thesis section 2.6, eq. 77-82; Table 6.1).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace biofsi::dpd {

using Vec3 = Eigen::Vector3d;

// Symmetric per-type-pair coefficients a_ij (eq. 78) and gamma_ij (eq. 79).
// Types are small integers 0..types-1 (fluid, wall, membrane, ...).
class InteractionTable {
public:
  explicit InteractionTable(int types = 1, double a = 25.0, double gamma = 4.5);
  void set(int ti, int tj, double a, double gamma);
  int types() const { return types_; }
  double a(int ti, int tj) const { return a_[index(ti, tj)]; }
  double gamma(int ti, int tj) const { return gamma_[index(ti, tj)]; }

private:
  std::size_t index(int ti, int tj) const;
  int types_;
  std::vector<double> a_, gamma_;
};

struct Parameters {
  double cutoff = 1.0;  // r_c
  double kBT = 1.0;     // sigma^2 = 2 gamma kBT (eq. 81)
  double dt = 0.01;     // time step
  // Groot-Warren predictor v~ = v + lambda dt f. 0.5 (plain velocity-Verlet) for this fluid:
  // GW's 0.65 was tuned for s = 2 at dt = 0.04; at dt = 0.01 and s = 1/2 the remaining
  // temperature error is +0.5% (tests/dpd/test_temperature.cpp), at the thesis dt = 2.5e-4
  // it is negligible.
  double lambda = 0.5;
  double weight_exponent = 0.5;  // s in w_D = w_R^2 = (1 - r/r_c)^s; 1/2 thesis (eq. 81), 2 GW
  double mass = 1.0;             // every particle has this mass (eq. 82: unity)
  std::uint64_t seed = 1;        // keys the pair random numbers together with ids and step
  double skin = 0.3;             // Verlet-list skin: list radius r_c + skin
  int sort_every = 10;           // spatially sort particles every N list rebuilds (0 = never)
  InteractionTable pairs;

  // Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
};

}  // namespace biofsi::dpd
