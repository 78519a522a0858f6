#include "ctc/system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "adhesion/sites.hpp"
#include "core/stop_on_signal.hpp"
#include "ctc/dpd_coupling.hpp"
#include "dpd/initial_state.hpp"
#include "membrane/geometry.hpp"
#include "membrane/icosphere.hpp"

namespace biofsi::ctc {

namespace {

constexpr double wall_layer = 1.0;  // frozen wall particles in 0 <= phi < r_c
constexpr double box_margin = 0.5;  // beyond the wall layer, so no particle sits on a box face

// Independent streams from the one run seed (receptor and ligand placement, bonds, fluid).
std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

dpd::Parameters fluid_parameters(const CtcParameters& p) {
  dpd::Parameters f;
  f.kBT = p.fluid.kBT;
  f.dt = p.fluid.dt;
  f.seed = derived_seed(p.run.seed, 0);
  f.pairs = dpd::InteractionTable(type_count, p.fluid.repulsion, p.fluid.friction);
  for (int t : {plasma, cytoplasm}) f.pairs.set(vertex, t, p.cell.membrane_repulsion, p.cell.membrane_friction);
  f.pairs.set(vertex, wall, p.cell.membrane_wall_repulsion, p.cell.membrane_wall_friction);
  f.pairs.set(vertex, vertex, 0.0, 0.0);  // the membrane holds together by its own energy
  return f;
}

// The vessel shifted so that its tube, wall layer and a margin lie in the box's [0, L).
geometry::VesselLayout shifted_layout(const CtcParameters& p, Vec3& origin) {
  geometry::VesselLayout layout = p.layout;
  const double pad = wall_layer + box_margin;
  origin = Vec3(0.5 * layout.diameter + pad, 0.0, pad);  // O: the lower wall at the inlet start
  layout.inlet_start = origin + Vec3(0.0, 0.0, 0.5 * layout.diameter);
  return layout;
}

// Ligands at density n_l over one period of the wall, in box coordinates wrapped along y.
Eigen::Matrix3Xd wall_ligands(const geometry::Vessel& vessel, const dpd::Box& box, double density, std::uint64_t seed) {
  adhesion::SurfacePatch patch{[&vessel](double s, double phi) { return vessel.wall_point(s, phi); }, 0.0,
                               vessel.centreline_length(), 0.0, 2.0 * M_PI};
  Eigen::Matrix3Xd ligands = adhesion::ligands_on_patch(patch, density, seed);
  for (Eigen::Index k = 0; k < ligands.cols(); ++k) ligands.col(k) = box.wrap(ligands.col(k));
  return ligands;
}

}  // namespace

CtcSystem::CtcSystem(const CtcParameters& parameters)
    : p_(parameters), surface_(membrane::icosphere(parameters.cell.mesh_level, 0.5 * parameters.cell.diameter), 1.0),
      sweep_(membrane::icosphere(parameters.cell.mesh_level, 0.5 * parameters.cell.diameter)) {
  p_.validate();
  const geometry::VesselLayout layout = shifted_layout(p_, origin_);
  wall_ = std::make_shared<VesselWall>(p_.vessel == VesselKind::curved ? geometry::curved_vessel(layout)
                                                                       : geometry::straight_vessel(layout));
  const Eigen::AlignedBox3d bounds = vessel().bounding_box();
  const double pad = wall_layer + box_margin;
  const Vec3 extent(bounds.max().x() + pad, period(), bounds.max().z() + pad);
  const dpd::Box box(extent, {false, true, false});

  // Fluid: an equilibrated periodic snapshot tiled over the box (its y side divides the period).
  const dpd::Parameters fluid = fluid_parameters(p_);
  dpd::Parameters snapshot_fluid = fluid;
  snapshot_fluid.pairs = dpd::InteractionTable(1, p_.fluid.repulsion, p_.fluid.friction);
  snapshot_fluid.dt = 0.01;  // equilibration only: the fluid's own step needs no driven-flow limit
  const double tile_y = period() / std::max(1.0, std::round(period() / 8.0));
  const Vec3 tile(8.0, tile_y, 8.0);
  const dpd::Particles snapshot =
      dpd::equilibrated_fluid(tile, p_.fluid.number_density, snapshot_fluid, p_.run.equilibration_steps);
  core::stop_point("the ctc setup (after the fluid equilibration)");  // the longest parts of setup
  dpd::Particles particles = dpd::fill_with_walls(snapshot, tile, box, *wall_, wall_layer, plasma, wall);
  core::stop_point("the ctc setup (after filling the vessel)");
  // At rest = no mean flow: the snapshot's thermal velocities (zero total momentum) stay.

  // The cell: a sphere of the membrane's reference shape; fluid inside becomes cytoplasm.
  release_centre_ = Vec3(0.0, p_.cell.release_y, p_.cell.release_height);
  const Vec3 centre = box.wrap(release_centre_ + origin_);
  const membrane::TriangleMesh mesh = membrane::icosphere(p_.cell.mesh_level, 0.5 * p_.cell.diameter, centre);
  surface_.update(mesh.vertices(), Eigen::Matrix3Xd::Zero(3, mesh.vertex_count()));
  // Inside the triangulated membrane (not the sphere it approximates), as the bounce-back sees it.
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.type[i] == plasma && surface_.inside(centre + box.minimum_image(particles.position(i) - centre)))
      particles.type[i] = cytoplasm;
  vertex_ids_ = add_vertex_particles(particles, mesh.vertices(), vertex);
  membrane_ = std::make_unique<membrane::Membrane>(mesh, p_.cell.membrane);
  anchor_ = mesh.vertices().col(0);

