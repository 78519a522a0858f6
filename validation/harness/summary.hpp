#pragma once
// The validation harness: every case in validation/<case>/ is one executable
// that compares biofsi against something it did not produce (an analytic
// solution, a reference-data file, a conservation law, a convergence order)
// and reports one row per checked quantity:
//   case,quantity,value,reference,error,tolerance,order,wall_seconds,status
// Usage of a case executable:  validate_<case> [--quick] [--out DIR]
//   --quick  the reduced version run by `make test` (CTest label "quick")
//   --out    folder for <case>.csv (default results/validation)
// status is PASS, FAIL or INFO. An INFO row is a measured number with no
// pass/fail meaning (a run time, a parameter, an open gap): it never counts as
// a pass, so a table of INFO rows cannot read as a validated case.
// The executable exits non-zero when any row fails.
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.hpp"

namespace biofsi::validation {

enum class Status { pass, fail, info };

// The word written to the status column; summarize_validation reads it back.
constexpr std::array<core::Named<Status>, 3> enum_table(Status) {
  return {{{Status::pass, "PASS"}, {Status::fail, "FAIL"}, {Status::info, "INFO"}}};
}
std::string status_name(Status s);
// Inverse of status_name; nullopt for any other word (a malformed table).
std::optional<Status> parse_status(const std::string& word);

struct Row {
  std::string quantity;
  double value = NAN;
  double reference = NAN;
  double error = NAN;      // the measure compared with the tolerance
  double tolerance = NAN;  // pass when error <= tolerance (or order >= tolerance, see below)
  double order = NAN;      // observed convergence order where the row is a convergence row
  double wall_seconds = NAN;
  Status status = Status::fail;
};

struct Options {
  bool quick = false;
  std::string out_dir = "results/validation";
};

// Parses --quick and --out; unknown arguments end the program with a message.
Options parse_options(int argc, char** argv);

class Summary {
public:
  explicit Summary(std::string case_name, Options options);
  const Options& options() const { return options_; }
  bool quick() const { return options_.quick; }

  // An error row: passes when error <= tolerance.
  void error_row(const std::string& quantity, double value, double reference, double error, double tolerance,
                 double wall_seconds = NAN);
  // A convergence row: passes when the observed order >= the threshold.
  void order_row(const std::string& quantity, double order, double threshold, double wall_seconds = NAN);
  // An informative row (a measured number with no pass/fail meaning): INFO.
  void info_row(const std::string& quantity, double value, double wall_seconds = NAN);
  // An informative error: a measured deviation from a reference that no tolerance
  // holds (e.g. one point of a convergence series whose order row is the check). INFO,
  // with the reference and error columns filled so error-against-time plots keep it.
  void info_error_row(const std::string& quantity, double value, double reference, double error,
                      double wall_seconds = NAN);

  // Writes <out>/<case>.csv, prints the rows as a table and the pass / fail /
  // info counts; returns the exit code (1 when any row failed, else 0).
  int finish() const;

private:
  std::string case_name_;
  Options options_;
  std::vector<Row> rows_;
};

// Least-squares slope of log(error) against log(h): the observed order of
// convergence over a resolution series (h = grid spacing, any unit).
double observed_order(const std::vector<double>& h, const std::vector<double>& error);

// Wall clock for the time column.
class Stopwatch {
public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace biofsi::validation
