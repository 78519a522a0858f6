// `make stress`: where the coupled cilium stays stable.
// The grid-independence scene (thesis 3.4: one cilium in the chapter-4 box,
// steady drive) at 10 cells per cilium length, swept over the stretching
// coefficient K_s, the bending rigidity K_b (multiples of Table 4.1), the
// linear density reading (excess / printed / total; INTERPRETATIONS.md: Cilium: linear
// density) and the fluid
// tau (which sets the fluid dt, eq. 11), at Re = 0.2 so the cilium bends far.
// The filament sub-cycles itself (Filament::advance: IMEX drag, elastic
// step limit), so every point should be stable; a point is unstable when the
// filament or the fluid goes non-finite, a point crosses the wall, or the
// stretch exceeds 5 %; the message of the failure is recorded.
// usage: biofsi_filament_stress [OUT_DIR]  -> OUT_DIR/filament_stability.csv
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cilium/channel.hpp"
#include "io/csv_writer.hpp"

namespace {

struct Point {
  double ks, kb_factor, tau;
  biofsi::cilium::LinearDensity density;
};

struct Outcome {
  bool stable = true;
  long substeps = 0;
  double max_stretch = 0, tip_deflection = 0, seconds = 0;
  std::string reason = "";
};

Outcome run(const Point& pt) {
  biofsi::cilium::PhysicalParameters p;
  p.reynolds_peak = 0.2;
  p.womersley = 0.0;
  p.stretching = pt.ks;
  p.bending *= pt.kb_factor;
  p.linear_density = pt.density;
  biofsi::cilium::Resolution r;
  r.cells_per_length = 10;
  r.tau = pt.tau;
  Outcome o;
  try {
    biofsi::cilium::CiliumChannel ch(p, r);
    const double nu = ch.setup().units.lattice_viscosity(), H = ch.setup().extent.nz;
    const long steps = long(0.5 * H * H / nu);  // half a viscous time
    for (long k = 0; k < steps; k += 100) {
      ch.steps(100);
      const auto d = ch.filament().diagnostics();
      o.max_stretch = std::max(o.max_stretch, d.max_stretch);
      o.substeps = std::max<long>(o.substeps, ch.last_substeps());
      o.tip_deflection = d.tip_deflection_signed / ch.filament().parameters().length;
      if (!(d.max_stretch < 0.05)) {
        o.stable = false;
        o.reason = "stretch " + std::to_string(d.max_stretch) + " > 5 %";
        break;
      }
    }
    if (o.stable && ch.fluid().find_instability(0.3).found) {
      o.stable = false;
      o.reason = "fluid non-finite or runaway";
    }
  } catch (const std::exception& e) {
    o.stable = false;
    o.reason = e.what();
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : "results/stress";
  std::filesystem::create_directories(out);
  biofsi::io::CsvWriter csv(
      out / "filament_stability.csv",
      {"K_s_N", "K_b_over_table", "tau", "stable", "max_substeps", "max_stretch", "tip_deflection_over_L"},
      {"linear_density", "reason"});
  int unstable = 0, total = 0;
  using biofsi::cilium::LinearDensity;
  for (double ks : {1e-9, 1e-8, 1e-7, 1e-6, 1e-5})
    for (double kb : {0.1, 1.0, 10.0, 100.0})
      for (double tau : {0.6, 1.0, 2.0, 4.0})
        for (auto rho : {LinearDensity::excess, LinearDensity::printed, LinearDensity::total}) {
          const Outcome o = run({ks, kb, tau, rho});
          ++total;
          unstable += !o.stable;
          std::string reason = o.reason;
          std::replace(reason.begin(), reason.end(), '\n', ' ');  // CsvWriter quotes the rest
          const double values[] = {ks, kb, tau, double(o.stable), double(o.substeps), o.max_stretch, o.tip_deflection};
          const std::string texts[] = {biofsi::cilium::to_string(rho), reason};
          csv.row(values, texts);
        }
  std::printf("filament stress: %d points, %d unstable -> %s\n", total, unstable,
              (out / "filament_stability.csv").string().c_str());
  return 0;
}
