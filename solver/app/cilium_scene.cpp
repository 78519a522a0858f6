#include "app/cilium_scene.hpp"

#include <stdexcept>

namespace biofsi::app {
namespace {

using io::Range;

io::SceneSchema make_schema() {
  io::SceneSchema s;
  s.text("name", "cilium", "scene name (the results folder is named after the file)")
      .real("flow.reynolds_peak", 0.2, "", "Re_peak = u0 D / nu (eq. 100)", Range::positive())
      .real("flow.womersley", 0.6, "", "Wo = D sqrt(2 pi f / nu) (eq. 100)", Range::positive())
      .real("fluid.power_law_index", 1.0, "",
            "n of nu = m gammadot^(n-1) (eq. 108); 1 = Newtonian; with n != 1 "
            "flow.reynolds_peak is Re_PL (eq. 114), m follows from it (see solver/cilium/parameters.hpp)",
            Range::between(0.2, 3.0))
      .real("geometry.plate_distance", 24e-6, "m", "D, distance between the plates (Table 4.1)", Range::positive())
      .real("geometry.length_ratio", 0.25, "", "L* = L / D (eq. 101)", Range::between(0.01, 0.49))
      .real("geometry.spacing_x_ratio", 2.0, "", "L_d* = L_d / L, cilium spacing along the flow (eq. 101)",
            Range::positive())
      .real("geometry.spacing_y_ratio", 0.8, "", "W_d* = W_d / L, spacing across the flow (eq. 101)", Range::positive())
      .real("fluid.viscosity", 1.2e-6, "m^2/s", "kinematic viscosity nu (Table 4.1)", Range::positive())
      .real("fluid.density", 1000.0, "kg/m^3", "fluid density (Table 4.1)", Range::positive())
      .choice_of("fluid.collision", cilium::Resolution{}.collision, "collision operator")
      .flag("fluid.mrt_magic", true, "MRT with Lambda = 3/16: the half-way wall exact at any tau")
      .real("fluid.tau", cilium::Resolution{}.tau, "dt", "relaxation time; sets dt through eq. 11",
            Range::greater_than(0.5))
      .real("cilium.diameter", 0.2e-6, "m", "cilium diameter d; h = max(d/2, dx) (eq. 74)", Range::positive())
      .real("cilium.density", 1110.0, "kg/m^3", "cilium density rho_c (Table 4.1)", Range::positive())
      .choice_of("cilium.linear_density", cilium::PhysicalParameters{}.linear_density,
                 "rho_d of eq. 50: (rho_c - rho) pi d^2/4, Table 4.1's 8.72e-12 kg/m, or rho_c pi d^2/4 "
                 "(INTERPRETATIONS.md: Cilium: linear density)")
      .real("cilium.bending", 1.5e-23, "N m^2", "bending rigidity K_b (Table 4.1)", Range::positive())
      .real("cilium.stretching", 1e-7, "N", "stretching coefficient K_s (eq. 51; not in the thesis)", Range::positive())
      .real("cilium.spring_k", 4.6e-12, "N/rad", "basal spring k (Resnick; unit per cilium.spring_units)",
            Range::at_least(0))
      .real("cilium.spring_alpha", -1e-10, "N/rad^2", "basal spring alpha (Resnick)")
      .choice_of("cilium.spring_units", cilium::PhysicalParameters{}.spring_units,
                 "M = L (k theta + alpha theta|theta|), or M = k theta + ... with k in N m/rad "
                 "(INTERPRETATIONS.md: Cilium: basal spring units)")
      .choice_of("cilium.spring_quadratic", cilium::PhysicalParameters{}.spring_quadratic,
                 "the alpha term: as printed (softening for alpha < 0), |alpha| (stiffening), or none")
      .integer("resolution.cells_per_length", cilium::Resolution{}.cells_per_length, "cells",
               "N = L / dx; ds = dx; W_d and H_d must be whole cells", Range::between(4, 400))
      .integer("run.min_periods", 2, "periods", "cycles before the periodic test may stop the run", Range::at_least(1))
      .integer("run.max_periods", 8, "periods", "cap on the number of cycles", Range::at_least(1))
      .real("run.periodic_tolerance", 0.01, "", "cycle-to-cycle change of the tip trajectory / its amplitude",
            Range::positive())
      .integer("run.samples_per_period", 100, "", "samples per cycle (even)", Range::between(8, 100000))
      .integer("run.profiles_per_period", 10, "", "cilium snapshots in the recorded cycle", Range::between(1, 100000))
      .integer("run.fields_per_period", 4, "",
               "VTK flow fields (velocity, vorticity, Q) in the recorded cycle; divides samples_per_period",
               Range::between(0, 100000))
      .flag("run.reference", true, "also run the channel without the cilium (WSS/OSI reference)");
  return s;
}

}  // namespace

const io::SceneSchema& cilium_scene_schema() {
  static const io::SceneSchema schema = make_schema();
  return schema;
}

CiliumCase build_cilium_case(const io::Scene& s) {
  CiliumCase c;
  auto& p = c.physical;
  p.reynolds_peak = s.real("flow.reynolds_peak");
  p.womersley = s.real("flow.womersley");
  p.plate_distance = s.real("geometry.plate_distance");
  p.cilium_length = s.real("geometry.length_ratio") * p.plate_distance;
  p.spacing_x = s.real("geometry.spacing_x_ratio") * p.cilium_length;
  p.spacing_y = s.real("geometry.spacing_y_ratio") * p.cilium_length;
  p.viscosity = s.real("fluid.viscosity");
  p.power_law_index = s.real("fluid.power_law_index");
  p.fluid_density = s.real("fluid.density");
  p.cilium_diameter = s.real("cilium.diameter");
  p.cilium_density = s.real("cilium.density");
  p.linear_density = s.choice_of<cilium::LinearDensity>("cilium.linear_density");
  p.bending = s.real("cilium.bending");
  p.stretching = s.real("cilium.stretching");
  p.spring_k = s.real("cilium.spring_k");
  p.spring_alpha = s.real("cilium.spring_alpha");
  p.spring_units = s.choice_of<structure::SpringUnits>("cilium.spring_units");
  p.spring_quadratic = s.choice_of<cilium::SpringQuadratic>("cilium.spring_quadratic");
  auto& r = c.resolution;
  r.cells_per_length = int(s.integer("resolution.cells_per_length"));
  r.tau = s.real("fluid.tau");
  r.collision = s.choice_of<lbm::Collision>("fluid.collision");
  r.mrt_magic = s.flag("fluid.mrt_magic");
  auto& k = c.control;
  k.min_periods = int(s.integer("run.min_periods"));
  k.max_periods = int(s.integer("run.max_periods"));
  k.periodic_tolerance = s.real("run.periodic_tolerance");
  k.samples_per_period = int(s.integer("run.samples_per_period"));
  k.profiles_per_period = int(s.integer("run.profiles_per_period"));
  k.fields_per_period = int(s.integer("run.fields_per_period"));
  k.reference = s.flag("run.reference");
  // The set-up checks (whole cells, rho_d > 0, ...) name the parameter; say the file too.
  try {
    k.validate();
    (void)cilium::lattice_setup(p, r);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const bool box = what.rfind("cilium box", 0) == 0;  // a resolution that does not tile the box
    throw io::SceneError(
        "scene " + s.file().string() + ": " +
        (box ? "resolution.cells_per_length = " + s.value_text("resolution.cells_per_length") + ": " : std::string()) +
        what);
  }
  return c;
}

}  // namespace biofsi::app
