#include "flow/fluid.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "boundary/on_node.hpp"
#include "core/enum_names.hpp"

namespace biofsi::flow {

using boundary::Face;
using boundary::Type;
using lattice::Q;

namespace {

// Pointers to the slot each direction is read from / written to in a step
// of the given parity, so that both parities run the same loop body.
struct Streams {
  const double* in[Q];
  double* out[Q];
};

Streams streams(lbm::LatticeStorage& st, int parity) {
  Streams s;
  for (int i = 0; i < Q; ++i) {
    s.in[i] = &st.at(st.incoming_index(0, i, parity));
    s.out[i] = &st.at(st.outgoing_index(0, i, parity));
  }
  return s;
}

Populations gather(const lbm::LatticeStorage& st, std::ptrdiff_t n, int parity) {
  Populations f;
  for (int i = 0; i < Q; ++i) f[i] = st.at(st.incoming_index(n, i, parity));
  return f;
}

}  // namespace

// The force density component a of W cells from cell n on (Forcing::field:
// the IB force field), as a pack.
template <class Var, int W>
[[gnu::always_inline]] inline lbm::Pack<W> cells_force(const Fluid& fluid, const lbm::CollisionParams& p,
                                                       std::ptrdiff_t n, int a) {
  if constexpr (Var::forcing == lbm::Forcing::field)  // the field plus the uniform part (fluid.hpp)
    return lbm::load_pack<W>(fluid.force_field(a).data() + n) + lbm::broadcast<W>(p.force[std::size_t(a)]);
  else if constexpr (Var::forcing == lbm::Forcing::uniform)
    return lbm::broadcast<W>(p.force[std::size_t(a)]);
  else
    return lbm::Pack<W>{};
}

// W cells of a row starting at n. Newtonian BGK is fused: the populations are
// read from the streams, collided and written back in one pass (bgk_update
// keeps the AA pattern's in-place pairs safe); copying them through a block
// made the kernel bound by L1 loads and stores rather than by memory. MRT and
// power-law variants gather the block, collide, scatter.
template <class Var, int W>
inline void update_cells(const Streams& s, const Fluid& fluid, std::ptrdiff_t n, const lbm::CollisionParams& p,
                         double omega) {
  using P = lbm::Pack<W>;
  const P Fx = cells_force<Var, W>(fluid, p, n, 0), Fy = cells_force<Var, W>(fluid, p, n, 1),
          Fz = cells_force<Var, W>(fluid, p, n, 2);
  if constexpr (Var::collision == lbm::Collision::bgk && Var::viscosity == lbm::Viscosity::newtonian) {
    const auto get = [&](int i) { return lbm::load_pack<W>(s.in[i] + n); };
    const auto put = [&](int i, const P& v) { lbm::store_pack<W>(s.out[i] + n, v); };
    const lbm::Moments<P> m = lbm::moments_of<Var::forced, P>(get, Fx, Fy, Fz);
    lbm::bgk_update<Var::forced, P>(get, put, m, lbm::broadcast<W>(omega), Fx, Fy, Fz);
  } else {
    lbm::Block<W> b;
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) lbm::store_pack<W>(b.f[i], lbm::load_pack<W>(s.in[i] + n));
    lbm::store_pack<W>(b.force[0], Fx), lbm::store_pack<W>(b.force[1], Fy);
    lbm::store_pack<W>(b.force[2], Fz);
    lbm::collide_block<Var>(b, p, fluid.power_law_tau());
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) lbm::store_pack<W>(s.out[i] + n, lbm::load_pack<W>(b.f[i]));
  }
}

// Cells x.. of a row in packs of W, then what is left in packs of W/2, W/4, ..., 1 (at most
// one of each). A narrow row's tail done cell by cell dominated it: the chapter-4 demo's rows of
// 20 cells are two packs of 8 and four single cells, and the single cells took 60 % of the sweep.
template <class Var, int W>
[[gnu::always_inline]] inline void update_row(const Streams& s, const Fluid& fluid, std::ptrdiff_t start, int x, int nx,
                                              const lbm::CollisionParams& p, double omega) {
  for (; x + W <= nx; x += W) update_cells<Var, W>(s, fluid, start + x, p, omega);
  if constexpr (W > 1) update_row<Var, W / 2>(s, fluid, start, x, nx, p, omega);
}

// The stream-collide sweep of one compiled variant over the bulk region, row by row along x in
// packs of native_pack_width cells (vectorised across cells; update_row).
template <class Var, int parity>
void bulk_sweep(Fluid& fluid, const Fluid::Region& r) {
  constexpr int W = lbm::native_pack_width;
  const Streams s = streams(fluid.storage(), parity);
  const lbm::CollisionParams& p = fluid.setup().params;
  const double omega = 1.0 / p.tau;  // Newtonian BGK's rate, once per sweep
  const auto& st = fluid.storage();
  const std::ptrdiff_t cells = std::ptrdiff_t(r.z1 - r.z0) * (r.y1 - r.y0) * (r.x1 - r.x0);
  auto row = [&](int y, int z) { update_row<Var, W>(s, fluid, st.index(r.x0, y, z), 0, r.x1 - r.x0, p, omega); };
  // Small domains stay out of OpenMP entirely: even a parallel region with
  // a false if() clause costs a futex call per step (measured by make stress).
  if (cells <= 32768) {
    for (int z = r.z0; z < r.z1; ++z)
      for (int y = r.y0; y < r.y1; ++y) row(y, z);
    return;
  }
#pragma omp parallel for collapse(2) schedule(static)
  for (int z = r.z0; z < r.z1; ++z)
    for (int y = r.y0; y < r.y1; ++y) row(y, z);
}

