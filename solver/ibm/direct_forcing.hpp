#pragma once
// Direct forcing with Tao's non-iterative correction (thesis 2.3.1.1):
//
//   F_n = 2 lambda_n rho_n (U_n - U*_n) / dt                       (eq. 66)
//
// lambda (eq. 67; INTERPRETATIONS.md: IB: Tao's lambda): the row sum of the interpolation-spreading
// matrix A_nm = sum_x delta(x - X_n) delta(x - X_m) dV_m dx^3, which maps the
// point forces F_m (times dt / 2 rho) to the velocity change they cause at X_n:
//
//   lambda_n = 1 / sum_x sum_m delta(x - X_m) delta(x - X_n) dV_m dx^3
//
// delta ~ 1/length^3 and dV, dx^3 ~ length^3, so lambda is a pure number
// (eq. 67's "Delta s Delta x^5" is dV dx^3 with dV = Delta s dx^2). It makes the
// forced velocity hit U where neighbouring supports overlap: for a uniform
// U - U* the lumped system A (lambda (U - U*)) = U - U* holds row by row.
// Computed as g(x) = sum_m delta(x - X_m) dV_m spread into a scratch field,
// then lambda_n = 1 / (g interpolated at X_n): two passes over the supports.
#include <vector>

#include <Eigen/Core>

#include "ibm/points.hpp"
#include "ibm/support.hpp"

namespace biofsi::ibm {

// lambda of every point of every body (bodies whose supports overlap correct
// each other). scratch: a zero field of the storage's padded size; it is
// returned zero again (only support cells are touched).
void tao_lambda(const std::vector<const Support*>& supports, const std::vector<LagrangianPoints*>& bodies,
                std::vector<double>& scratch);

// F of eq. 66 from the body's velocity, unforced, density and lambda.
void direct_force(LagrangianPoints& body, double dt = 1.0);

}  // namespace biofsi::ibm
