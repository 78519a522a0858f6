#include "summary.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>

namespace biofsi::validation {

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--quick") {
      o.quick = true;
    } else if (a == "--out" && i + 1 < argc) {
      o.out_dir = argv[++i];
    } else {
      std::cerr << argv[0] << ": unknown argument '" << a << "' (allowed: --quick, --out DIR)\n";
      std::exit(2);
    }
  }
  return o;
}

std::string status_name(Status s) { return core::to_string(s); }

std::optional<Status> parse_status(const std::string& word) {
  for (const auto& entry : core::table_of<Status>())
    if (entry.name == word) return entry.value;
  return std::nullopt;
}

Summary::Summary(std::string case_name, Options options)
    : case_name_(std::move(case_name)), options_(std::move(options)) {}

void Summary::error_row(const std::string& quantity, double value, double reference, double error, double tolerance,
                        double wall_seconds) {
  Row r{quantity, value, reference, error, tolerance, NAN, wall_seconds, Status::fail};
  if (std::isfinite(error) && error <= tolerance) r.status = Status::pass;
  rows_.push_back(r);
}

void Summary::order_row(const std::string& quantity, double order, double threshold, double wall_seconds) {
  Row r{quantity, order, threshold, NAN, threshold, order, wall_seconds, Status::fail};
  if (std::isfinite(order) && order >= threshold) r.status = Status::pass;
  rows_.push_back(r);
}

void Summary::info_row(const std::string& quantity, double value, double wall_seconds) {
  rows_.push_back(Row{quantity, value, NAN, NAN, NAN, NAN, wall_seconds, Status::info});
}

void Summary::info_error_row(const std::string& quantity, double value, double reference, double error,
                             double wall_seconds) {
  rows_.push_back(Row{quantity, value, reference, error, NAN, NAN, wall_seconds, Status::info});
}

static std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A quantity name is one CSV field: commas would shift the columns.
static std::string csv_field(std::string s) {
  for (char& ch : s)
    if (ch == ',') ch = ';';
  return s;
}

int Summary::finish() const {
  std::filesystem::create_directories(options_.out_dir);
  const auto path = std::filesystem::path(options_.out_dir) / (case_name_ + ".csv");
  std::ofstream csv(path);
  csv << "case,quantity,value,reference,error,tolerance,order,wall_seconds,status\n";
  int count[3] = {0, 0, 0};  // indexed by Status
  for (const auto& r : rows_) {
    csv << case_name_ << ',' << csv_field(r.quantity) << ',' << num(r.value) << ',' << num(r.reference) << ','
        << num(r.error) << ',' << num(r.tolerance) << ',' << num(r.order) << ',' << num(r.wall_seconds) << ','
        << status_name(r.status) << '\n';
    ++count[static_cast<int>(r.status)];
  }
  std::printf("%-22s %-44s %12s %12s %10s %10s %7s %9s %s\n", "case", "quantity", "value", "reference", "error",
              "tolerance", "order", "wall[s]", "status");
  for (const auto& r : rows_)
    std::printf("%-22s %-44s %12s %12s %10s %10s %7s %9s %s\n", case_name_.c_str(), r.quantity.c_str(),
                num(r.value).c_str(), num(r.reference).c_str(), num(r.error).c_str(), num(r.tolerance).c_str(),
                num(r.order).c_str(), num(r.wall_seconds).c_str(), status_name(r.status).c_str());
  const int failed = count[static_cast<int>(Status::fail)];
  std::printf("\n%s: %d pass, %d fail, %d info -> %s\n", case_name_.c_str(), count[static_cast<int>(Status::pass)],
              failed, count[static_cast<int>(Status::info)], path.c_str());
  return failed ? 1 : 0;
}

double observed_order(const std::vector<double>& h, const std::vector<double>& error) {
  const std::size_t n = h.size();
  if (n < 2 || error.size() != n) return NAN;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = std::log(h[i]), y = std::log(error[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace biofsi::validation