// On-node boundary nodes: after streaming (links included), rebuild the
// unknown incoming populations of each boundary node from the prescribed
// values and its inner neighbours, so that the state between steps is whole.
void rebuild_sites(Fluid& fluid, std::vector<Fluid::OnNodeSite>& sites, int parity) {
  auto& st = fluid.storage();
  for (auto& site : sites) {
    Populations f = gather(st, site.cell, parity);
    boundary::rebuild_site(f, site, gather(st, site.inner1, parity), gather(st, site.inner2, parity));
    for (int i = 0; i < Q; ++i) st.at(st.incoming_index(site.cell, i, parity)) = f[i];
  }
}

template <class Var, int parity>
void step_variant(Fluid& fluid, int) {
  bulk_sweep<Var, parity>(fluid, fluid.bulk_);
  // Complete the streaming across the boundaries now, so that the state
  // between steps is whole (probes, outputs and the next step read it).
  boundary::apply_links(fluid.storage_, fluid.links_.parity[1 - parity]);
  rebuild_sites(fluid, fluid.sites_, 1 - parity);
}

namespace {

using lbm::Collision;
using lbm::Forcing;
using lbm::Viscosity;
using StepFunction = void (*)(Fluid&, int);

template <Collision C, Forcing F, Viscosity V>
std::array<StepFunction, 2> variant_steps() {
  using Var = lbm::Variant<C, F, V>;
  return {&step_variant<Var, 0>, &step_variant<Var, 1>};
}

// Every {collision x forcing x viscosity} of the models' tables is compiled (lbm/model.hpp);
// the scene's choice picks one at run time.
std::array<StepFunction, 2> pick_variant(const FluidSetup& s) {
  return core::dispatch(s.collision, [&](auto c) {
    return core::dispatch(s.forcing, [&](auto f) {
      return core::dispatch(s.viscosity, [&](auto v) {
        return variant_steps<decltype(c)::value, decltype(f)::value, decltype(v)::value>();
      });
    });
  });
}

}  // namespace

// Member definitions -------------------------------------------------------

Fluid::Fluid(FluidSetup setup)
    : setup_(std::move(setup)),
      // A Newtonian fluid never reads the table: the default one (n = 1) costs nothing.
      power_law_tau_(setup_.viscosity == lbm::Viscosity::power_law ? setup_.params.power_law : lbm::PowerLaw{}),
      storage_(setup_.extent) {
  if (!(setup_.params.tau > 0.5))
    throw std::invalid_argument("fluid tau = " + std::to_string(setup_.params.tau) +
                                " must be > 0.5 (nu = (tau - 1/2)/3 > 0, eq. 11)");
  links_ = boundary::build_links(storage_, setup_.faces);
  build_on_node_sites();
  if (setup_.forcing == lbm::Forcing::field)
    for (auto& a : force_) a.assign(std::size_t(storage_.padded_cells()), 0.0);
  const auto steps = pick_variant(setup_);
  step_even_ = steps[0];
  step_odd_ = steps[1];
}

void Fluid::build_on_node_sites() {
  const auto& e = setup_.extent;
  const int n[3] = {e.nx, e.ny, e.nz};
  bulk_ = {0, e.nx, 0, e.ny, 0, e.nz};
  for (Face face : boundary::all_faces) {
    const auto& fc = setup_.faces[int(face)];
    if (!boundary::is_link_type(fc.type) && n[boundary::axis_of(face)] < 3)
      throw std::invalid_argument("boundary " + boundary::to_string(face) + " (" + boundary::to_string(fc.type) +
                                  ") needs at least 3 cells across the domain");
  }
  // Every boundary node belongs to the first on-node face that contains it.
  for (int z = 0; z < e.nz; ++z)
    for (int y = 0; y < e.ny; ++y)
      for (int x = 0; x < e.nx; ++x) {
        const int p[3] = {x, y, z};
        for (Face face : boundary::all_faces) {
          const auto& fc = setup_.faces[int(face)];
          const int a = boundary::axis_of(face);
          const bool on = boundary::is_max(face) ? p[a] == n[a] - 1 : p[a] == 0;
          if (boundary::is_link_type(fc.type) || !on) continue;
          const auto normal = boundary::inward_normal(face);
          const auto at = [&](int k) {
            return storage_.index(x + k * normal[0], y + k * normal[1], z + k * normal[2]);
          };
          sites_.push_back({storage_.index(x, y, z),
                            at(1),
                            at(2),
                            face,
                            fc.type,
                            fc.velocity,
                            fc.density,
                            fc.convective_velocity,
                            {},
                            false});
          break;
        }
      }
}

