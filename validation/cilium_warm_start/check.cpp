// Validation: the warm start (cilium/warm_start.hpp, `biofsi cilium --from`) reaches the
// periodic state of a cold start from rest, in fewer periods. The cold starts are the
// archived runs of the resolution study (reproductions/chapter4/resolution/runs/quick/
// baseline_N<N>/summary.csv: the 4.2 baseline at tau = 2 under the quick profile's run
// control, made by `make reproduce-chapter4-resolution`), so this case only runs the
// warm chain:
//   quick  N = 5 cold (the source) -> N = 10 warm, against the archived N = 10;
//   full   N = 10 cold -> N = 15 warm -> N = 20 warm, against the archived N = 15, 20.
// Checked per level: every baseline row of the warm run within the periodic tolerance
// (2 %, relative) of the cold run's (two runs that each pass the periodicity test at
// tolerance eps differ by O(eps) in every measure of their recorded cycle), and the warm
// run periodic in fewer periods than the cold one. The reference channel of the archived
// runs was the full box, equal to the column of today's runs to round-off
// (tests/cilium/test_channel.cpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "archived_run.hpp"
#include "cilium/study.hpp"
#include "summary.hpp"

namespace {

namespace cilium = biofsi::cilium;
using biofsi::validation::Summary;

const double kPeriodicTolerance = biofsi::validation::archived_run_control().periodic_tolerance;
const char* const kRows[] = {"max_tip_deflection_over_L",    "min_tip_deflection_over_L", "mean_height_over_L",
                             "phase_lag_tip_deflection_deg", "wss_decrease_percent",      "max_basal_angle_deg"};

cilium::StudyResult run(int n, const std::filesystem::path& dir, std::optional<cilium::StudyControl::WarmStart> from) {
  cilium::Resolution r;
  r.cells_per_length = n;
  r.tau = 2.0;
  cilium::StudyControl control = biofsi::validation::archived_run_control();
  control.warm_start = std::move(from);
  std::filesystem::create_directories(dir);
  const auto result = cilium::run_study(cilium::PhysicalParameters{}, r, control, dir);
  std::printf("  N = %d %s: %d periods (%s), %.0f s\n", n, control.warm_start ? "warm" : "cold", result.periods,
              result.periodic ? "periodic" : "NOT periodic", result.seconds);
  std::fflush(stdout);
  return result;
}

void compare(Summary& summary, int n, const cilium::StudyResult& warm) {
  const auto cold = biofsi::validation::read_summary(biofsi::validation::archived_baseline(n) / "summary.csv");
  const std::string at = "N=" + std::to_string(n) + " warm vs cold: ";
  for (const char* row : kRows) {
    const double c = cold.at(row), w = warm.values.at(row);
    summary.error_row(at + row + " (relative)", w, c, std::abs(w - c) / std::abs(c), kPeriodicTolerance, warm.seconds);
  }
  summary.info_row(at + "periods cold (archived)", cold.at("periods"));
  summary.error_row(at + "periods warm, fewer than cold (error = warm - cold + 1 <= 0)", warm.periods,
                    cold.at("periods"), warm.periods - cold.at("periods") + 1, 0, warm.seconds);
  summary.error_row(at + "warm run periodic (1 = yes)", warm.periodic, 1, warm.periodic ? 0 : 1, 0);
}

// out/N<n>: the run folder of one level.
std::filesystem::path level_dir(const std::filesystem::path& out, int n) {
  return out / std::string("N").append(std::to_string(n));
}

}  // namespace

int main(int argc, char** argv) {
  Summary summary("cilium_warm_start", biofsi::validation::parse_options(argc, argv));
  const std::filesystem::path out = std::filesystem::path(summary.options().out_dir) / "cilium_warm_start";
  const int first = summary.quick() ? 5 : 10;
  run(first, level_dir(out, first), std::nullopt);
  int previous = first;
  const std::vector<int> levels = summary.quick() ? std::vector<int>{10} : std::vector<int>{15, 20};
  for (int n : levels) {
    cilium::Resolution source;
    source.cells_per_length = previous;
    source.tau = 2.0;
    const auto warm =
        run(n, level_dir(out, n), cilium::StudyControl::WarmStart{source, level_dir(out, previous) / "checkpoint"});
    compare(summary, n, warm);
    previous = n;
  }
  return summary.finish();
}