  if (p_.adhesion) {
    adhesion::AdhesionParameters bonds = p_.bonds;
    bonds.dt = p_.fluid.dt;
    bonds.seed = derived_seed(p_.run.seed, 1);
    receptors_ = adhesion::receptor_sites(mesh.vertices(), mesh.triangle_matrix(), bonds.receptor_density,
                                          derived_seed(p_.run.seed, 2));
    const Eigen::Matrix3Xd ligands = wall_ligands(vessel(), box, bonds.ligand_density, derived_seed(p_.run.seed, 3));
    bonds_ = std::make_unique<adhesion::AdhesionModel>(bonds, static_cast<int>(receptors_.size()), ligands,
                                                       Vec3(0.0, period(), 0.0));
  }

  sim_ = std::make_unique<dpd::Simulation>(box, fluid, std::move(particles));
  sim_->set_reflecting_boundary(wall_);
  sim_->set_specular_types({vertex});
  const double per_particle = p_.fluid.force_density / p_.fluid.number_density;
  std::shared_ptr<const VesselWall> wall = wall_;
  sim_->set_body_force_field(
      [wall, per_particle](const Vec3& x) { return Vec3(per_particle * wall->vessel().flow_direction(x)); });
  sim_->set_fast_forces(
      vertex_ids_, {p_.cell.substeps, p_.cell.max_substeps, p_.cell.substep_phase},
      [this](const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& f) { cell_forces(x, f); },
      [this](const Eigen::Matrix3Xd& x) { return cell_force_frequency(x); });
  sim_->set_moving_boundary(
      [this](const dpd::Particles& p, std::vector<dpd::Simulation::Bounce>& out) { bounce_off_membrane(p, out); });
}

Eigen::Matrix3Xd CtcSystem::vertex_columns(const dpd::Particles& p, const std::vector<std::uint32_t>& index,
                                           Vec3 (dpd::Particles::*field)(std::size_t) const) const {
  Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(vertex_ids_.size()));
  for (std::size_t k = 0; k < vertex_ids_.size(); ++k)
    x.col(static_cast<Eigen::Index>(k)) = (p.*field)(index[vertex_ids_[k]]);
  return x;
}

Eigen::Matrix3Xd CtcSystem::unwrapped_vertices(const dpd::Particles& p, const std::vector<std::uint32_t>& index) const {
  return unwrapped(vertex_columns(p, index, &dpd::Particles::position));
}

Eigen::Matrix3Xd CtcSystem::unwrapped(const Eigen::Matrix3Xd& wrapped) const {
  const dpd::Box& box = sim_->box();
  const Vec3 first = wrapped.col(0);
  const Vec3 anchor = anchor_ + box.minimum_image(first - anchor_);
  Eigen::Matrix3Xd x(3, wrapped.cols());
  for (Eigen::Index k = 0; k < wrapped.cols(); ++k) x.col(k) = anchor + box.minimum_image(wrapped.col(k) - first);
  return x;
}

