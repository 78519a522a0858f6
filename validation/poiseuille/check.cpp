// Planar Poiseuille flow (thesis 3.1, eq. 94-95): a body force f between two
// half-way bounce-back plates, periodic along the plates.
//   u(z) = f/(2 rho nu) (H z' - z'^2),  z' = z + 1/2 (the walls sit half a
//   cell outside the boundary nodes), H = nz cells.
// Thesis case: 30 x 30 x 150 cells, Re = 10 (on H and u_max), u_max = 0.009,
// BGK and MRT, relative L2 error <= 1e-3. The flow is invariant along the
// plates, so a 2 x 2 x 30 cross-section gives the same solution at a
// fraction of the cost: the quick version uses it throughout, the full run
// keeps the thesis box for the row held to the 1e-3 tolerance.
// Then a resolution series H = 8..64 at fixed tau (diffusive scaling): the
// observed order must be >= 1.8.
//
// Half-way bounce-back puts the wall at a position that depends on the
// collision: the discrete solution is the parabola plus a uniform slip
//   u_s / u_max = (16 Lambda - 3) / (3 H^2),
//   Lambda = (1/s_nu - 1/2)(1/s_q - 1/2)   (BGK: s_q = s_nu = 1/tau)
// (Ginzburg & d'Humieres 2003; He et al. 1997 for BGK). At the thesis case
// (tau = 0.581, H = 30) that slip alone is a 1.5e-3 L2 error for BGK and for
// MRT with the thesis s_q = 1.2. So each collision is checked against its
// exact discrete solution (round-off), the continuous-profile error is
// reported beside it, and MRT with the "magic" Lambda = 3/16 (slip zero) is
// held to 1e-3 against the continuous profile.
// Magic MRT is not exact at Re = 10: its error, 1.05e-7 (2 x 2 x 30), grows as
// u_max^2 (1.07e-9 at u_max / 10) and vanishes with the energy rate s_e = 1/tau
// (2.1e-11; s_eps and s_pi at 1/tau leave it at 1.05e-7). It is an O(Ma^2) term of
// the thesis' s_e = 1.19 != s_nu, not a wall offset (the slip above does not depend
// on u_max). So the magic wall is checked where that term is below round-off, at
// u_max / 300 (Re = 1/30), against the parabola to the stop-criterion bound, and
// the u_max^2 growth of the Re = 10 error is checked as an order in u_max.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "lattice/mrt.hpp"
#include "poiseuille_case.hpp"
#include "summary.hpp"

using namespace biofsi;
using biofsi::validation::Summary;

namespace {

using Result = validation::poiseuille::Result;

Result run_channel(lbm::Collision model, int n_along, int H, double tau, double u_max, bool magic = false) {
  const validation::poiseuille::SteadyCriterion stop{n_along > 2 ? 1e-10 : 1e-11, 1000};
  return validation::poiseuille::run(model, n_along, H, tau, u_max, magic, stop);
}

}  // namespace

int main(int argc, char** argv) {
  Summary summary("poiseuille", validation::parse_options(argc, argv));
  const bool quick = summary.quick();
  // Thesis case: H = 30, Re = u_max H / nu = 10, u_max = 0.009 -> nu = 0.027, tau = 0.581.
  const int H = 30;
  const double u_max = 0.009, nu = u_max * H / 10.0, tau = 3 * nu + 0.5;
  const int along = quick ? 2 : 150;
  {
    const auto r = run_channel(lbm::Collision::bgk, 2, H, tau, u_max);
    summary.error_row("L2(u - exact discrete) bgk Re=10", r.discrete_error, 0.0, r.discrete_error, 1e-8, r.seconds);
    summary.info_row("L2(u - parabola) bgk Re=10", r.error, r.seconds);
    const auto m = run_channel(lbm::Collision::mrt, 2, H, tau, u_max);
    summary.info_row("L2(u - parabola) mrt(thesis rates) Re=10", m.error, m.seconds);
    // Fig. 3.1: both profiles against eq. 95 (walls half a cell outside the end nodes).
    std::filesystem::create_directories(summary.options().out_dir);
    std::ofstream csv(std::filesystem::path(summary.options().out_dir) / "poiseuille_profile.csv");
    csv << "z_over_H,u_over_umax_bgk,u_over_umax_mrt,u_over_umax_exact\n";
    for (int z = 0; z < H; ++z) {
      const double zh = (z + 0.5) / H;
      csv << zh << ',' << r.u[z] / u_max << ',' << m.u[z] / u_max << ',' << 4 * zh * (1 - zh) << '\n';
    }
  }
  {
    const auto r = run_channel(lbm::Collision::mrt, along, H, tau, u_max, true);
    summary.error_row("L2(u - parabola) mrt(magic) Re=10", r.error, 0.0, r.error, 1e-3, r.seconds);
    // Stokes limit: the O(Ma^2) term is 1.05e-7 / 300^2 = 1.2e-12 here. 1e-10 bounds the
    // rest: run_to_steady stops when the profile changes by < 1e-11 in 1000 steps, while
    // the slowest mode decays by exp(-nu (pi/H)^2 1000) = 0.74 in 1000 steps, leaving
    // <= 1e-11 / (1 - 0.74) = 4e-11 of transient; round-off of u is ~ eps f / u_max =
    // 1.1e-16 * 0.33 / 3e-5 = 1e-12. (Measured 2.2e-11; BGK's exact discrete error at
    // this u_max 1.8e-11.)
    const auto stokes = run_channel(lbm::Collision::mrt, 2, H, tau, u_max / 300, true);
    summary.error_row("L2(u - parabola) mrt(magic) Re=1/30 (Stokes limit)", stokes.error, 0.0, stokes.error, 1e-10,
                      stokes.seconds);
    // The Re = 10 error is the u_max^2 term: order 2 in u_max (a wall offset would give
    // 0). 1.8 as for the resolution series below; the u_max / 10 error (1.1e-9) is 50
    // times the stop-criterion floor, which moves the order by < 0.01.
    const auto tenth = run_channel(lbm::Collision::mrt, 2, H, tau, u_max / 10, true);
    const auto at_re10 = along == 2 ? r : run_channel(lbm::Collision::mrt, 2, H, tau, u_max, true);
    summary.order_row("order in u_max of L2(u - parabola) mrt(magic) Re=10 and 1",
                      validation::observed_order({u_max, u_max / 10}, {at_re10.error, tenth.error}), 1.8,
                      tenth.seconds);
  }
  // Resolution series at fixed tau: u_max scaled as 1/H (fixed Re/H^... diffusive).
  for (auto model : {lbm::Collision::bgk, lbm::Collision::mrt}) {
    std::vector<double> hs, errs;
    const std::vector<int> sizes = quick ? std::vector<int>{8, 12, 16, 24} : std::vector<int>{8, 16, 32, 64};
    double total = 0;
    for (int h : sizes) {
      const auto r = run_channel(model, 2, h, 0.8, 0.05 * 8.0 / h);
      hs.push_back(1.0 / h);
      errs.push_back(r.error);
      total += r.seconds;
      summary.error_row("L2(u) " + lbm::to_string(model) + " tau=0.8 H=" + std::to_string(h), r.error, 0.0, r.error,
                        1e-1, r.seconds);
    }
    summary.order_row("order " + lbm::to_string(model) + " tau=0.8", validation::observed_order(hs, errs), 1.8, total);
  }
  return summary.finish();
}
