#pragma once
// Lattice units <-> SI (thesis 2.1). A lattice has dx = dt = 1 and the fluid
// density 1; the SI scales are dx (from a reference length and the number of
// cells it spans), dt (from tau through eq. 11, or from a velocity and the
// Mach number it should have) and the density rho. Any quantity then converts
// by its dimension: a value with dimension L^a T^b M^c has the SI scale
// dx^a dt^b (rho dx^3)^c per lattice unit.
#include <stdexcept>
#include <string>

#include "lattice/d3q19.hpp"

namespace biofsi::units {

using lattice::cs2;  // c_s^2 of D3Q19 in lattice units (c_s = c/sqrt(3))

// Exponents of length, time and mass.
struct Dimension {
  double length = 0, time = 0, mass = 0;
};

namespace dim {
inline constexpr Dimension length{1, 0, 0};
inline constexpr Dimension time{0, 1, 0};
inline constexpr Dimension mass{0, 0, 1};
inline constexpr Dimension velocity{1, -1, 0};                 // m/s
inline constexpr Dimension acceleration{1, -2, 0};             // m/s^2 (also a body force per unit mass)
inline constexpr Dimension frequency{0, -1, 0};                // Hz
inline constexpr Dimension density{-3, 0, 1};                  // kg/m^3
inline constexpr Dimension force{1, -2, 1};                    // N
inline constexpr Dimension force_density{-2, -2, 1};           // N/m^3 (the LBM body force f_e, eq. 17-19)
inline constexpr Dimension pressure_gradient = force_density;  // Pa/m (dp/dx of eq. 102)
inline constexpr Dimension pressure{-1, -2, 1};                // Pa
inline constexpr Dimension kinematic_viscosity{2, -1, 0};      // m^2/s
inline constexpr Dimension dynamic_viscosity{-1, -1, 1};       // Pa s
inline constexpr Dimension energy{2, -2, 1};                   // J, also a torque N m
inline constexpr Dimension bending_rigidity{3, -2, 1};         // N m^2 (K_b of the cilium)
// The power-law consistency m of eq. 108 (nu = m gamma_dot^(n-1)), unit m^2 s^(n-2).
constexpr Dimension power_law_consistency(double n) { return {2, n - 2, 0}; }
}  // namespace dim

// Bad parameters: the message names the parameter, its value and what is allowed.
class UnitsError : public std::invalid_argument {
public:
  explicit UnitsError(const std::string& message) : std::invalid_argument(message) {}
};

// A reference length and the number of cells it spans: dx = metres / cells.
struct LengthScale {
  double metres;
  double cells;
};

class LatticeUnits {
public:
  // dt = (tau - 1/2) c_s^2 dx^2 / nu, eq. 11 solved for dt. Needs tau > 1/2.
  static LatticeUnits from_tau(LengthScale length, double viscosity, double density, double tau);
  // dt such that `velocity` becomes Ma c_s in lattice units: dt = Ma c_s dx / u;
  // tau then follows from eq. 11.
  static LatticeUnits from_mach(LengthScale length, double viscosity, double density, double velocity, double mach);

  double dx() const { return dx_; }         // m
  double dt() const { return dt_; }         // s
  double density() const { return rho_; }   // kg/m^3, lattice density 1
  double viscosity() const { return nu_; }  // m^2/s
  double tau() const { return tau_; }
  double lattice_viscosity() const { return lattice::viscosity_of_tau(tau_); }  // eq. 11 with dt = 1

  double scale(Dimension d) const;  // SI value of one lattice unit of dimension d
  double to_lattice(double value, Dimension d) const { return value / scale(d); }
  double to_si(double value, Dimension d) const { return value * scale(d); }
  double mach(double velocity) const;  // Ma = u_lattice / c_s for an SI velocity

private:
  LatticeUnits(double dx, double dt, double rho, double nu, double tau)
      : dx_(dx), dt_(dt), rho_(rho), nu_(nu), tau_(tau) {}
  double dx_, dt_, rho_, nu_, tau_;
};

}  // namespace biofsi::units
