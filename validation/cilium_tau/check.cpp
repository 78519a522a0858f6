// Validation: how much the chapter 4 answers depend on tau. tau sets the time step
// through eq. 11 (nu_lb = (tau - 1/2)/3 at fixed dx), so the steps per period go like
// 1/nu_lb: tau = 8 takes 5x fewer steps than tau = 2. With MRT and the magic rates the
// half-way wall stays put for any tau, but the immersed boundary, the oscillation
// and the filament coupling have their own tau dependence; this case measures it on
//   (a) the exact Womersley channel (the studies' reference column) at Wo = 0.6 and 1.5:
//       WSS amplitude and phase, N = 10;
//   (b) the cilium's steady equilibrium (cilium/equilibrium.hpp) on the grid study's scene
//       (h = L/10): the tip deflection delta_eq, N = 20 (quick: 10);
//   (c) the oscillating 4.2 baseline to its periodic state: max tip deflection, mean
//       height, tip phase lag, WSS decrease, max basal angle, N = 10 and 15 (quick: 10);
//       tau = 2 is read from the resolution study's archived run (archived_run.hpp).
// tau in {1, 2, 4, 8, 16} (quick: 2 and 8 for (a), (b); 2 and 4 for (c)).
// The table <out>/cilium_tau_table.csv has one row per case, tau and quantity with its
// change against tau = 2 and the case's wall time. The bound of each quantity is the
// larger of 0.5 % of its tau = 2 value and a quarter of its N = 15 -> 20 change in the
// resolution study (reproductions/chapter4/resolution/REPORT.md): a tau that moves no row
// by more than a quarter of what the next grid refinement does keeps the answer.
// For each part: the largest tau above 2 whose rows all stay within their bounds (2 if
// none does). Checked for the oscillating baseline (c), whose rows the reports judge: it
// must equal the tau the profiles run with (kProfileTau, the `fluid.tau` default of
// `biofsi cilium`), so a measurement that allows a larger tau fails the row and asks for
// the default to move. Reported for (a) and (b), which allow a larger tau than (c).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "archived_run.hpp"
#include "cilium/equilibrium.hpp"
#include "cilium/study.hpp"
#include "grid_scene.hpp"
#include "summary.hpp"
#include "womersley_case.hpp"

namespace {

using biofsi::validation::Stopwatch;
using biofsi::validation::Summary;
namespace cilium = biofsi::cilium;

constexpr double kReferenceTau = 2.0;
constexpr double kProfileTau = 2.0;

struct Entry {
  std::string case_name;
  double tau;
  std::string quantity;
  double value;
  double seconds;
};

// The baseline rows the chapter 4 report judges that tau could move, with their bound's
// N = 15 -> 20 change (resolution REPORT: N = 15 and N = 20 columns).
struct Watched {
  const char* quantity;
  double resolution_change;  // |f(N = 20) - f(N = 15)|
};
constexpr Watched kBaselineRows[] = {{"max_tip_deflection_over_L", 0.8185 - 0.812},
                                     {"mean_height_over_L", 0.6621 - 0.629},
                                     {"phase_lag_tip_deflection_deg", 96.95 - 93.77},
                                     {"wss_decrease_percent", 28.54 - 25.42},
                                     {"max_basal_angle_deg", 10.48 - 10.26}};

double bound(double reference_value, double resolution_change) {
  return std::max(0.005 * std::abs(reference_value), 0.25 * std::abs(resolution_change));
}

class TauStudy {
public:
  TauStudy(Summary& summary, std::vector<double> taus, std::vector<double> baseline_taus)
      : summary_(summary), taus_(std::move(taus)), baseline_taus_(std::move(baseline_taus)) {}
  const std::vector<double>& taus() const { return taus_; }
  const std::vector<double>& baseline_taus() const { return baseline_taus_; }

  void add(const std::string& case_name, double tau, const std::string& quantity, double value, double seconds) {
    entries_.push_back({case_name, tau, quantity, value, seconds});
    std::printf("  %-22s tau = %5.2f  %-34s %.7g  (%.1f s)\n", case_name.c_str(), tau, quantity.c_str(), value,
                seconds);
    std::fflush(stdout);
  }

  bool within_bound(const std::string& case_name, double tau, const std::string& quantity,
                    double resolution_change) const {
    const double ref = value(case_name, kReferenceTau, quantity);
    return std::abs(value(case_name, tau, quantity) - ref) <= bound(ref, resolution_change);
  }

  // The largest tau above 2 up to which every watched row stays within its bound (2 if
  // none does), over `taus`; each tau's changes are reported as info rows. Checked (an
  // error row against the profiles' tau) where the profiles' results depend on it.
  template <class Rows>
  void largest_tau(const std::string& case_name, const Rows& rows, const std::vector<double>& taus, bool checked) {
    double largest = kReferenceTau;
    bool still = true;
    for (double tau : taus) {
      if (tau == kReferenceTau) continue;
      bool all = true;
      for (const auto& row : rows) {
        const double ref = value(case_name, kReferenceTau, row.quantity), at = value(case_name, tau, row.quantity);
        summary_.info_error_row(case_name + " " + row.quantity + ": |change| tau=" + number(tau) + " vs tau=2", at, ref,
                                std::abs(at - ref), bound(ref, row.resolution_change));
        all = all && within_bound(case_name, tau, row.quantity, row.resolution_change);
      }
      if (tau > kReferenceTau && still && all) largest = tau;
      if (tau > kReferenceTau) still = still && all;
    }
    const std::string quantity = case_name + ": largest tau keeping every row within its bound";
    if (checked)
      summary_.error_row(quantity + " = the profiles' tau", largest, kProfileTau, std::abs(largest - kProfileTau), 0);
    else
      summary_.info_row(quantity, largest);
  }

