#include "ibm/direct_forcing.hpp"

#include <stdexcept>
#include <string>

#include "ibm/transfer.hpp"

namespace biofsi::ibm {

void tao_lambda(const std::vector<const Support*>& supports, const std::vector<LagrangianPoints*>& bodies,
                std::vector<double>& scratch) {
  // g(x) = sum_m delta(x - X_m) dV_m over all bodies.
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Support& s = *supports[b];
    const Eigen::VectorXd& dV = bodies[b]->volume;
    for (Eigen::Index m = 0; m < s.points(); ++m)
      for (std::size_t k = s.begin(m); k < s.end(m); ++k) scratch[std::size_t(s.cell(k))] += s.weight(k) * dV[m];
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) interpolate(*supports[b], scratch.data(), bodies[b]->lambda);
  for (const Support* s : supports)
    for (const std::ptrdiff_t c : s->cells()) scratch[std::size_t(c)] = 0.0;
  for (LagrangianPoints* body : bodies)
    for (Eigen::Index n = 0; n < body->size(); ++n) {
      if (!(body->lambda[n] > 0.0))
        throw std::runtime_error("immersed body '" + body->name + "': point " + std::to_string(n) +
                                 " has no fluid cells in its support (lambda undefined)");
      body->lambda[n] = 1.0 / body->lambda[n];
    }
}

void direct_force(LagrangianPoints& body, double dt) {
  for (Eigen::Index n = 0; n < body.size(); ++n)
    body.force.col(n) = (2.0 * body.lambda[n] * body.density[n] / dt) * (body.velocity.col(n) - body.unforced.col(n));
}

}  // namespace biofsi::ibm
