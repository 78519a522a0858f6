#pragma once
// The fluid-cilium system of thesis chapter 4 (Fig. 4.1, Table 4.1) in SI,
// and its lattice form for a given resolution. One cilium at the centre of
// the bottom plate of an L_d x W_d x H_d box, periodic in x and y, half-way
// bounce-back at the bottom, symmetry at the top (H_d = D/2), driven by
// dp/dx = A sin(2 pi f t), A = 8 rho u0 nu / D^2 (eq. 102), with
// Re_peak = u0 D / nu and Wo = D sqrt(2 pi f / nu) (eq. 100). A steady drive
// (the grid study of 3.4) uses the same A without the sine.
//
// Choices where the thesis is ambiguous (reproductions/INTERPRETATIONS.md, the "Cilium: ..."
// entries), all options here:
//  * basal spring units: ForceAtLength (M = L (k theta + alpha theta|theta|));
//    read as N m/rad the base would be clamped (k L / K_b ~ 2e6), which
//    contradicts the +-14.2 deg basal rotation of 4.2;
//  * basal spring quadratic term: stiffening (+|alpha|), chosen by comparison
//    with the thesis: as printed (alpha < 0) the moment turns over at 2.6 deg
//    and the baseline cilium collapses onto the wall within the first period,
//    while the thesis reports +-14.2 deg; with |alpha| the baseline at 10 cells
//    per L gives about +-10 deg, with alpha = 0 +-28 deg (measured with
//    `biofsi cilium reproductions/chapter4/scenes/baseline.ini --set
//    resolution.cells_per_length=10 --set cilium.spring_quadratic=...`);
//  * linear density: the excess (rho_c - rho) pi d^2/4 = 3.46e-12 kg/m,
//    because eq. 50 has rho_d = (rho_c - rho) A on its left-hand side; the
//    printed 8.72e-12 and the total rho_c A = 3.49e-11 are options;
//  * h (eq. 74) is the cilium radius, but the 4-point delta needs h >= dx:
//    h = max(radius, dx). Coarser than dx = radius (60 cells per 6 um) the
//    IB cilium is thicker than the real one;
//  * K_s (not in the thesis): 1e-7 N keeps the stretch below the thesis's
//    0.5 % for the flows of chapter 4 (tension ~ drag ~ 1e-10 N);
//  * ds = dx (thesis 3.4: "Delta s is set equal to the Delta x").
#include <string>

#include "core/enum_names.hpp"
#include "lbm/lattice_storage.hpp"
#include "lbm/model.hpp"
#include "structure/filament.hpp"
#include "units/lattice_units.hpp"

namespace biofsi::cilium {

enum class LinearDensity { excess, printed, total };
// The quadratic term of the basal spring M = lever (k theta + alpha theta|theta|):
// as printed (alpha = -1e-10 < 0: the moment peaks at 1.3 deg and turns over at 2.6 deg,
// basal_spring.hpp), stiffening (alpha -> +|alpha|), or none (alpha = 0, linear).
enum class SpringQuadratic { as_printed, stiffening, none };
constexpr std::array<core::Named<LinearDensity>, 3> enum_table(LinearDensity) {
  return {{{LinearDensity::excess, "excess"}, {LinearDensity::printed, "printed"}, {LinearDensity::total, "total"}}};
}
constexpr std::array<core::Named<SpringQuadratic>, 3> enum_table(SpringQuadratic) {
  return {{{SpringQuadratic::as_printed, "as_printed"},
           {SpringQuadratic::stiffening, "stiffening"},
           {SpringQuadratic::none, "none"}}};
}
using core::to_string;

struct PhysicalParameters {       // SI; defaults: Table 4.1 and the baseline of 4.2
  double plate_distance = 24e-6;  // D [m]
  double cilium_length = 6e-6;    // L [m] (L* = 1/4)
  double cilium_diameter = 0.2e-6;
  double spacing_x = 12e-6;      // L_d [m] (L_d* = 2)
  double spacing_y = 4.8e-6;     // W_d [m] (W_d* = 0.8)
  double fluid_density = 1000;   // rho_f [kg/m^3]
  double cilium_density = 1110;  // rho_c [kg/m^3]
  double viscosity = 1.2e-6;     // nu [m^2/s]
  double bending = 1.5e-23;      // K_b [N m^2]
  double spring_k = 4.6e-12;     // k [N/rad] (Resnick)
  double spring_alpha = -1e-10;  // alpha [N/rad^2] (Resnick)
  structure::SpringUnits spring_units = structure::SpringUnits::ForceAtLength;
  SpringQuadratic spring_quadratic = SpringQuadratic::stiffening;
  LinearDensity linear_density = LinearDensity::excess;
  double stretching = 1e-7;    // K_s [N]
  double reynolds_peak = 0.2;  // Re_peak (eq. 100); Re_PL (eq. 114) when power_law_index != 1
  // Chapter 5: nu = m gammadot^(n-1) (eq. 108). Choice (the thesis keeps "the other
  // physical parameters the same as the Newtonian case"): u0 = Re nu / D and f (Wo) use
  // the Newtonian nu above for every n, m follows from eq. 114 (m = u0^(2-n) D^n / Re_PL,
  // = nu at n = 1) and A from the steady profile eq. 115 with its centre velocity u0.
  double power_law_index = 1.0;
  double womersley = 0.6;   // Wo (eq. 100); 0 = steady drive
  bool with_cilium = true;  // false: the reference channel without it

  double radius() const { return 0.5 * cilium_diameter; }
  double effective_alpha() const;  // alpha after spring_quadratic
  double rho_d() const;            // kg/m, by `linear_density`
  double peak_velocity() const;    // u0 = Re nu / D
  double drive_amplitude() const;  // A = 8 rho u0 nu / D^2 [Pa/m]
  double frequency() const;        // f = Wo^2 nu / (2 pi D^2) [Hz], 0 if steady
  bool power_law() const { return power_law_index != 1.0; }
  double consistency() const;                                  // m of eq. 108 [m^2 s^(n-2)] (= nu at n = 1)
  void validate() const;                                       // std::invalid_argument naming the parameter
  bool operator==(const PhysicalParameters&) const = default;  // the same case
};

struct Resolution {
  int cells_per_length = 20;  // N = L / dx; ds = dx
  // Sets dt (eq. 11). 2: the largest tau that keeps the oscillating baseline's rows within
  // their bounds (validate_cilium_tau; reproductions/chapter4/levers/README.md).
  double tau = 2.0;
  lbm::Collision collision = lbm::Collision::mrt;
  bool mrt_magic = true;  // exact half-way wall for any tau (INTERPRETATIONS.md:
                          // LBM: MRT relaxation rates and the magic wall)
  // Lower bound of the delta width h, in cilium lengths L (0: none, h = max(radius, dx)).
  // A grid study sets it to hold h fixed in L, so that every grid discretises the same
  // diffuse cilium (validation/cilium_grid).
  double min_delta_width = 0;
};

// Everything in lattice units (dx = dt = rho = 1).
struct LatticeSetup {
  units::LatticeUnits units;
  lbm::Extent extent;
  double drive_amplitude = 0;  // force density
  double period = 0;           // steps; 0 = steady
  double peak_velocity = 0;    // u0
  double h = 1;                // delta width, cells
  lbm::Viscosity viscosity = lbm::Viscosity::newtonian;
  lbm::PowerLaw power_law;  // lattice units, when viscosity = power_law
  structure::FilamentParameters filament;
};

LatticeSetup lattice_setup(const PhysicalParameters& p, const Resolution& r);

}  // namespace biofsi::cilium
