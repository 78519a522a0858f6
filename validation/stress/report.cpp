#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "io/atomic_file.hpp"

namespace biofsi::stress {

namespace {

std::string number(double v, const char* format = "%.6g") {
  if (std::isnan(v)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string quoted(const std::string& text) {
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void write_csv(const std::filesystem::path& file, const std::vector<SweepRow>& rows) {
  io::write_file_atomically(file, [&](std::ostream& out) {
    out << "flow,collision,tau,mach,status,failed_step,error,wall_seconds,"
           "steps,run_length,shape_error,detail\n";
    for (const auto& [p, r] : rows)
      out << to_string(p.flow) << ',' << p.model.name << ',' << number(p.tau) << ',' << number(p.mach) << ','
          << r.status << ',' << r.failed_step << ',' << number(r.error, "%.6e") << ',' << number(r.seconds, "%.4f")
          << ',' << r.steps << ',' << number(r.run_length, "%.4g") << ',' << number(r.shape_error, "%.6e") << ','
          << quoted(r.detail) << '\n';
  });
}

void print_table(std::ostream& out, const std::vector<SweepRow>& rows) {
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-9s %6s %5s %-8s %11s %11s %9s %8s %9s\n", "flow", "collision", "tau",
                "mach", "status", "failed_step", "error", "steps", "run_len", "wall_s");
  out << line;
  for (const auto& [p, r] : rows) {
    std::snprintf(line, sizeof line, "%-10s %-9s %6.3f %5.2f %-8s %11ld %11.3e %9ld %8.3g %9.3f\n",
                  to_string(p.flow).c_str(), p.model.name.c_str(), p.tau, p.mach, r.status.c_str(), r.failed_step,
                  r.error, r.steps, r.run_length, r.seconds);
    out << line;
  }
}

void print_overview(std::ostream& out, const std::vector<SweepRow>& rows) {
  struct Tally {
    int stable = 0, unstable = 0, errors = 0;
    double min_error = INFINITY, max_error = 0;
  };
  std::map<std::string, Tally> tallies;
  for (const auto& [p, r] : rows) {
    Tally& t = tallies[to_string(p.flow) + " " + p.model.name];
    if (r.status == "stable") {
      ++t.stable;
      t.min_error = std::min(t.min_error, r.error);
      t.max_error = std::max(t.max_error, r.error);
    } else if (r.status == "unstable") {
      ++t.unstable;
    } else {
      ++t.errors;
    }
  }
  char line[256];
  for (const auto& [name, t] : tallies) {
    std::snprintf(line, sizeof line, "%-20s stable %3d  unstable %3d  error %2d  error range %.2e .. %.2e\n",
                  name.c_str(), t.stable, t.unstable, t.errors, t.min_error, t.max_error);
    out << line;
  }
}

}  // namespace biofsi::stress