void Fluid::initialize(const std::function<void(int, int, int, double&, Vec3&)>& field) {
  const auto& e = setup_.extent;
  for (int z = 0; z < e.nz; ++z)
    for (int y = 0; y < e.ny; ++y)
      for (int x = 0; x < e.nx; ++x) {
        double rho = 1;
        Vec3 u{0, 0, 0};
        field(x, y, z, rho, u);
        set_populations(x, y, z, lattice::equilibrium(rho, u));
      }
  rebuild_sites(*this, sites_, int(time_ % 2));
}

void Fluid::initialize_uniform(double rho, const Vec3& u) {
  initialize([&](int, int, int, double& r, Vec3& v) { r = rho, v = u; });
}

void Fluid::set_populations(int x, int y, int z, const Populations& f) {
  // The incoming slots of the current step are the whole state: the links
  // run at the end of a step, so nothing else needs setting.
  const int parity = int(time_ % 2);
  const auto n = storage_.index(x, y, z);
  for (int i = 0; i < Q; ++i) storage_.at(storage_.incoming_index(n, i, parity)) = f[i];
}

void Fluid::step() {
  (time_ % 2 == 0 ? step_even_ : step_odd_)(*this, int(time_ % 2));
  ++time_;
}

Populations Fluid::populations(int x, int y, int z) const {
  return gather(storage_, storage_.index(x, y, z), int(time_ % 2));
}

Vec3 Fluid::force_at(int x, int y, int z) const {
  switch (setup_.forcing) {
  case lbm::Forcing::uniform:
    return setup_.params.force;
  case lbm::Forcing::field: {
    const auto n = std::size_t(storage_.index(x, y, z));
    const auto& g = setup_.params.force;
    return {force_[0][n] + g[0], force_[1][n] + g[1], force_[2][n] + g[2]};
  }
  default:
    return {0, 0, 0};
  }
}

lbm::CellMoments Fluid::moments(int x, int y, int z) const {
  const Populations f = populations(x, y, z);
  const Vec3 F = force_at(x, y, z);
  return lbm::cell_moments<true>(f.data(), F.data());
}

Vec3 Fluid::unforced_velocity(int x, int y, int z) const {
  const Populations f = populations(x, y, z);
  const auto m = lbm::cell_moments<false>(f.data(), nullptr);
  return {m.u[0], m.u[1], m.u[2]};
}

double Fluid::local_tau(int x, int y, int z) const {
  if (setup_.viscosity == lbm::Viscosity::newtonian) return setup_.params.tau;
  const Populations f = populations(x, y, z);
  const Vec3 F = force_at(x, y, z);
  const auto m = lbm::cell_moments<true>(f.data(), F.data());
  double pi[6];
  lbm::corrected_noneq_stress<true>(f.data(), m, F.data(), pi);
  return power_law_tau_(lbm::shear_rate_times_tau(pi, m.rho));
}

std::array<double, 6> Fluid::deviatoric_stress(int x, int y, int z) const {
  // sigma' = -(1 - 1/(2 tau)) Pi  (eq. 46), Pi the forcing-corrected
  // traceless non-equilibrium moment; equals 2 rho nu S.
  const Populations f = populations(x, y, z);
  const Vec3 F = force_at(x, y, z);
  const auto m = lbm::cell_moments<true>(f.data(), F.data());
  double pi[6];
  lbm::corrected_noneq_stress<true>(f.data(), m, F.data(), pi);
  const double tau = local_tau(x, y, z);
  std::array<double, 6> s;
  for (int k = 0; k < 6; ++k) s[k] = -(1.0 - 0.5 / tau) * pi[k];
  return s;
}

void Fluid::set_uniform_force(const Vec3& force) { setup_.params.force = force; }

Instability Fluid::find_instability(double max_speed) const {
  const auto& e = setup_.extent;
  Instability worst;
  for (int z = 0; z < e.nz && !worst.found; ++z)
    for (int y = 0; y < e.ny && !worst.found; ++y)
      for (int x = 0; x < e.nx && !worst.found; ++x) {
        const auto m = moments(x, y, z);
        const double speed = std::sqrt(m.u[0] * m.u[0] + m.u[1] * m.u[1] + m.u[2] * m.u[2]);
        if (std::isfinite(m.rho) && m.rho > 0 && std::isfinite(speed) && speed <= max_speed) continue;
        worst = {true, x, y, z, m.rho, speed, speed / std::sqrt(lattice::cs2), local_tau(x, y, z)};
      }
  return worst;
}

std::string Instability::describe(long step) const {
  std::ostringstream s;
  s << "unstable at step " << step << ", cell (" << x << ", " << y << ", " << z << "): rho = " << rho
    << ", |u| = " << speed << " (Mach " << mach << "), local tau = " << tau;
  if (!(rho > 0) || !std::isfinite(rho))
    s << "; density is not positive/finite";
  else if (mach > 0.5)
    s << "; Mach number above 0.5: lower the velocity or refine";
  if (tau < 0.51) s << "; tau close to 1/2: raise the viscosity or refine";
  return s.str();
}

}  // namespace biofsi::flow
