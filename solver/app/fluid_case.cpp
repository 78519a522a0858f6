// Reading a validated Scene into a FluidCase; the cross-key checks are in
// case_checks.cpp and run before the case is handed out.
#include "app/fluid_case.hpp"

#include <cmath>
#include <numbers>

#include "app/case_checks.hpp"
#include "app/cell_lists.hpp"
#include "app/fluid_scene.hpp"

namespace biofsi::app {
namespace {

using boundary::Face;

flow::Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
double norm(const flow::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// A density key whose 0 means "the reference density".
double density_or_reference(const io::Scene& scene, const std::string& key) {
  const double rho = scene.real(key);
  return rho > 0 ? rho : scene.real("fluid.density");
}

ForcingSchedule read_forcing(const io::Scene& scene) {
  ForcingSchedule f;
  f.type = scene.choice_of<ForcingType>("forcing.type");
  if (f.type == ForcingType::none) return f;
  f.force = vec(scene.vector3("forcing.force"));
  if (f.type == ForcingType::oscillating) {
    f.amplitude = vec(scene.vector3("forcing.amplitude"));
    f.period = scene.real("forcing.period");
  }
  return f;
}

boundary::FaceConditions read_faces(const io::Scene& scene) {
  boundary::FaceConditions faces{};
  for (const Face face : boundary::all_faces) {
    auto& fc = faces[int(face)];
    fc.type = scene.choice_of<boundary::Type>(face_key(face, "type"));
    fc.velocity = scene.vector3(face_key(face, "velocity"));
    fc.density = density_or_reference(scene, face_key(face, "density"));
    fc.convective_velocity = scene.real(face_key(face, "convective_velocity"));
  }
  return faces;
}

lbm::CollisionParams read_collision_params(const io::Scene& scene) {
  lbm::CollisionParams p;
  p.tau = scene.real("fluid.tau");
  p.power_law = {scene.real("fluid.power_law_m"), scene.real("fluid.power_law_n"), scene.real("fluid.tau_min"),
                 scene.real("fluid.tau_max")};
  p.mrt_magic = scene.flag("fluid.mrt_magic");
  return p;
}

flow::FluidSetup read_setup(const io::Scene& scene, const ForcingSchedule& forcing) {
  flow::FluidSetup s;
  s.extent = {int(scene.integer("domain.nx")), int(scene.integer("domain.ny")), int(scene.integer("domain.nz"))};
  s.collision = scene.choice_of<lbm::Collision>("fluid.collision");
  s.viscosity = scene.choice_of<lbm::Viscosity>("fluid.viscosity");
  // Oscillating is a uniform force updated before every step; without a
  // force the kernel without force code runs.
  s.forcing = forcing.type == ForcingType::none ? lbm::Forcing::none : lbm::Forcing::uniform;
  s.params = read_collision_params(scene);
  s.params.force = forcing.at(0);
  s.faces = read_faces(scene);
  return s;
}

OutputPlan read_output(const io::Scene& scene) {
  OutputPlan o;
  o.every = scene.integer("output.every");
  o.vtk_every = scene.integer("output.vtk_every");
  o.wall_shear = scene.flag("output.wall_shear");
  try {
    for (const auto& t : parse_integer_tuples(scene.text("output.probes"), 3)) o.probes.push_back({t[0], t[1], t[2]});
  } catch (const std::invalid_argument& e) {
    scene.fail("output.probes", std::string("is not a list 'x y z; x y z; ...' of cells: ") + e.what());
  }
  try {
    const auto columns = parse_integer_tuples(scene.text("output.profile"), 2);
    if (columns.size() > 1) throw std::invalid_argument("expected one 'x y', got " + std::to_string(columns.size()));
    if (!columns.empty()) o.profile = std::array<int, 2>{columns[0][0], columns[0][1]};
  } catch (const std::invalid_argument& e) {
    scene.fail("output.profile", std::string("is not one column 'x y': ") + e.what());
  }
  return o;
}

// The largest speed the scene prescribes: the initial state and every face
// condition that uses its velocity.
double largest_prescribed_speed(const FluidCase& c) {
  double u = norm(c.initial_velocity);
  for (const Face face : boundary::all_faces)
    if (boundary::reads_velocity(c.setup.faces[int(face)].type))
      u = std::max(u, norm(vec(c.setup.faces[int(face)].velocity)));
  return u;
}

// The peak of the steady flow the force drives between plates D apart:
// Poiseuille u0 = a D^2 / (8 nu), or the power-law centre speed of eq. 115,
// with a = |F| / rho_0 the acceleration (INTERPRETATIONS.md: Power-law: channel profile (eq. 115)).
double channel_peak_velocity(const FluidCase& c, double D) {
  const double a = c.forcing.peak_magnitude() / c.reference_density;
  if (c.setup.viscosity == lbm::Viscosity::newtonian) {
    const double nu = lattice::viscosity_of_tau(c.setup.params.tau);
    return a * D * D / (8 * nu);
  }
  const auto& pl = c.setup.params.power_law;
  return std::pow(a / pl.m, 1 / pl.n) * pl.n / (pl.n + 1) * std::pow(D / 2, (pl.n + 1) / pl.n);
}

Reference read_reference(const io::Scene& scene, const FluidCase& c) {
  Reference r;
  r.length = scene.real("reference.length") > 0 ? scene.real("reference.length") : double(c.setup.extent.nz);
  if (scene.real("reference.velocity") > 0) {
    r.velocity = scene.real("reference.velocity");
    r.velocity_source = "reference.velocity";
  } else if (c.forcing.type != ForcingType::none) {
    r.velocity = channel_peak_velocity(c, r.length);
    r.velocity_source = "steady plane-channel peak of the force (eq. 115), D = reference length";
  } else {
    r.velocity = largest_prescribed_speed(c);
    r.velocity_source = "largest initial/boundary speed";
  }
  return r;
}

std::optional<units::LatticeUnits> read_units(const io::Scene& scene, const FluidCase& c) {
  if (!units_given(scene)) return std::nullopt;
  // LatticeUnits has lattice density 1; fluid.density lattice units stand
  // for units.density_kgm3, so one lattice density unit is their ratio.
  try {
    return units::LatticeUnits::from_tau({scene.real("units.length_m"), scene.real("units.length_cells")},
                                         scene.real("units.viscosity_m2s"),
                                         scene.real("units.density_kgm3") / c.reference_density, c.setup.params.tau);
  } catch (const units::UnitsError& e) {
    scene.fail("units.viscosity_m2s", std::string("gives no lattice units: ") + e.what());
  }
}

}  // namespace

flow::Vec3 ForcingSchedule::at(long step) const {
  switch (type) {
  case ForcingType::none:
    return {0, 0, 0};
  case ForcingType::uniform:
    return force;
  case ForcingType::oscillating: {
    const double s = std::sin(2 * std::numbers::pi * double(step) / period);
    return {force[0] + amplitude[0] * s, force[1] + amplitude[1] * s, force[2] + amplitude[2] * s};
  }
  }
  return {0, 0, 0};
}

double ForcingSchedule::peak_magnitude() const { return norm(force) + norm(amplitude); }

// D3Q19 AA pattern: one set of 19 doubles per cell including the ghost layer
// (lbm::LatticeStorage), no second lattice; plus the output buffers of the
// VTK fields (rho, u, local tau: 5 doubles per cell). The uniform force
// needs no field.
double fluid_memory_bytes(const lbm::Extent& e) {
  const double padded = double(e.nx + 2) * double(e.ny + 2) * double(e.nz + 2);
  return padded * lattice::Q * sizeof(double) + double(e.cells()) * 5 * sizeof(double);
}

FluidCase build_fluid_case(const io::Scene& scene) {
  check_keys_in_use(scene);
  FluidCase c;
  c.forcing = read_forcing(scene);
  c.setup = read_setup(scene, c.forcing);
  c.reference_density = scene.real("fluid.density");
  c.initial_density = density_or_reference(scene, "initial.density");
  c.initial_velocity = vec(scene.vector3("initial.velocity"));
  c.run = {scene.integer("run.steps"), scene.integer("run.check_every"), scene.real("run.max_speed")};
  c.output = read_output(scene);
  c.bytes_per_cell = fluid_memory_bytes(c.setup.extent) / double(c.cells());
  check_case(scene, c);
  c.reference = read_reference(scene, c);
  c.units = read_units(scene, c);
  return c;
}

}  // namespace biofsi::app