void CtcSystem::cell_forces(const Eigen::Matrix3Xd& wrapped, Eigen::Matrix3Xd& f) {
  const Eigen::Matrix3Xd x = unwrapped(wrapped);
  membrane_->add_forces(x, f);
  if (!bonds_) return;
  const Eigen::Matrix3Xd r = adhesion::select_columns(x, receptors_);
  Eigen::Matrix3Xd fr = Eigen::Matrix3Xd::Zero(3, r.cols());
  bonds_->add_forces(r, fr);
  for (std::size_t k = 0; k < receptors_.size(); ++k) f.col(receptors_[k]) += fr.col(static_cast<Eigen::Index>(k));
}

double CtcSystem::cell_force_frequency(const Eigen::Matrix3Xd& wrapped) const {
  const Eigen::Matrix3Xd x = unwrapped(wrapped);
  Eigen::VectorXd rows = Eigen::VectorXd::Zero(x.cols());
  membrane_->add_stiffness_bound(x, rows);
  if (bonds_) {
    // A bond is a spring to a fixed ligand (one block, on the receptor's own rows), with
    // axial stiffness K_s and transverse T/l <= K_s (l >= l_b0 / 2 in practice).
    const double K_s = p_.bonds.spring_constant;
    const double bond = membrane::spring_block_row_bound(K_s, K_s);
    for (const adhesion::Bond& b : bonds_->bonds()) rows[receptors_[b.receptor]] += bond;
  }
  return std::sqrt(rows.maxCoeff() / sim_->parameters().mass);
}

// Each plasma and cytoplasm particle's path over the step against the membrane's motion
// over it (MembraneSweep): the vertices from where they were at the start of the step
// (unwrapped about anchor_, vertex 0 then) to where they are now.
void CtcSystem::bounce_off_membrane(const dpd::Particles& p, std::vector<dpd::Simulation::Bounce>& out) {
  const std::vector<std::uint32_t> index = p.index_by_id();
  const dpd::Box& box = sim_->box();
  Eigen::Matrix3Xd start(3, static_cast<Eigen::Index>(vertex_ids_.size()));
  for (std::size_t k = 0; k < vertex_ids_.size(); ++k)
    start.col(static_cast<Eigen::Index>(k)) = sim_->step_start_position(index[vertex_ids_[k]]);
  start = unwrapped(start);
  Eigen::Matrix3Xd end = vertex_columns(p, index, &dpd::Particles::position);
  for (Eigen::Index k = 0; k < end.cols(); ++k)
    end.col(k) = start.col(k) + box.minimum_image(end.col(k) - start.col(k));
  sweep_.update(start, end, sim_->parameters().dt);
  const Vec3 c = start.rowwise().mean();
  const long n = static_cast<long>(p.size());
  long contacts = 0, pinned = 0, squeezed = 0;
#pragma omp parallel reduction(+ : contacts, pinned, squeezed)
  {
    std::vector<dpd::Simulation::Bounce> mine;
#pragma omp for schedule(static) nowait
    for (long i = 0; i < n; ++i) {
      const int type = p.type[i];
      if (type != plasma && type != cytoplasm) continue;
      const Vec3 r0 = c + box.minimum_image(sim_->step_start_position(i) - c);
      const Vec3 r1 = r0 + box.minimum_image(p.position(i) - sim_->step_start_position(i));
      if (!sweep_.may_touch(r0, r1)) continue;
      MembraneSweep::Path path = sweep_.resolve(r0, r1, type == plasma ? 1 : -1);
      if (path.contacts == 0) continue;
      contacts += path.contacts, pinned += path.pinned;
      if (!path.pinned && squeezed_against_wall(path, p.velocity(i))) path.ride(), ++squeezed;
      mine.push_back({static_cast<std::size_t>(i), path.position, path.shift, path.factor});
    }
#pragma omp critical
    out.insert(out.end(), mine.begin(), mine.end());
  }
  contacts_ += contacts, pinned_ += pinned, squeezed_ += squeezed;
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
}

bool CtcSystem::squeezed_against_wall(const MembraneSweep::Path& path, const Vec3& velocity) const {
  const double gap = -wall_->signed_distance(path.position);
  const double reach = (path.factor * velocity + path.shift).norm() * sim_->parameters().dt;
  return gap < reach;
}

