// biofsi_bench_stream: STREAM-style memory bandwidth, the roofline of `make bench`
// (the performance model that validation/bench/run.sh prints).
//   copy : a[i] = b[i]            counted as 16 B per element (8 read + 8 written)
//   triad: a[i] = b[i] + s c[i]   counted as 24 B per element (16 read + 8 written)
//   update: c[i] = 2 c[i] - 2     counted as 16 B per element (8 read + 8 written back)
// Bytes follow the STREAM convention: only the explicit loads and stores count,
// not the write-allocate (read-for-ownership) load of a[i] that ordinary stores
// cause, so copy and triad really move 24 and 32 B per element. The in-place
// update has no write-allocate (every line it stores was just loaded), like the
// LBM's AA pattern (304 B per cell update = 19 doubles read and written back in
// place): `make bench` divides by the update bandwidth, the roofline of an
// in-place kernel; against copy's counted bytes an AA kernel could reach 1.5.
// Usage: biofsi_bench_stream [--threads T] [--elements N] [--repeats R] [--statistic median|best]
// Prints (no header): <kernel>,<threads>,<GB/s> for copy, triad, update; details on stderr.
#include <boost/program_options.hpp>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Options {
  int threads = 1;
  std::ptrdiff_t elements = 80'000'000;  // 3 arrays x 640 MB: far beyond any cache
  int repeats = 10;
  std::string statistic = "median";  // "median" on a shared machine; "best" is STREAM's choice
};

std::string out_of_range(const std::string& name, double value, const std::string& allowed) {
  std::ostringstream message;
  message << "--" << name << " = " << value << " is out of range; allowed: " << allowed;
  return message.str();
}

void check_ranges(const Options& options) {
  if (options.threads < 1 || options.threads > 1024) {
    throw std::invalid_argument(out_of_range("threads", options.threads, "1..1024"));
  }
  if (options.elements < 1'000'000) {
    throw std::invalid_argument(out_of_range("elements", options.elements, ">= 1e6"));
  }
  if (options.repeats < 1) throw std::invalid_argument(out_of_range("repeats", options.repeats, ">= 1"));
  if (options.statistic != "median" && options.statistic != "best") {
    throw std::invalid_argument("--statistic = " + options.statistic + "; allowed: median, best");
  }
}

// Returns false when --help was asked for.
bool parse_options(int argc, char** argv, Options& options) {
  namespace po = boost::program_options;
  po::options_description description("biofsi_bench_stream options");
  auto add = description.add_options();
  add("help", "this text");
  add("threads", po::value(&options.threads)->default_value(options.threads), "OpenMP threads");
  add("elements", po::value(&options.elements)->default_value(options.elements), "doubles per array (three arrays)");
  add("repeats", po::value(&options.repeats)->default_value(options.repeats), "timed repetitions");
  add("statistic", po::value(&options.statistic)->default_value(options.statistic),
      "median or best of the repetitions");
  po::variables_map values;
  po::store(po::parse_command_line(argc, argv, description), values);
  po::notify(values);
  if (values.count("help")) {
    std::cout << description;
    return false;
  }
  check_ranges(options);
  return true;
}

double b_value(std::ptrdiff_t i) { return 1.0 + static_cast<double>(i % 7); }
constexpr double c_value = 2.0;
constexpr double triad_scalar = 3.0;

// Arrays allocated without initialisation, then first touched by the threads that
// will stream them (static schedule in both), so pages land next to those threads.
struct Arrays {
  explicit Arrays(std::ptrdiff_t n)
      : size(n), a(std::make_unique_for_overwrite<double[]>(n)), b(std::make_unique_for_overwrite<double[]>(n)),
        c(std::make_unique_for_overwrite<double[]>(n)) {
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      a[i] = 0.0;
      b[i] = b_value(i);
      c[i] = c_value;
    }
  }
  std::ptrdiff_t size;
  std::unique_ptr<double[]> a, b, c;
};