  void write_table(const std::filesystem::path& file) const {
    std::ofstream w(file);
    w << "case,tau,quantity,value,change_vs_tau2,wall_seconds\n";
    w.precision(10);
    for (const auto& e : entries_)
      w << e.case_name << ',' << e.tau << ',' << e.quantity << ',' << e.value << ','
        << e.value - value(e.case_name, kReferenceTau, e.quantity) << ',' << e.seconds << '\n';
  }

private:
  static std::string number(double v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  double value(const std::string& case_name, double tau, const std::string& quantity) const {
    for (const auto& e : entries_)
      if (e.case_name == case_name && e.tau == tau && e.quantity == quantity) return e.value;
    return NAN;
  }
  Summary& summary_;
  std::vector<double> taus_, baseline_taus_;
  std::vector<Entry> entries_;
};

void womersley_part(TauStudy& study) {
  for (const double wo : {0.6, 1.5}) {
    const std::string name = std::string("womersley_Wo") + (wo == 0.6 ? "0.6" : "1.5") + "_N10";
    for (double tau : study.taus()) {
      const auto r = biofsi::validation::womersley::run(10, wo, biofsi::lbm::Collision::mrt, true, tau);
      study.add(name, tau, "wss_amplitude_Pa", r.wss_amplitude_Pa, r.seconds);
      study.add(name, tau, "wss_phase_deg", r.wss_phase_deg, r.seconds);
      study.add(name, tau, "wss_amplitude_error_vs_exact", r.wss_amplitude_error, r.seconds);
    }
    // The WSS reference of every study: 0.5 % of its amplitude and of its phase.
    const Watched rows[] = {{"wss_amplitude_Pa", 0}, {"wss_phase_deg", 0}};
    study.largest_tau(name, rows, study.taus(), false);
  }
}

void equilibrium_part(TauStudy& study, int n) {
  namespace grid = biofsi::validation::grid_scene;
  const std::string name = "equilibrium_N" + std::to_string(n);
  for (double tau : study.taus()) {
    auto resolution = grid::grid(n, grid::fixed_delta_width);
    resolution.tau = tau;
    cilium::CiliumChannel channel(grid::steady_flow(), resolution);
    const Stopwatch clock;
    const auto solved = cilium::solve_equilibrium(channel);
    study.add(name, tau, "tip_deflection_over_L", solved.converged ? grid::signed_tip_deflection(channel, n) : NAN,
              clock.seconds());
  }
  // Its bound: a quarter of the baseline's tip-deflection refinement change (the same measure).
  const Watched rows[] = {{"tip_deflection_over_L", kBaselineRows[0].resolution_change}};
  study.largest_tau(name, rows, study.taus(), false);
}

void baseline_part(TauStudy& study, int n, const std::filesystem::path& out, bool quick) {
  const std::string name = "baseline_N" + std::to_string(n);
  for (double tau : study.baseline_taus()) {
    // tau = 2 is the resolution study's archived run (the same case and run control).
    const auto archived = biofsi::validation::archived_baseline(n) / "summary.csv";
    if (tau == kReferenceTau && std::filesystem::exists(archived)) {
      const auto values = biofsi::validation::read_summary(archived);
      for (const auto& row : kBaselineRows)
        study.add(name, tau, row.quantity, values.at(row.quantity), values.at("wall_seconds"));
      study.add(name, tau, "periods", values.at("periods"), values.at("wall_seconds"));
      continue;
    }
    cilium::Resolution r;
    r.cells_per_length = n;
    r.tau = tau;
    cilium::StudyControl control = biofsi::validation::archived_run_control();  // tau = 2 is an archived run
    control.progress = !quick;
    const auto dir = out / "cilium_tau" / (name + "_tau" + std::to_string(int(tau)));
    std::filesystem::create_directories(dir);
    const auto result = cilium::run_study(cilium::PhysicalParameters{}, r, control, dir);
    for (const auto& row : kBaselineRows)
      study.add(name, tau, row.quantity, result.values.at(row.quantity), result.seconds);
    study.add(name, tau, "periods", result.periods, result.seconds);
  }
  study.largest_tau(name, kBaselineRows, study.baseline_taus(), true);
}

}  // namespace

int main(int argc, char** argv) {
  Summary summary("cilium_tau", biofsi::validation::parse_options(argc, argv));
  const bool quick = summary.quick();
  const std::vector<double> all{1, 2, 4, 8, 16};
  TauStudy study(summary, quick ? std::vector<double>{2, 8} : all, quick ? std::vector<double>{2, 4} : all);
  const std::filesystem::path out = summary.options().out_dir;
  womersley_part(study);
  equilibrium_part(study, quick ? 10 : 20);
  baseline_part(study, 10, out, quick);
  if (!quick) baseline_part(study, 15, out, quick);
  std::filesystem::create_directories(out);
  study.write_table(out / "cilium_tau_table.csv");
  return summary.finish();
}
