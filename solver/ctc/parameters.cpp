#include "ctc/parameters.hpp"

#include "adhesion/sites.hpp"
#include "core/checks.hpp"
#include "membrane/energy_term.hpp"
#include "membrane/icosphere.hpp"
#include "membrane/membrane.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace biofsi::ctc {

namespace {
constexpr double dpd_particle_mass = 1.0;  // dpd::Parameters::mass (eq. 82: unity), of the vertices too

void require(bool ok, std::string_view name, double value, std::string_view range) {
  require_in_range(ok, "ctc", name, value, range);
}
}  // namespace

CtcParameters small_straight_case() {
  CtcParameters p;
  p.vessel = VesselKind::straight;
  p.layout.diameter = 8.0;
  p.layout.outer_bend_radius = p.layout.middle_bend_radius = 5.0;
  p.layout.bend_angle = 0.2;
  p.layout.straight_length = 5.0;  // centreline length 2 * 5 + 2 * 0.2 * 10 = 14
  p.cell.diameter = 5.0;
  p.cell.release_height = 4.0;
  p.cell.mesh_level = 3;
  p.fluid.dt = 1e-3;
  p.adhesion = false;
  p.run.equilibration_steps = 100;
  return p;
}

double receptors_per_vertex(const CellParameters& cell, double receptor_density) {
  const membrane::TriangleMesh mesh = membrane::icosphere(cell.mesh_level, 0.5 * cell.diameter);
  return receptor_density * adhesion::vertex_areas(mesh.vertices(), mesh.triangle_matrix()).maxCoeff();
}

RestFrequencies cell_force_frequency_at_rest(const CtcParameters& p) {
  const membrane::TriangleMesh mesh = membrane::icosphere(p.cell.mesh_level, 0.5 * p.cell.diameter);
  Eigen::VectorXd rows = Eigen::VectorXd::Zero(mesh.vertex_count());
  membrane::Membrane(mesh, p.cell.membrane).add_stiffness_bound(mesh.vertices(), rows);
  const double K_s = p.bonds.spring_constant;
  const double bond = p.adhesion ? membrane::spring_block_row_bound(K_s, K_s) : 0.0;
  const auto omega = [](double row) { return std::sqrt(row / dpd_particle_mass); };
  return {omega(rows.maxCoeff()), omega(bond), omega(rows.maxCoeff() + bond)};
}

void CtcParameters::validate() const {
  layout.validate();
  cell.membrane.validate();
  require(fluid.number_density > 0, "fluid.number_density", fluid.number_density, "(0, inf)");
  require(fluid.dt > 0, "fluid.dt", fluid.dt, "(0, inf)");
  require(fluid.kBT > 0, "fluid.kBT", fluid.kBT, "(0, inf)");
  require(cell.diameter > 0 && cell.diameter < layout.diameter - 2.0, "cell.diameter", cell.diameter,
          "(0, vessel diameter - 2)");
  const double margin = 0.5 * cell.diameter + 0.5;
  require(cell.release_height >= margin && cell.release_height <= layout.diameter - margin, "cell.release_height",
          cell.release_height, "the cell inside the vessel with 0.5 to spare");
  require(cell.mesh_level >= 1 && cell.mesh_level <= 6, "cell.mesh_level", cell.mesh_level, "[1, 6]");
  if (adhesion)
    require(receptors_per_vertex(cell, bonds.receptor_density) <= 1.0, "cell.mesh_level", cell.mesh_level,
            "levels whose vertices carry at most one receptor (n_r * vertex area <= 1)");
  require(cell.substeps >= 1 && cell.substeps <= 1000, "cell.substeps", cell.substeps, "[1, 1000]");
  require(cell.max_substeps >= cell.substeps && cell.max_substeps <= 100000, "cell.max_substeps", cell.max_substeps,
          "[cell.substeps, 100000]");
  require(run.max_time > 0, "run.max_time", run.max_time, "(0, inf)");
  require(run.transit_fraction > 0, "run.transit_fraction", run.transit_fraction, "(0, inf)");
  require(run.sample_interval >= fluid.dt, "run.sample_interval", run.sample_interval, "[fluid.dt, inf)");
  require(run.snapshot_interval >= 0, "run.snapshot_interval", run.snapshot_interval, "[0, inf)");
}

}  // namespace biofsi::ctc
