// `make stress`: where does the lattice Boltzmann fluid
// stay stable, and how accurate is it there? A sweep over the relaxation time
// tau (0.501 .. 5), the Mach number Ma = u_max / c_s (0.01 .. 0.3) and the
// collision model (BGK; MRT with the thesis rates, after eq. 23; MRT with the
// "magic" s_q of Lambda = 3/16) on a forced channel and a decaying shear wave
// (flows.hpp). Every point runs under find_instability scans and ends
// normally, stable or not; the map goes to OUT/stability.csv and
// paper-figures/stability_map.py draws it.
//
// Usage: biofsi_stress [--quick] [OUT]      (OUT defaults to results/stress)
// The points run in parallel, one point per worker thread, longest first;
// OMP_NUM_THREADS (default: all cores) sets the number of workers. Each
// domain is far below the fluid's own OpenMP threshold, so the fluid runs
// single-threaded inside a worker. The workers are std::threads, not an
// OpenMP team: the fluid's (serialised) parallel region per step costs about
// twice as much nested inside an OpenMP team as at a thread's top level.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <numeric>
#include <thread>

#include <boost/program_options.hpp>
#include <omp.h>

#include "report.hpp"

using namespace biofsi::stress;
namespace po = boost::program_options;

namespace {

struct Options {
  bool quick = false;
  std::filesystem::path out_dir = "results/stress";
};

Options parse(int argc, char** argv) {
  Options o;
  std::string out;
  po::options_description named("biofsi_stress [--quick] [OUT]");
  named.add_options()("help,h", "this text")("quick", po::bool_switch(&o.quick),
                                             "3 tau x 3 Mach subset, shorter runs (< 60 s)")(
      "out", po::value(&out)->default_value("results/stress"), "output folder");
  po::positional_options_description positional;
  positional.add("out", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(named).positional(positional).run(), vm);
  if (vm.count("help")) {
    std::cout << named << "\n";
    std::exit(0);
  }
  po::notify(vm);
  o.out_dir = out;
  return o;
}

// Longest points first, so that no thread is left with a long one at the end.
std::vector<std::size_t> longest_first(const std::vector<SweepPoint>& points, const SweepLimits& limits) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return planned_cell_updates(points[a], limits) > planned_cell_updates(points[b], limits);
  });
  return order;
}

std::vector<SweepRow> run_sweep(const Grid& grid, int workers) {
  const auto points = expand(grid);
  const auto order = longest_first(points, grid.limits);
  std::vector<SweepRow> rows(points.size());
  std::atomic<std::size_t> next{0};
  std::mutex progress;
  std::size_t done = 0;
  auto work = [&] {
    while (true) {
      const std::size_t k = next++;
      if (k >= order.size()) return;
      const std::size_t i = order[k];
      rows[i] = {points[i], run_point(points[i], grid.limits)};
      const std::lock_guard<std::mutex> lock(progress);
      std::fprintf(stderr, "[%3zu/%zu] %-10s %-9s tau=%-6g Ma=%-5g %-8s %.2f s\n", ++done, points.size(),
                   to_string(points[i].flow).c_str(), points[i].model.name.c_str(), points[i].tau, points[i].mach,
                   rows[i].result.status.c_str(), rows[i].result.seconds);
    }
  };
  std::vector<std::jthread> pool;
  for (int t = 0; t < workers; ++t) pool.emplace_back(work);
  pool.clear();  // joins the workers
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = parse(argc, argv);
  } catch (const po::error& e) {
    std::cerr << "biofsi_stress: " << e.what() << " (usage: biofsi_stress [--quick] [OUT])\n";
    return 2;
  }
  const Grid grid = options.quick ? quick_grid() : full_grid();
  std::filesystem::create_directories(options.out_dir);
  const int workers = std::max(1, omp_get_max_threads());
  std::fprintf(stderr, "stress sweep: %zu points on %d threads%s\n", expand(grid).size(), workers,
               options.quick ? " (quick)" : "");

  const auto start = std::chrono::steady_clock::now();
  const auto rows = run_sweep(grid, workers);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const auto csv = options.out_dir / "stability.csv";
  write_csv(csv, rows);
  print_table(std::cout, rows);
  std::cout << "\n";
  print_overview(std::cout, rows);
  std::printf("\n%zu points in %.1f s wall on %d threads -> %s\n", rows.size(), seconds, workers, csv.c_str());
  // A point that threw is a bug in the program, not a property of the scheme.
  const bool any_error =
      std::any_of(rows.begin(), rows.end(), [](const SweepRow& r) { return r.result.status == "error"; });
  return any_error ? 1 : 0;
}
