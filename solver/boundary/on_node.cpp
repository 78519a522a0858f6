#include "boundary/on_node.hpp"

#include <cmath>

#include "lbm/collision.hpp"

namespace biofsi::boundary {

using lattice::c;
using lattice::Q;

std::array<int, 3> inward_normal(Face f) {
  std::array<int, 3> n{0, 0, 0};
  n[axis_of(f)] = is_max(f) ? -1 : 1;
  return n;
}

int normal_component(Face f, int i) {
  const auto n = inward_normal(f);
  return c[i][0] * n[0] + c[i][1] * n[1] + c[i][2] * n[2];
}

namespace {

// Unknowns from the bounce-back of the non-equilibrium part plus the
// transverse momentum correction N_b = (1/2) sum_tangential f c_b - rho u_b / 3.
void rebuild_unknowns(Populations& f, Face face, double rho, const Vec3& u) {
  const int normal_axis = axis_of(face);
  Vec3 N{0, 0, 0};
  for (int b = 0; b < 3; ++b) {
    if (b == normal_axis) continue;
    double tangential = 0;
    for (int i = 0; i < Q; ++i)
      if (normal_component(face, i) == 0) tangential += c[i][b] * f[i];
    N[b] = 0.5 * tangential - rho * u[b] / 3.0;
  }
  for (int i = 0; i < Q; ++i) {
    if (normal_component(face, i) <= 0) continue;
    const double cu = c[i][0] * u[0] + c[i][1] * u[1] + c[i][2] * u[2];
    double value = f[lattice::opposite[i]] + 2.0 * lattice::w[i] * rho * cu / lattice::cs2;
    for (int b = 0; b < 3; ++b)
      if (b != normal_axis) value -= c[i][b] * N[b];
    f[i] = value;
  }
}

// sum of the tangential populations and twice the leaving ones.
double known_mass(const Populations& f, Face face) {
  double s = 0;
  for (int i = 0; i < Q; ++i) {
    const int cn = normal_component(face, i);
    if (cn == 0) s += f[i];
    if (cn < 0) s += 2.0 * f[i];
  }
  return s;
}

}  // namespace

double zou_he_velocity(Populations& f, Face face, const Vec3& u) {
  const auto n = inward_normal(face);
  const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
  const double rho = known_mass(f, face) / (1.0 - un);
  rebuild_unknowns(f, face, rho, u);
  return rho;
}

double zou_he_pressure(Populations& f, Face face, double rho) {
  const auto n = inward_normal(face);
  const double un = 1.0 - known_mass(f, face) / rho;
  const Vec3 u{un * n[0], un * n[1], un * n[2]};
  rebuild_unknowns(f, face, rho, u);
  return un;
}

void neem_velocity(Populations& f, const Populations& neighbour, const Vec3& u_wall) {
  const double rho_n = lattice::density(neighbour);
  const Vec3 j = lattice::momentum(neighbour);
  const Vec3 u_n{j[0] / rho_n, j[1] / rho_n, j[2] / rho_n};
  for (int i = 0; i < Q; ++i)
    f[i] = lattice::equilibrium(i, rho_n, u_wall) + (neighbour[i] - lattice::equilibrium(i, rho_n, u_n));
}

void outflow_neumann(Populations& f, Face face, const Populations& inner1) {
  for (int i = 0; i < Q; ++i)
    if (normal_component(face, i) > 0) f[i] = inner1[i];
}

void outflow_extrapolation(Populations& f, Face face, const Populations& inner1, const Populations& inner2) {
  for (int i = 0; i < Q; ++i)
    if (normal_component(face, i) > 0) f[i] = 2.0 * inner1[i] - inner2[i];
}

void outflow_convective(Populations& f, Face face, const Populations& previous, const Populations& inner1,
                        double alpha) {
  for (int i = 0; i < Q; ++i)
    if (normal_component(face, i) > 0) f[i] = (previous[i] + alpha * inner1[i]) / (1.0 + alpha);
}

void rebuild_site(Populations& f, OnNodeSite& site, const Populations& inner1, const Populations& inner2) {
  switch (site.type) {
  case Type::zou_he_velocity:
    zou_he_velocity(f, site.face, site.velocity);
    break;
  case Type::zou_he_pressure:
    zou_he_pressure(f, site.face, site.density);
    break;
  case Type::neem_velocity:
    neem_velocity(f, inner1, site.velocity);
    break;
  case Type::outflow_neumann:
    outflow_neumann(f, site.face, inner1);
    break;
  case Type::outflow_extrapolation:
    outflow_extrapolation(f, site.face, inner1, inner2);
    break;
  case Type::outflow_convective: {
    // alpha = U dt/dx (eq. 43-44), U given or the inner node's normal speed.
    double U = site.convective_velocity;
    if (U < 0) U = std::abs(lbm::cell_moments<false>(inner1.data(), nullptr).u[axis_of(site.face)]);
    outflow_convective(f, site.face, site.has_previous ? site.previous : inner1, inner1, U);
    site.previous = f;
    site.has_previous = true;
    break;
  }
  case Type::periodic:     // link conditions have no on-node sites; listed, not defaulted,
  case Type::bounce_back:  // so that -Wswitch names a new condition left without a case
  case Type::symmetry:
    break;
  }
}

}  // namespace biofsi::boundary
