#include "app/case_checks.hpp"

#include <cmath>

#include "app/fluid_scene.hpp"
#include "core/format.hpp"
#include "lattice/d3q19.hpp"
#include "units/cost.hpp"

namespace biofsi::app {
namespace {

using boundary::Face;
using boundary::Type;

const char* const unit_keys[] = {"units.length_m", "units.length_cells", "units.viscosity_m2s", "units.density_kgm3"};

bool is_default(const io::Scene& scene, const std::string& key) {
  const io::KeySpec& spec = *scene.schema().find(key);
  const io::SceneValue& d = *spec.default_value;
  switch (spec.type) {
  case io::KeyType::real:
    return scene.real(key) == std::get<double>(d);
  case io::KeyType::integer:
    return scene.integer(key) == std::get<long>(d);
  case io::KeyType::text:
    return scene.text(key) == std::get<std::string>(d);
  case io::KeyType::flag:
    return scene.flag(key) == std::get<bool>(d);
  case io::KeyType::choice:
    return scene.choice(key) == std::get<std::string>(d);
  case io::KeyType::vector3:
    return scene.vector3(key) == std::get<std::array<double, 3>>(d);
  }
  return true;
}

void reject_unused(const io::Scene& scene, const std::string& key, bool used, const std::string& because) {
  if (!used && !is_default(scene, key)) scene.fail(key, "has no effect because " + because + ": remove it");
}

void check_fluid_keys_in_use(const io::Scene& scene) {
  const bool power_law = scene.choice_of<lbm::Viscosity>("fluid.viscosity") == lbm::Viscosity::power_law;
  for (const char* key : {"fluid.power_law_m", "fluid.power_law_n", "fluid.tau_min", "fluid.tau_max"})
    reject_unused(scene, key, power_law, "fluid.viscosity = newtonian");
  reject_unused(scene, "fluid.mrt_magic", scene.choice_of<lbm::Collision>("fluid.collision") == lbm::Collision::mrt,
                "fluid.collision = bgk");
}

void check_forcing_keys_in_use(const io::Scene& scene) {
  const ForcingType type = scene.choice_of<ForcingType>("forcing.type");
  reject_unused(scene, "forcing.force", type != ForcingType::none, "forcing.type = none");
  for (const char* key : {"forcing.amplitude", "forcing.period"})
    reject_unused(scene, key, type == ForcingType::oscillating, "forcing.type = " + core::to_string(type));
}

void check_face_keys_in_use(const io::Scene& scene) {
  for (const Face face : boundary::all_faces) {
    const Type t = scene.choice_of<Type>(face_key(face, "type"));
    const std::string because = face_key(face, "type") + " = " + boundary::to_string(t);
    reject_unused(scene, face_key(face, "velocity"), boundary::reads_velocity(t), because);
    reject_unused(scene, face_key(face, "density"), boundary::reads_density(t), because);
    reject_unused(scene, face_key(face, "convective_velocity"), t == Type::outflow_convective, because);
  }
}

void check_units_all_or_none(const io::Scene& scene) {
  const char* first_given = nullptr;
  for (const char* key : unit_keys)
    if (scene.real(key) > 0) first_given = first_given ? first_given : key;
  if (!first_given) return;
  for (const char* key : unit_keys)
    if (!(scene.real(key) > 0))
      scene.fail(key, std::string("must be given (> 0) because ") + first_given +
                          " is: [units] takes all of length_m, length_cells, viscosity_m2s, density_kgm3 or none");
}

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

void check_periodic_pairs(const io::Scene& scene, const boundary::FaceConditions& faces) {
  for (int a = 0; a < 3; ++a) {
    const Face lo = Face(2 * a), hi = Face(2 * a + 1);
    const bool lo_periodic = faces[int(lo)].type == Type::periodic, hi_periodic = faces[int(hi)].type == Type::periodic;
    if (lo_periodic == hi_periodic) continue;
    const Face periodic = lo_periodic ? lo : hi, other = lo_periodic ? hi : lo;
    scene.fail(face_key(periodic, "type"),
               std::string("needs its opposite face periodic too, but ") + face_key(other, "type") + " = '" +
                   boundary::to_string(faces[int(other)].type) + "': periodic faces come in pairs");
  }
}

void check_on_node_width(const io::Scene& scene, const flow::FluidSetup& s) {
  const int n[3] = {s.extent.nx, s.extent.ny, s.extent.nz};
  for (const Face face : boundary::all_faces) {
    const int a = boundary::axis_of(face);
    if (boundary::is_link_type(s.faces[int(face)].type) || n[a] >= 3) continue;
    scene.fail(face_key(face, "type"),
               std::string("is an on-node condition and needs at least 3 cells across, but domain.n") + axis_name(a) +
                   " = " + std::to_string(n[a]));
  }
}

void check_tau_bounds(const io::Scene& scene, const flow::FluidSetup& s) {
  if (s.viscosity != lbm::Viscosity::power_law) return;
  const auto& pl = s.params.power_law;
  if (!(pl.tau_min < pl.tau_max))
    scene.fail("fluid.tau_min", "must be below fluid.tau_max = " + scene.value_text("fluid.tau_max"));
}

std::string cell_text(const Cell& c) { return fmt::format("({}, {}, {})", c[0], c[1], c[2]); }

std::string domain_text(const lbm::Extent& e) {
  return "the domain " + std::to_string(e.nx) + " x " + std::to_string(e.ny) + " x " + std::to_string(e.nz) +
         " (x in [0, " + std::to_string(e.nx - 1) + "], y in [0, " + std::to_string(e.ny - 1) + "], z in [0, " +
         std::to_string(e.nz - 1) + "])";
}

bool inside(const Cell& c, const lbm::Extent& e) {
  return c[0] >= 0 && c[0] < e.nx && c[1] >= 0 && c[1] < e.ny && c[2] >= 0 && c[2] < e.nz;
}

void check_output_cells(const io::Scene& scene, const FluidCase& c) {
  const auto& e = c.setup.extent;
  for (const Cell& p : c.output.probes)
    if (!inside(p, e)) scene.fail("output.probes", "names the cell " + cell_text(p) + ", outside " + domain_text(e));
  if (c.output.profile) {
    const Cell column{(*c.output.profile)[0], (*c.output.profile)[1], 0};
    if (!inside(column, e))
      scene.fail("output.profile", "names the column x = " + std::to_string(column[0]) +
                                       ", y = " + std::to_string(column[1]) + ", outside " + domain_text(e));
  }
}

void check_speed(const io::Scene& scene, const std::string& key, const std::array<double, 3>& u) {
  const double mach = lattice::mach_number(std::hypot(u[0], u[1], u[2]));
  if (mach > max_prescribed_mach)
    scene.fail(key, "has the Mach number |u|/c_s = " + core::short_number(mach) + ", above " +
                        core::short_number(max_prescribed_mach) +
                        " (compressibility errors grow like Ma^2): lower the speed or refine");
}

void check_prescribed_speeds(const io::Scene& scene, const FluidCase& c) {
  check_speed(scene, "initial.velocity", c.initial_velocity);
  for (const Face face : boundary::all_faces)
    if (boundary::reads_velocity(c.setup.faces[int(face)].type))
      check_speed(scene, face_key(face, "velocity"), c.setup.faces[int(face)].velocity);
}

void check_memory(const io::Scene& scene, const FluidCase& c) {
  const auto& e = c.setup.extent;
  try {
    units::check_memory(units::estimate_cost({e.nx, e.ny, e.nz}, double(c.run.steps), c.bytes_per_cell));
  } catch (const units::UnitsError& error) {
    scene.fail("domain.nx", std::string("is too large: ") + error.what());
  }
}

void check_wall_shear(const io::Scene& scene, const FluidCase& c) {
  if (!c.output.wall_shear) return;
  for (const Face face : {Face::zmin, Face::zmax})
    if (c.setup.faces[int(face)].type == Type::periodic)
      scene.fail("output.wall_shear", "needs walls at zmin and zmax, but " + face_key(face, "type") + " = 'periodic'");
  if (c.setup.extent.nz < 2)
    scene.fail("output.wall_shear", "needs domain.nz >= 2 (the wall stress is extrapolated from two nodes)");
}

}  // namespace

bool units_given(const io::Scene& scene) {
  for (const char* key : unit_keys)
    if (scene.real(key) > 0) return true;
  return false;
}

void check_keys_in_use(const io::Scene& scene) {
  check_fluid_keys_in_use(scene);
  check_forcing_keys_in_use(scene);
  check_face_keys_in_use(scene);
  check_units_all_or_none(scene);
}

void check_case(const io::Scene& scene, const FluidCase& c) {
  check_periodic_pairs(scene, c.setup.faces);
  check_on_node_width(scene, c.setup);
  check_tau_bounds(scene, c.setup);
  check_output_cells(scene, c);
  check_prescribed_speeds(scene, c);
  check_wall_shear(scene, c);
  check_memory(scene, c);
}

}  // namespace biofsi::app
