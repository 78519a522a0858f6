// DPD throughput: 81 000 particles at number density 3 in a periodic 30^3 box, a = 25,
// gamma = 4.5, kBT = 1, r_c = 1, dt = 0.01, s = 1/2 (the thesis weight). Prints
//   code,particles,threads,particle_steps_per_s
// with the median of several timed repeats after a warm-up, at 1 and 2 threads.
// Usage: biofsi_bench_dpd [--out FILE] [--steps N] [--repeats R] [--exponent S] [--skin D]
//                         [--threads T (only this count)]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "dpd/initial_state.hpp"
#include "dpd/simulation.hpp"

namespace {

struct Options {
  std::string out;
  long steps = 200;
  int repeats = 5;
  double exponent = 0.5;
  double skin = 0.3;
  std::vector<int> threads{1, 2};
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument("missing value after " + a);
      return argv[++i];
    };
    if (a == "--out")
      o.out = value();
    else if (a == "--steps")
      o.steps = std::stol(value());
    else if (a == "--repeats")
      o.repeats = std::stoi(value());
    else if (a == "--exponent")
      o.exponent = std::stod(value());
    else if (a == "--skin")
      o.skin = std::stod(value());
    else if (a == "--threads")
      o.threads = {std::stoi(value())};
    else
      throw std::invalid_argument("unknown argument " + a);
  }
  return o;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);  // all threads of the process
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Timing {
  double wall, cpu;
};

Timing time_steps(biofsi::dpd::Simulation& sim, long steps) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  sim.run(steps);
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), cpu_seconds() - c0};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biofsi::dpd;
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "biofsi_bench_dpd: " << e.what() << '\n';
    return 2;
  }
  Parameters p;
  p.weight_exponent = o.exponent;
  p.skin = o.skin;
  const Box box(Vec3(30, 30, 30));
  Simulation sim(box, p, random_fluid(box, 3.0, p.kBT, p.mass, 7));
  std::ostringstream csv;
  csv << "code,particles,threads,particle_steps_per_s\n";
  for (int threads : o.threads) {
    omp_set_num_threads(threads);
    sim.run(o.steps);  // warm-up: relaxes the random start, fills caches and lists
    std::vector<double> rate, per_cpu_second;
    const long builds = sim.neighbour_list_builds();
    const double work = double(sim.particles().size()) * o.steps;
    for (int r = 0; r < o.repeats; ++r) {
      const Timing t = time_steps(sim, o.steps);
      rate.push_back(work / t.wall);
      per_cpu_second.push_back(work / t.cpu);
    }
    // The CPU-time rate shows what a core delivers when the machine is shared: the wall
    // rate is the benchmark's number.
    std::fprintf(stderr,
                 "threads %d: median %.3g (min %.3g, max %.3g) particle-steps/s wall; "
                 "%.3g per CPU-second; %.1f steps per list build\n",
                 threads, median(rate), *std::min_element(rate.begin(), rate.end()),
                 *std::max_element(rate.begin(), rate.end()), median(per_cpu_second),
                 double(o.steps * o.repeats) / (sim.neighbour_list_builds() - builds));
    csv << "biofsi," << sim.particles().size() << ',' << threads << ',' << median(rate) << '\n';
  }
  if (o.out.empty()) {
    std::cout << csv.str();
  } else {
    std::ofstream(o.out) << csv.str();
  }
  return 0;
}
