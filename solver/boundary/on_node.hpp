#pragma once
// On-node boundary conditions: they rebuild the unknown incoming populations
// of a boundary node (those with c_i . n > 0, n the inward normal) before it
// collides. Pure functions of the node's populations, so they are tested
// alone: each must reproduce the prescribed density and velocity exactly.
#include <array>
#include <cstddef>

#include "boundary/faces.hpp"
#include "lattice/equilibrium.hpp"

namespace biofsi::boundary {

using lattice::Populations;
using lattice::Vec3;

// Inward normal of a face as an integer vector.
std::array<int, 3> inward_normal(Face f);
// c_i . n: > 0 unknown (enters from outside), 0 tangential, < 0 leaving.
int normal_component(Face f, int i);

// Zou-He velocity (eq. 31-38; 3D: Hecht & Harting 2010): sets the unknowns so
// that the node has velocity u; returns the density that follows from the knowns.
double zou_he_velocity(Populations& f, Face face, const Vec3& u);
// Zou-He pressure: density rho and zero tangential velocity; returns u . n.
double zou_he_pressure(Populations& f, Face face, double rho);
// Non-equilibrium extrapolation (eq. 29): every population of the node is
// f^eq(rho_n, u_wall) + (f_n - f^eq(rho_n, u_n)), n the next node inward.
void neem_velocity(Populations& f, const Populations& neighbour, const Vec3& u_wall);
// Outflows on the unknowns: Neumann f = f_1 (eq. 40); extrapolation
// f = 2 f_1 - f_2 (eq. 45); convective f = (f_prev + a f_1)/(1 + a) (eq. 44),
// where f_1, f_2 are the first and second nodes inward.
void outflow_neumann(Populations& f, Face face, const Populations& inner1);
void outflow_extrapolation(Populations& f, Face face, const Populations& inner1, const Populations& inner2);
void outflow_convective(Populations& f, Face face, const Populations& previous, const Populations& inner1,
                        double alpha);

// One boundary node of an on-node face: its cell and first and second nodes inward (storage
// indices), what its face prescribes, and the history the convective outflow keeps (saved in
// checkpoints, flow/checkpoint.cpp).
struct OnNodeSite {
  std::ptrdiff_t cell, inner1, inner2;
  Face face;
  Type type;
  Vec3 velocity;
  double density;
  double convective_velocity;  // U of eq. 44; < 0: the inner node's normal speed
  Populations previous;        // convective outflow: last step's rebuilt populations
  bool has_previous;
};

// The dispatch from a site's condition to its rebuild: f (the node's populations after
// streaming) gets its unknowns from the site's prescribed values and the inner nodes.
void rebuild_site(Populations& f, OnNodeSite& site, const Populations& inner1, const Populations& inner2);

}  // namespace biofsi::boundary
