#pragma once
// One chapter-6 case: a spherical CTC released in the curved (or straight control) vessel,
// driven from rest by a body force density along the centreline, with receptor-ligand
// adhesion (thesis section 6.1, Table 6.1; all values in DPD units, C_l = 1 um, C_e = kBT).
//
// Choices where the thesis is silent (each a scene key, written into the run's scene.ini); each
// item names its reproductions/INTERPRETATIONS.md entry, which gives the reasons in full:
//  * start and end of the transit (6.1-6.2: the CTC "accelerates" at the start and travels "to
//    reach the vessel outlet"): fluid and cell start at rest, so the acceleration is the flow
//    spinning up, over R^2/(5.78 nu) ~ 18, longer than a transit (`biofsi ctc-describe` prints
//    it); the cell is released on the axis (cell.release_height = 7 = D/2 above O) at
//    cell.release_y = 0, the middle of the 2 L_s = 60 long straight joining two periods; the
//    transit ends when the centre has moved run.transit_fraction = 1 period (200 along y in the
//    curved vessel, L_c = 279.9 in the straight one: the same centreline length). Entry "CTC:
//    start from rest, release and end of the transit";
//  * the membrane vertices are DPD particles of their own type: with plasma and cytoplasm they
//    interact like fluid (cell.membrane_repulsion = 25, cell.membrane_friction = 4.5: the no-slip
//    coupling), with each other only through the membrane energy (a = gamma = 0), and plasma and
//    cytoplasm bounce back off the membrane, found by continuous collision of each particle's path
//    with the moving triangles (MembraneSweep), which cannot miss a crossing. Measured by the leak
//    count of every run: 0 for the cell at rest (validate_ctc_cell, tests/ctc/test_system.cpp) and
//    for the hardest archived wall impact rebuilt (tests/ctc/test_impact.cpp). Entry "CTC: membrane
//    particles and the plasma/cytoplasm separation";
//  * cell-wall contact: vertex-wall pairs repel with cell.membrane_wall_repulsion a_w = 200
//    (eight times the fluid's a) and have no dissipative force (cell.membrane_wall_friction = 0:
//    with the fluid's gamma the wall holds the contact vertices of the sliding cell and tears the
//    membrane); vertices that reach the wall reflect specularly (only the normal velocity
//    reverses). a_w decides whether bonds form at all: over the first wall contact of the curved
//    f = 30 case (`make reproduce-chapter6-contact`, reproductions/chapter6/contact/REPORT.md;
//    seed 1, t <= 4.2) a_w = 25 and 100 flatten the membrane onto the wall (gap 0) and bind 29-34
//    receptors at once, 4-5 times the thesis's maximum of 7; 200 binds 2; 300 and 400 none (the
//    gap stays >= 0.178). 200 is a calibration on that one event to the thesis's "few bonds,
//    brief contacts"; the rest of the transit, the other cases and the straight vessel are
//    predictions. Entry "CTC: cell-wall contact";
//  * the membrane's shear modulus (Table 6.1 has none): cell.shear_modulus mu0 = 14720 (63 uN/m,
//    ten times Fedosov 2010's red cell), as a CTC is stiffer than a red cell and the red cell's
//    value tears at the first wall contact; tests/membrane/test_shear_modulus.cpp checks that the
//    network has the mu0 asked for. Entry "CTC: membrane shear modulus";
//  * receptors on mesh vertices, ligands uniformly over one period of the wall: cell.mesh_level
//    = 4 (2562 vertices) gives n_r A_vertex = 0.46 <= 1, and a mesh that would put more than one
//    receptor on a vertex is refused (CtcParameters::validate; ctc_coarse_mesh in
//    tests/app/bad_scenes.sh). Entry "CTC: receptor and ligand placement".
#include <cstdint>
#include <string>

#include "adhesion/parameters.hpp"
#include "core/enum_names.hpp"
#include "geometry/vessel.hpp"
#include "membrane/parameters.hpp"

