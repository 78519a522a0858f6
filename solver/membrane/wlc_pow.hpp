#pragma once
// In-plane elasticity: every edge is a worm-like-chain spring plus a repulsive power-law
// spring (WLC-POW), eq. 85 corrected (INTERPRETATIONS.md: Membrane: WLC energy (eq. 85)),
// following Fedosov, Caswell &
// Karniadakis, Biophys. J. 98:2215 (2010) ("F10" below):
//   U_WLC(l) = (kBT l_max / 4p) (3x^2 - 2x^3)/(1 - x),   x = l / l_max,
//   U_POW(l) = k_p / ((m - 1) l^(m - 1)),
// whose derivative is the F10 spring force
//   dU/dl = (kBT/p) [1/(4(1-x)^2) - 1/4 + x] - k_p / l^m    (> 0: the spring pulls).
// Stress-free reference (F10 "stress-free model"): each spring has its own l0 (its length in
// the reference state), l_max = l0 / x0 and k_p chosen so that dU/dl(l0) = 0.
#include <cmath>
#include <vector>

#include "membrane/energy_term.hpp"
#include "membrane/triangle_mesh.hpp"

namespace biofsi::membrane {

struct WlcPowParameters {
  double kBT = 1.0;  // Table 6.1: the DPD energy unit is kBT at 310 K
  // x0 = l0/l_max = 1/2.2: the thesis (section 2.7) takes l_max = 2.2 l0, as F10 does.
  double x0 = 1.0 / 2.2;
  double exponent_m = 2.0;  // m = 2 (section 2.7, after F10)
  // Persistence length p. When it is not given (NaN), p is chosen per spring so that every
  // spring gives the linear shear modulus shear_modulus (see persistence_for_shear_modulus):
  // on a uniform mesh this is F10's choice; on a non-uniform mesh (a sphere mapped to a red
  // cell) it keeps the modulus uniform where F10's single p would make it vary like 1/l0.
  double persistence_length = NAN;
  // Target mu0 [energy/length^2]. Not in the thesis (Table 6.1 has no shear modulus); the
  // default is F10's healthy red cell, mu0 = 6.3 uN/m, in Table 6.1 units
  // (C_e / C_l^2 = 4.28e-21 J / 1e-12 m^2): 6.3e-6 / 4.28e-9 = 1472.
  double shear_modulus = 6.3e-6 / 4.28e-9;

  // Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
};

// dU/dl of eq. 85 for one spring (positive: attractive). Throws std::domain_error for
// l >= l_max.
double wlc_pow_tension(double l, double l_max, double persistence, double k_p, double m, double kBT);
double wlc_pow_energy(double l, double l_max, double persistence, double k_p, double m, double kBT);
// d^2U/dl^2, the spring's axial stiffness (grows as (1 - x)^-3 towards l_max).
double wlc_pow_stiffness(double l, double l_max, double persistence, double k_p, double m, double kBT);

// k_p making the spring force vanish at l0 (F10, stress-free model).
double stress_free_power_coefficient(double l0, double x0, double persistence, double m, double kBT);

// Linear shear modulus of a triangular network of identical springs (F10, the linear
// analysis of the hexagonal network):
//   mu0 = sqrt3 kBT/(4 p l_max x0) [x0/(2(1-x0)^3) - 1/(4(1-x0)^2) + 1/4]
//       + sqrt3 k_p (m+1)/(4 l0^(m+1)),
// i.e. (sqrt3/4)(U''(l0) - U'(l0)/l0); with the stress-free k_p it is (sqrt3/4) U''(l0).
double wlc_pow_shear_modulus(double l0, double x0, double persistence, double k_p, double m, double kBT);
// The p that gives the stress-free network of springs of length l0 the modulus mu0
// (mu0 is proportional to 1/p once k_p follows p).
double persistence_for_shear_modulus(double mu0, double l0, double x0, double m, double kBT);

class WlcPowSprings final : public EnergyTerm {
public:
  // One spring per mesh edge; the mesh vertices are the stress-free reference.
  WlcPowSprings(const TriangleMesh& mesh, const WlcPowParameters& parameters);

  std::string name() const override { return "WLC-POW springs (eq. 85)"; }
  double add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const override;
  // Each spring adds 2 spring_block_row_bound(T', T/l) to both of its vertices.
  void add_stiffness_bound(const Eigen::Matrix3Xd& x, Eigen::VectorXd& rows) const override;

  int spring_count() const { return static_cast<int>(edges_.size()); }
  double rest_length(int spring) const { return l0_[spring]; }
  double persistence_length(int spring) const { return p_[spring]; }
  double power_coefficient(int spring) const { return k_p_[spring]; }
  double mean_rest_length() const;
  // Largest l / l_max over the springs at x (1 is the WLC singularity).
  double largest_extension(const Eigen::Matrix3Xd& x) const;

private:
  int vertex_count_;
  std::vector<Edge> edges_;
  std::vector<double> l0_, p_, k_p_;
  WlcPowParameters parameters_;
};

}  // namespace biofsi::membrane
