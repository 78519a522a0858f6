#pragma once
// The archived cold starts of the chapter 4 resolution study (the 4.2 baseline at
// N = 10, 15, 20, tau = 2, the quick profile's run control; made by
// `make reproduce-chapter4-resolution`, archived by `make archive-chapter4-resolution`):
// validation cases compare against them instead of running them again. Paths are relative
// to the repository root (the working directory of make validate and CTest).
#include <filesystem>
#include <map>
#include <string>

#include "cilium/study.hpp"
#include "csv_reader.hpp"

namespace biofsi::validation {

inline std::filesystem::path archived_baseline(int cells_per_length) {
  return std::filesystem::path("reproductions/chapter4/resolution/runs/quick") /
         ("baseline_N" + std::to_string(cells_per_length));
}

// The run control those runs used: the quick profile's (reproductions/sweep.sh), without
// VTK fields or a progress line. A run compared with them must use it too.
inline cilium::StudyControl archived_run_control() {
  cilium::StudyControl control;
  control.min_periods = 3;
  control.max_periods = 30;
  control.periodic_tolerance = 0.02;
  control.fields_per_period = 0;
  control.progress = false;
  return control;
}

// summary.csv of a cilium run (quantity,value; read by name, so either order) as a map.
inline std::map<std::string, double> read_summary(const std::filesystem::path& file) {
  ::io::CSVReader<2, ::io::trim_chars<' '>, ::io::double_quote_escape<',', '"'>> in(file.string());
  in.read_header(::io::ignore_extra_column, "value", "quantity");
  std::map<std::string, double> values;
  double value;
  std::string quantity;
  while (in.read_row(value, quantity)) values[quantity] = value;
  return values;
}

}  // namespace biofsi::validation