namespace biofsi::ctc {

enum class VesselKind { curved, straight };

struct FluidParameters {
  double number_density = 3.0;  // n: pins eta = 1.43 with gamma = 4.5, s = 1/2 (INTERPRETATIONS.md:
                                // DPD: number density and viscosity)
  double repulsion = 25.0;      // a_ij (eq. 78)
  double friction = 4.5;        // gamma (eq. 79)
  double kBT = 1.0;
  double dt = 2.5e-4;           // Table 6.1
  double force_density = 30.0;  // f (Table 6.1), per unit volume: f / n per particle
};

struct CellParameters {
  double diameter = 9.0;        // d_c (Table 6.1)
  double release_height = 7.0;  // H0 (Table 6.1), above the lower wall at O
  double release_y = 0.0;
  int mesh_level = 4;  // icosphere subdivision
  // Membrane and bond forces sub-cycled per DPD step (r-RESPA), adaptively: at least
  // `substeps`, and as many as omega_max dt / substep_phase where omega_max bounds the
  // stiffest vertex's frequency (springs, bending and bonds, dpd::Simulation::AdaptiveSubsteps),
  // at most `max_substeps`. A bond (K_s = 4.67e5, sqrt(K_s) dt = 0.68 at dt = 1e-3) is far
  // stiffer than the fluid's forces, and a WLC spring's stiffness grows as
  // 1/(1 - l/l_max)^3. Measured (curved, f = 30, seed 1, first bonded wall contact at
  // t = 3.1-3.4) with fixed counts: 40 sub-steps at dt = 1e-3 and 10 at dt = 2.5e-4 (the
  // same h = 2.5e-5) both drove a spring past l_max at t = 3.22 with 15-22 bonds, so did
  // mu0 three times larger (t = 3.245); 160 (h = 6.25e-6) came through with up to 39 bonds.
  // Adaptive sub-steps pay for that only during such contacts. The bending term joined the
  // bound when the curved f = 45 seed-2 run went unstable at its bonded bend-3 impact
  // (t = 10.156): the membrane crumpled against the wall, its flattened triangle pairs 30-1000
  // times stiffer than the springs (power-iteration eigenvalue up to 2.9e9 against the
  // springs' 1e6), while 21-22 sub-steps, chosen from the springs alone, are stable only to 1.9e9.
  int substeps = 20;
  int max_substeps = 2560;
  double substep_phase = 0.1;              // omega_max h per sub-step (velocity Verlet: stable below 2)
  double membrane_repulsion = 25.0;        // a between membrane vertices and fluid
  double membrane_wall_repulsion = 200.0;  // a_w between membrane vertices and wall particles (above)
  double membrane_friction = 4.5;          // gamma between membrane vertices and fluid
  double membrane_wall_friction = 0.0;     // gamma between membrane vertices and wall particles
  // Table 6.1's membrane with mu0 = 14720 (see above).
  membrane::MembraneParameters membrane = [] {
    membrane::MembraneParameters m;
    m.wlc.shear_modulus = 14720.0;
    return m;
  }();
};

struct RunControl {
  double max_time = 20.0;          // stop here if the cell has not finished its transit
  double transit_fraction = 1.0;   // transit length as a fraction of one period
  double sample_interval = 0.01;   // series.csv row every this much time
  double snapshot_interval = 0.5;  // membrane VTK every this much time (0: none)
  std::uint64_t seed = 1;          // DPD random numbers, receptor and ligand placement, bonds
  long equilibration_steps = 500;  // of the periodic snapshot that fills the vessel
  // A checkpoint (ctc/transit_checkpoint.hpp) every this many steps (0: only when a signal stops
  // the run): 500 steps of the quick chapter-6 runs (0.25-0.8 s each) are 2-7 minutes lost at most.
  long checkpoint_every = 500;
};

struct CtcParameters {
  VesselKind vessel = VesselKind::curved;
  geometry::VesselLayout layout;
  FluidParameters fluid;
  CellParameters cell;
  bool adhesion = true;
  adhesion::AdhesionParameters bonds;  // bonds.dt and bonds.seed follow fluid.dt and run.seed
  RunControl run;
  // Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

// A small straight vessel (D = 8, centreline 14) with a d_c = 5 cell on a level-3 mesh, no
// adhesion, dt = 1e-3: a few thousand particles, for unit tests and quick validations.
CtcParameters small_straight_case();

// The most receptors one vertex of the reference mesh would carry, n_r * max vertex area:
// receptor placement (adhesion::receptor_sites) needs it <= 1, i.e. a fine enough mesh.
double receptors_per_vertex(const CellParameters& cell, double receptor_density);

// An upper bound of the highest angular frequency of the sub-cycled membrane and bond forces
// on the cell at rest (the reference sphere, one bond on its stiffest vertex when adhesion is
// on), as CtcSystem bounds it during the run: a sub-step h is stable only for omega h < 2.
struct RestFrequencies {
  double membrane = 0;  // the springs, bending and constraints of the reference sphere
  double bond = 0;      // one bond spring alone (0 without adhesion)
  double total = 0;     // both on the stiffest vertex
};
RestFrequencies cell_force_frequency_at_rest(const CtcParameters& p);

constexpr std::array<core::Named<VesselKind>, 2> enum_table(VesselKind) {
  return {{{VesselKind::curved, "curved"}, {VesselKind::straight, "straight"}}};
}
using core::to_string;

}  // namespace biofsi::ctc