void copy(Arrays& x) {
  double* __restrict a = x.a.get();
  const double* __restrict b = x.b.get();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < x.size; ++i) a[i] = b[i];
}

void triad(Arrays& x) {
  double* __restrict a = x.a.get();
  const double* __restrict b = x.b.get();
  const double* __restrict c = x.c.get();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < x.size; ++i) a[i] = b[i] + triad_scalar * c[i];
}

// In place: c = 2 stays 2 (the fixed point), whatever the number of runs.
void update(Arrays& x) {
  double* __restrict c = x.c.get();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < x.size; ++i) c[i] = 2.0 * c[i] - c_value;
}

double copy_expected(std::ptrdiff_t i) { return b_value(i); }
double triad_expected(std::ptrdiff_t i) { return b_value(i) + triad_scalar * c_value; }

double update_expected(std::ptrdiff_t) { return c_value; }

struct Kernel {
  std::string name;
  void (*run)(Arrays&);
  double (*expected)(std::ptrdiff_t);  // the written array's element i after the runs
  double bytes_per_element;
  bool writes_c = false;  // the array written: c (update) or a
};

// Largest deviation of the written array from expected(i): proves the timed
// loops ran and wrote what they should.
double max_deviation(const Arrays& x, const Kernel& kernel) {
  const double* written = kernel.writes_c ? x.c.get() : x.a.get();
  double deviation = 0.0;
#pragma omp parallel for schedule(static) reduction(max : deviation)
  for (std::ptrdiff_t i = 0; i < x.size; ++i) {
    deviation = std::max(deviation, std::abs(written[i] - kernel.expected(i)));
  }
  return deviation;
}

std::vector<double> time_kernel(const Kernel& kernel, Arrays& arrays, int repeats) {
  kernel.run(arrays);  // untimed: faults nothing new, but warms TLBs and the thread pool
  std::vector<double> gbs;
  for (int r = 0; r < repeats; ++r) {
    const double start = omp_get_wtime();
    kernel.run(arrays);
    const double seconds = omp_get_wtime() - start;
    gbs.push_back(kernel.bytes_per_element * static_cast<double>(arrays.size) / seconds / 1e9);
  }
  return gbs;
}

double pick(std::vector<double> values, const std::string& statistic) {
  std::sort(values.begin(), values.end());
  if (statistic == "best") return values.back();
  const std::size_t half = values.size() / 2;
  return values.size() % 2 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

int run(const Options& options) {
  omp_set_num_threads(options.threads);
  Arrays arrays(options.elements);
  const std::vector<Kernel> kernels{{"copy", copy, copy_expected, 16.0},
                                    {"triad", triad, triad_expected, 24.0},
                                    {"update", update, update_expected, 16.0, true}};
  for (const Kernel& kernel : kernels) {
    const std::vector<double> gbs = time_kernel(kernel, arrays, options.repeats);
    const double deviation = max_deviation(arrays, kernel);
    if (deviation != 0.0) {
      std::cerr << "biofsi_bench_stream: " << kernel.name << " wrote wrong values (max deviation " << deviation
                << ")\n";
      return 1;
    }
    const auto [slowest, fastest] = std::minmax_element(gbs.begin(), gbs.end());
    std::cout << kernel.name << "," << options.threads << "," << pick(gbs, options.statistic) << "\n";
    std::cerr << "# " << kernel.name << " threads=" << options.threads << " n=" << options.elements << ": GB/s median "
              << pick(gbs, "median") << " best " << *fastest << " worst " << *slowest << " over " << gbs.size()
              << " repetitions (" << kernel.bytes_per_element << " B/element"
              << (kernel.writes_c ? ", in place" : ", write-allocate not counted") << ")\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    if (!parse_options(argc, argv, options)) return 0;
  } catch (const std::exception& error) {
    std::cerr << "biofsi_bench_stream: " << error.what() << "\n";
    return 2;
  }
  return run(options);
}
