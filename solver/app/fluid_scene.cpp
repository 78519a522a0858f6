// The one declaration of every key of the fluid scene (see `biofsi keys`).
// Keys whose default is 0 where 0 is not a physical value use it to mean
// "derive it" (e.g. initial.density = 0: take fluid.density); the help says
// so. Cross-key rules (pairs of periodic faces, probes inside the domain, ...)
// are checked where the scene is turned into a run (fluid_case.cpp).
#include "app/fluid_scene.hpp"

#include "app/fluid_case.hpp"
#include "lbm/model.hpp"

#include <vector>

namespace biofsi::app {
namespace {

using boundary::Type;
using io::Range;

void declare_domain(io::SceneSchema& s) {
  // The upper bound keeps every index an int; memory is checked separately.
  const Range size = Range::between(1, 1e6);
  s.integer("domain.nx", std::nullopt, "cells", "lattice nodes along x", size)
      .integer("domain.ny", std::nullopt, "cells", "lattice nodes along y", size)
      .integer("domain.nz", std::nullopt, "cells", "lattice nodes along z (walls usually at zmin/zmax)", size);
}

void declare_fluid(io::SceneSchema& s) {
  s.choice_of("fluid.collision", lbm::Collision::bgk, "collision operator: BGK (eq. 8-9) or MRT (eq. 20-24)")
      .real("fluid.tau", 1.0, "dt",
            "relaxation time, nu = (tau - 1/2)/3 (eq. 11); with power_law it only sets dt for [units]",
            Range::greater_than(0.5))
      .choice_of("fluid.viscosity", lbm::Viscosity::newtonian,
                 "viscosity model: constant, or nu = m gammadot^(n-1) (eq. 108)")
      .real("fluid.power_law_m", 1.0 / 6.0, "dx^2 dt^(n-2)", "power-law consistency index m (eq. 108)",
            Range::positive())
      .real("fluid.power_law_n", 1.0, "", "power-law index n: < 1 shear thinning, > 1 thickening", Range::positive())
      .real("fluid.tau_min", 0.501, "dt", "power-law lower bound of the local tau", Range::greater_than(0.5))
      .real("fluid.tau_max", 10.0, "dt", "power-law upper bound of the local tau", Range::greater_than(0.5))
      .flag("fluid.mrt_magic", false, "MRT: s_q from Lambda = 3/16 (wall exactly half-way) instead of 1.2")
      .real("fluid.density", 1.0, "rho_0", "reference density: force density / density is the acceleration",
            Range::positive());
}

void declare_forcing(io::SceneSchema& s) {
  s.choice_of("forcing.type", ForcingType::none,
              "body force: none, constant, or F(t) = force + amplitude sin(2 pi t / period) (eq. 102)")
      .vector3("forcing.force", std::array<double, 3>{0, 0, 0}, "force density",
               "constant part of the body force density")
      .vector3("forcing.amplitude", std::array<double, 3>{0, 0, 0}, "force density",
               "oscillating part of the body force density (forcing.type = oscillating)")
      .real("forcing.period", 1000.0, "steps", "period of the oscillating force", Range::positive());
}

void declare_boundaries(io::SceneSchema& s) {
  for (const boundary::Face face : boundary::all_faces) {
    s.choice_of(face_key(face, "type"), Type::periodic, "condition on the " + boundary::to_string(face) + " face")
        .vector3(face_key(face, "velocity"), std::array<double, 3>{0, 0, 0}, "dx/dt",
                 "wall velocity (bounce_back: moving wall, eq. 28) or inlet velocity (neem, zou_he)")
        .real(face_key(face, "density"), 0.0, "rho_0",
              "wall density (moving bounce_back) or outlet density (zou_he_pressure); 0: fluid.density",
              Range::at_least(0))
        .real(face_key(face, "convective_velocity"), -1.0, "dx/dt",
              "outflow_convective: U of eq. 44; < 0: the inner node's normal speed");
  }
}

void declare_initial_and_run(io::SceneSchema& s) {
  s.real("initial.density", 0.0, "rho_0", "initial density everywhere; 0: fluid.density", Range::at_least(0))
      .vector3("initial.velocity", std::array<double, 3>{0, 0, 0}, "dx/dt", "initial velocity everywhere")
      .integer("run.steps", 1000, "steps", "time steps to run", Range::at_least(0))
      .integer("run.check_every", 100, "steps", "interval of the instability scan", Range::at_least(1))
      .real("run.max_speed", 0.3, "dx/dt", "a speed above this (or a non-finite cell) stops the run as unstable",
            Range::positive());
}

void declare_output(io::SceneSchema& s) {
  s.integer("output.every", 100, "steps", "interval of the CSV samples (probes, wall shear)", Range::at_least(1))
      .integer("output.vtk_every", 0, "steps", "interval of the VTK fields; 0: only the final field",
               Range::at_least(0))
      .text("output.probes", "", "probe cells 'x y z; x y z; ...': rho and u each sample in probes.csv")
      .text("output.profile", "", "'x y': the z-profile of u and rho at the end, in profile.csv")
      .flag("output.wall_shear", false, "mean wall shear stress of zmin and zmax each sample, in wall_shear.csv");
}

void declare_reference(io::SceneSchema& s) {
  s.real("reference.length", 0.0, "cells", "length D of Re and Wo; 0: domain.nz", Range::at_least(0))
      .real("reference.velocity", 0.0, "dx/dt",
            "velocity u0 of Re and Ma; 0: the steady plane-channel peak of the force (eq. 115), "
            "else the largest initial/boundary speed",
            Range::at_least(0));
}

void declare_units(io::SceneSchema& s) {
  s.real("units.length_m", 0.0, "m", "[units] all four or none: a length in metres ...", Range::at_least(0))
      .real("units.length_cells", 0.0, "cells", "... and the cells it spans (dx = length_m / length_cells)",
            Range::at_least(0))
      .real("units.viscosity_m2s", 0.0, "m^2/s", "kinematic viscosity that fluid.tau stands for (fixes dt, eq. 11)",
            Range::at_least(0))
      .real("units.density_kgm3", 0.0, "kg/m^3", "density that fluid.density stands for", Range::at_least(0));
}

io::SceneSchema build_schema() {
  io::SceneSchema s;
  declare_domain(s);
  declare_fluid(s);
  declare_forcing(s);
  declare_boundaries(s);
  declare_initial_and_run(s);
  declare_output(s);
  declare_reference(s);
  declare_units(s);
  return s;
}

}  // namespace

const io::SceneSchema& fluid_scene_schema() {
  static const io::SceneSchema schema = build_schema();
  return schema;
}

std::string face_key(boundary::Face face, const std::string& leaf) {
  return "boundary." + boundary::to_string(face) + "." + leaf;
}

}  // namespace biofsi::app
