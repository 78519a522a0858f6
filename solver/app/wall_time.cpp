#include "app/wall_time.hpp"

#include <chrono>

#include <fmt/format.h>
#include <omp.h>

namespace biofsi::app {

double measure_steps_per_second(const std::function<void()>& step, double budget) {
  using clock = std::chrono::steady_clock;
  step();
  const auto start = clock::now();
  double seconds = 0;
  long calls = 0;
  while (calls < 3 || seconds < budget) {
    step();
    ++calls;
    seconds = std::chrono::duration<double>(clock::now() - start).count();
  }
  return double(calls) / seconds;
}

std::string duration_text(double seconds) {
  if (seconds < 1) return "under 1 s";
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.0f} min", seconds / 60);
  if (seconds < 2 * 86400) return fmt::format("{:.2g} h", seconds / 3600);
  return fmt::format("{:.2g} days", seconds / 86400);
}

std::string wall_time_estimate(double work, double rate, const std::string& unit, const std::string& what) {
  return fmt::format("about {} ({:.3g} {}/s measured now: {}, {} threads)", duration_text(work / rate), rate, unit,
                     what, omp_get_max_threads());
}

}  // namespace biofsi::app