void CtcSystem::launch_cell(const Vec3& v) {
  dpd::Particles& p = sim_->modify_particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == vertex || p.type[i] == cytoplasm) p.set_velocity(i, p.velocity(i) + v);
}

void CtcSystem::step() {
  sim_->step();
  const std::vector<std::uint32_t> index = sim_->particles().index_by_id();
  const Eigen::Matrix3Xd x = unwrapped_vertices(sim_->particles(), index);
  anchor_ = x.col(0);
  if (bonds_) events_ = bonds_->step(adhesion::select_columns(x, receptors_), sim_->step_count());
}

Eigen::Matrix3Xd CtcSystem::vertex_positions() const {
  Eigen::Matrix3Xd x = unwrapped_vertices(sim_->particles(), sim_->particles().index_by_id());
  return x.colwise() - origin_;
}

Eigen::Matrix3Xd CtcSystem::vertex_velocities() const {
  const auto& p = sim_->particles();
  return vertex_columns(p, p.index_by_id(), &dpd::Particles::velocity);
}

CellState CtcSystem::cell_state() const {
  const Eigen::Matrix3Xd x = vertex_positions();
  CellState s;
  s.centre = x.rowwise().mean();
  s.velocity = vertex_velocities().rowwise().mean();
  s.area = membrane::surface_area(x, membrane_->mesh());
  s.volume = membrane::enclosed_volume(x, membrane_->mesh());
  s.travelled = s.centre.y() - release_centre_.y();
  return s;
}

std::vector<CtcSystem::Leak> CtcSystem::leaked_particles() const {
  const auto& p = sim_->particles();
  const std::vector<std::uint32_t> index = p.index_by_id();
  MembraneSurface surface = surface_;
  surface.update(unwrapped_vertices(p, index), vertex_columns(p, index, &dpd::Particles::velocity));
  const dpd::Box& box = sim_->box();
  const Vec3 c = surface.centroid();
  std::vector<Leak> leaks;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != plasma && p.type[i] != cytoplasm) continue;
    const Vec3 r = c + box.minimum_image(p.position(i) - c);
    if (surface.inside(r) == (p.type[i] == cytoplasm)) continue;
    SurfacePoint s;
    const double d = surface.near_surface(r) && surface.nearest(r, s) ? s.distance : NAN;
    leaks.push_back({to_thesis(r), p.type[i], d, wall_->signed_distance(p.position(i))});
  }
  return leaks;
}

Eigen::VectorXd CtcSystem::vertex_wall_distances() const {
  const auto& p = sim_->particles();
  const Eigen::Matrix3Xd x = vertex_columns(p, p.index_by_id(), &dpd::Particles::position);
  Eigen::VectorXd d(x.cols());
  for (Eigen::Index k = 0; k < x.cols(); ++k) d[k] = -wall_->signed_distance(x.col(k));
  return d;
}

CtcSystem::WallContact CtcSystem::wall_contact(double reach) const {
  const Eigen::VectorXd d = vertex_wall_distances();
  const Eigen::VectorXd area = adhesion::vertex_areas(vertex_positions(), membrane_->mesh().triangle_matrix());
  WallContact c;
  c.min_distance = d.minCoeff();
  for (Eigen::Index k = 0; k < d.size(); ++k)
    if (d[k] < reach) c.area += area[k];
  if (bonds_)
    for (std::size_t r = 0; r < receptors_.size(); ++r)
      if (d[receptors_[r]] < p_.bonds.d_on && bonds_->ligand_of(static_cast<int>(r)) < 0) ++c.free_receptors;
  return c;
}

double CtcSystem::axis_offset(const Vec3& point) const {
  return vessel().closest(sim_->box().wrap(point + origin_)).distance;
}

Vec3 CtcSystem::ligand_position(int ligand) const { return to_thesis(bonds_->ligands().col(ligand)); }

double CtcSystem::ligand_arclength(int ligand) const {
  const double s = vessel().closest(bonds_->ligands().col(ligand)).s;
  const double L = vessel().centreline_length();
  return s - L * std::floor(s / L);
}

}  // namespace biofsi::ctc
