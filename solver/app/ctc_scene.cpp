#include "app/ctc_scene.hpp"

#include <cmath>
#include <stdexcept>

#include "core/format.hpp"

namespace biofsi::app {
namespace {

using io::Range;

io::SceneSchema make_schema() {
  io::SceneSchema s;
  s.text("name", "ctc", "scene name (the results folder is named after the file)")
      .choice_of(
          "vessel.kind", ctc::CtcParameters{}.vessel,
          "the curved vessel of Fig. 6.1 (our centreline, solver/geometry/vessel.hpp) or the straight control of "
          "equal centreline length")
      .real("vessel.diameter", 14.0, "um", "D (Table 6.1)", Range::positive())
      .real("vessel.outer_bend_radius", 28.0, "um", "R1, first and third bend (Table 6.1)", Range::positive())
      .real("vessel.middle_bend_radius", 42.0, "um", "R2, second bend (Table 6.1)", Range::positive())
      .real("vessel.bend_angle", 90.0, "deg", "turning of the first and third bend (our choice)", Range::between(1, 90))
      .real("vessel.straight_length", 30.0, "um", "L_s, straight before and after the bends (our choice)",
            Range::at_least(0))
      .real("flow.force_density", 30.0, "", "f, body force per unit volume along the centreline (Table 6.1)",
            Range::at_least(0))
      .real("fluid.number_density", 3.0, "", "DPD number density n", Range::positive())
      .real("fluid.repulsion", 25.0, "", "a_ij of eq. 78 (all fluid pairs)", Range::at_least(0))
      .real("fluid.friction", 4.5, "",
            "gamma of eq. 79 (all fluid pairs); eta = 1.43 with n = 3 "
            "(INTERPRETATIONS.md: DPD: number density and viscosity)",
            Range::positive())
      .real("fluid.kBT", 1.0, "", "k_B T (Table 6.1)", Range::positive())
      .real("fluid.dt", 2.5e-4, "", "time step (Table 6.1)", Range::between(1e-6, 0.01))
      .real("cell.diameter", 9.0, "um", "d_c (Table 6.1)", Range::positive())
      .real("cell.release_height", 7.0, "um", "H0 above O, the lower wall at the inlet (Table 6.1)", Range::positive())
      .real("cell.release_y", 0.0, "um", "release position along y (0: the middle of the joined straights)")
      .integer("cell.mesh_level", 4, "", "icosphere subdivision (level 4: 2562 vertices; n_r needs >= 4 at d_c = 9)",
               Range::between(1, 6))
      .integer("cell.substeps", 20, "",
               "membrane and bond forces sub-cycled at least this many times per DPD step "
               "(r-RESPA; more while a spring nears l_max or bonds hold, see solver/ctc/parameters.hpp)",
               Range::between(1, 1000))
      .integer("cell.max_substeps", 2560, "",
               "the most sub-steps one DPD step may take (a step that fails with them stops "
               "the run)",
               Range::between(1, 100000))
      .real("cell.bending", 841.12, "", "K_b of eq. 86 (Table 6.1)", Range::at_least(0))
      .real("cell.shear_modulus", 14720.0, "",
            "mu0 of the WLC-POW network (not in Table 6.1: 10x Fedosov 2010's red cell, "
            "see solver/ctc/parameters.hpp)",
            Range::positive())
      .real("cell.global_area", 7.83e5, "", "K_area^tot of eq. 87 (Table 6.1)", Range::at_least(0))
      .real("cell.local_area", 1.21e3, "", "K_area of eq. 87 (Table 6.1)", Range::at_least(0))
      .real("cell.volume", 7.83e5, "", "K_volume of eq. 88 (Table 6.1)", Range::at_least(0))
      .real("cell.membrane_repulsion", 25.0, "", "a between membrane vertices and fluid particles", Range::at_least(0))
      .real("cell.membrane_wall_repulsion", 200.0, "",
            "a_w between membrane vertices and wall particles (the cell-wall contact "
            "model; reproductions/chapter6/contact)",
            Range::at_least(0))
      .real("cell.membrane_friction", 4.5, "", "gamma between membrane vertices and fluid", Range::at_least(0))
      .real("cell.membrane_wall_friction", 0.0, "",
            "gamma between membrane vertices and wall particles (0: frictionless contact)", Range::at_least(0))
      .flag("adhesion.enabled", true, "receptor-ligand bonds (section 2.8)")
      .real("adhesion.k_on0", 1960.0, "", "unstressed on rate (Table 6.1)", Range::at_least(0))
      .real("adhesion.k_off0", 3.92, "", "unstressed off rate (Table 6.1)", Range::at_least(0))
      .real("adhesion.sigma_on", 116.82, "", "effective on strength (Table 6.1)", Range::at_least(0))
      .real("adhesion.sigma_off", 11.68, "", "effective off strength (Table 6.1)", Range::at_least(0))
      .real("adhesion.d_on", 0.1, "um", "association distance (Table 6.1)", Range::positive())
      .real("adhesion.d_off", 0.1, "um", "dissociation distance (Table 6.1)", Range::positive())
      .real("adhesion.spring_constant", 4.67e5, "", "K_s of eq. 93 (Table 6.1)", Range::at_least(0))
      .real("adhesion.rest_length", 0.025, "um", "l_b^0 (Table 6.1)", Range::at_least(0))
      .real("adhesion.receptor_density", 4.63, "1/um^2", "n_r (Table 6.1)", Range::positive())
      .real("adhesion.ligand_density", 1.73, "1/um^2", "n_l (Table 6.1)", Range::positive())
      .real("run.max_time", 20.0, "", "stop here if the transit is not finished", Range::positive())
      .real("run.transit_fraction", 1.0, "", "transit length / one period of the vessel", Range::positive())
      .real("run.sample_interval", 0.01, "", "series.csv row interval", Range::positive())
      .real("run.snapshot_interval", 0.5, "", "membrane VTK interval (0: none)", Range::at_least(0))
      .integer("run.seed", 1, "", "seed of the DPD noise, the receptor/ligand placement and the bonds",
               Range::at_least(0))
      .integer("run.equilibration_steps", 500, "", "steps of the periodic fluid snapshot that fills the vessel",
               Range::at_least(0))
      .integer("run.checkpoint_every", ctc::RunControl{}.checkpoint_every, "steps",
               "checkpoint/ctc_state.bin every this many steps, for `biofsi ctc --resume` (0: only when "
               "SIGINT/SIGTERM stops the run)",
               Range::at_least(0));
  return s;
}

// validate()'s messages read "ctc: <key> = <value> is outside ..." with the scene's key names;
// a message naming no scene key (a layout or membrane field) is reported against "name".
std::string scene_key_named_in(const std::string& message) {
  const std::string prefix = "ctc: ";
  const auto end = message.find(" = ");
  if (message.rfind(prefix, 0) != 0 || end == std::string::npos) return "name";
  const std::string key = message.substr(prefix.size(), end - prefix.size());
  return ctc_scene_schema().find(key) ? key : "name";
}

// A bend whose radius is not above the vessel's radius would fold the tube onto itself; the
// layout's own check (geometry::VesselLayout::validate) names no scene key, so it is made
// here, against both keys: a huge vessel.diameter is then named beside the radius it beats.
void check_bend_radii(const io::Scene& s) {
  const double radius = 0.5 * s.real("vessel.diameter");
  for (const char* key : {"vessel.outer_bend_radius", "vessel.middle_bend_radius"})
    if (!(s.real(key) > radius))
      s.fail(key, "is not above the vessel's radius, vessel.diameter / 2 = " + core::short_number(radius) +
                      " (allowed: (vessel.diameter / 2, inf)): raise it or lower vessel.diameter");
}

}  // namespace

const io::SceneSchema& ctc_scene_schema() {
  static const io::SceneSchema schema = make_schema();
  return schema;
}

ctc::CtcParameters build_ctc_case(const io::Scene& s) {
  ctc::CtcParameters p;
  p.vessel = s.choice_of<ctc::VesselKind>("vessel.kind");
  p.layout.diameter = s.real("vessel.diameter");
  p.layout.outer_bend_radius = s.real("vessel.outer_bend_radius");
  p.layout.middle_bend_radius = s.real("vessel.middle_bend_radius");
  p.layout.bend_angle = s.real("vessel.bend_angle") * M_PI / 180.0;
  p.layout.straight_length = s.real("vessel.straight_length");
  p.fluid.force_density = s.real("flow.force_density");
  p.fluid.number_density = s.real("fluid.number_density");
  p.fluid.repulsion = s.real("fluid.repulsion");
  p.fluid.friction = s.real("fluid.friction");
  p.fluid.kBT = s.real("fluid.kBT");
  p.fluid.dt = s.real("fluid.dt");
  p.cell.diameter = s.real("cell.diameter");
  p.cell.release_height = s.real("cell.release_height");
  p.cell.release_y = s.real("cell.release_y");
  p.cell.mesh_level = static_cast<int>(s.integer("cell.mesh_level"));
  p.cell.substeps = static_cast<int>(s.integer("cell.substeps"));
  p.cell.max_substeps = static_cast<int>(s.integer("cell.max_substeps"));
  p.cell.membrane.bending_stiffness = s.real("cell.bending");
  p.cell.membrane.wlc.shear_modulus = s.real("cell.shear_modulus");
  p.cell.membrane.wlc.kBT = p.fluid.kBT;
  p.cell.membrane.global_area_modulus = s.real("cell.global_area");
  p.cell.membrane.local_area_modulus = s.real("cell.local_area");
  p.cell.membrane.volume_modulus = s.real("cell.volume");
  p.cell.membrane_repulsion = s.real("cell.membrane_repulsion");
  p.cell.membrane_wall_repulsion = s.real("cell.membrane_wall_repulsion");
  p.cell.membrane_friction = s.real("cell.membrane_friction");
  p.cell.membrane_wall_friction = s.real("cell.membrane_wall_friction");
  p.adhesion = s.flag("adhesion.enabled");
  auto& b = p.bonds;
  b.k_on0 = s.real("adhesion.k_on0");
  b.k_off0 = s.real("adhesion.k_off0");
  b.sigma_on = s.real("adhesion.sigma_on");
  b.sigma_off = s.real("adhesion.sigma_off");
  b.d_on = s.real("adhesion.d_on");
  b.d_off = s.real("adhesion.d_off");
  b.spring_constant = s.real("adhesion.spring_constant");
  b.rest_length = s.real("adhesion.rest_length");
  b.receptor_density = s.real("adhesion.receptor_density");
  b.ligand_density = s.real("adhesion.ligand_density");
  b.kBT = p.fluid.kBT;
  b.dt = p.fluid.dt;
  p.run.max_time = s.real("run.max_time");
  p.run.transit_fraction = s.real("run.transit_fraction");
  p.run.sample_interval = s.real("run.sample_interval");
  p.run.snapshot_interval = s.real("run.snapshot_interval");
  p.run.seed = static_cast<std::uint64_t>(s.integer("run.seed"));
  p.run.equilibration_steps = s.integer("run.equilibration_steps");
  p.run.checkpoint_every = s.integer("run.checkpoint_every");
  check_bend_radii(s);
  // The other cross-key ranges are validate()'s; a mesh too coarse for the receptors gets its reason.
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    const std::string key = scene_key_named_in(e.what());
    if (key == "cell.mesh_level" && p.adhesion)
      s.fail(key, "is too coarse for adhesion.receptor_density: a vertex would carry " +
                      std::to_string(ctc::receptors_per_vertex(p.cell, p.bonds.receptor_density)) +
                      " receptors (at most 1; raise the level)");
    s.fail(key, e.what());
  }
  return p;
}

}  // namespace biofsi::app
