#pragma once
// The six faces of the box and the condition on each (thesis 2.1.2).
// Link conditions act on the ghost layer half a cell outside the boundary
// nodes (the wall sits half-way, Fig. 2.3): periodic (eq. 25-26), half-way
// bounce-back (eq. 27), moving-wall bounce-back (eq. 28), symmetry (eq. 30).
// On-node conditions rebuild the unknown populations of the boundary nodes
// themselves: non-equilibrium extrapolation (eq. 29), Zou-He velocity and
// pressure (eq. 31-38, 3D form of Hecht & Harting 2010), and the outflows
// Neumann (eq. 40), convective (eq. 44) and extrapolation (eq. 45).
#include <array>
#include <string>
#include <string_view>

#include "core/enum_names.hpp"

namespace biofsi::boundary {

enum class Face { xmin, xmax, ymin, ymax, zmin, zmax };
inline constexpr std::array<Face, 6> all_faces = {Face::xmin, Face::xmax, Face::ymin,
                                                  Face::ymax, Face::zmin, Face::zmax};
inline int axis_of(Face f) { return int(f) / 2; }
inline bool is_max(Face f) { return int(f) % 2 == 1; }
constexpr std::array<core::Named<Face>, 6> enum_table(Face) {
  return {{{Face::xmin, "xmin"},
           {Face::xmax, "xmax"},
           {Face::ymin, "ymin"},
           {Face::ymax, "ymax"},
           {Face::zmin, "zmin"},
           {Face::zmax, "zmax"}}};
}

enum class Type {
  periodic,
  bounce_back,    // half-way; with wall_velocity != 0 the moving wall of eq. 28
  symmetry,       // free slip, specular reflection
  neem_velocity,  // Guo's non-equilibrium extrapolation, prescribed velocity
  zou_he_velocity,
  zou_he_pressure,
  outflow_neumann,
  outflow_convective,
  outflow_extrapolation,
};

// A condition's row: its scene name, whether the copy lists handle it (link) or an on-node
// rebuild does (boundary/on_node.cpp rebuild_site), and which face keys it reads (a face
// key the condition does not read is an error in the scene, app/case_checks.cpp).
struct TypeRow {
  Type value;
  std::string_view name;
  bool link;
  bool reads_velocity;  // boundary.<face>.velocity: moving wall, velocity inlets
  bool reads_density;   // boundary.<face>.density: moving wall (rho_w), pressure outlet
};
constexpr std::array<TypeRow, 9> enum_table(Type) {
  return {{{Type::periodic, "periodic", true, false, false},
           {Type::bounce_back, "bounce_back", true, true, true},
           {Type::symmetry, "symmetry", true, false, false},
           {Type::neem_velocity, "neem_velocity", false, true, false},
           {Type::zou_he_velocity, "zou_he_velocity", false, true, false},
           {Type::zou_he_pressure, "zou_he_pressure", false, false, true},
           {Type::outflow_neumann, "outflow_neumann", false, false, false},
           {Type::outflow_convective, "outflow_convective", false, false, false},
           {Type::outflow_extrapolation, "outflow_extrapolation", false, false, false}}};
}
using core::to_string;

inline bool is_link_type(Type t) { return core::row_of(t).link; }
inline bool reads_velocity(Type t) { return core::row_of(t).reads_velocity; }
inline bool reads_density(Type t) { return core::row_of(t).reads_density; }

struct FaceCondition {
  Type type = Type::periodic;
  std::array<double, 3> velocity{0, 0, 0};  // wall / inlet velocity (lattice units)
  double density = 1.0;                     // wall density rho_w (eq. 28) or outlet density
  double convective_velocity = -1;          // U of eq. 44; < 0: mean normal velocity upstream
};

using FaceConditions = std::array<FaceCondition, 6>;

// Periodic faces must come in pairs; throws std::invalid_argument naming the face.
void check_consistent(const FaceConditions& faces);

}  // namespace biofsi::boundary
