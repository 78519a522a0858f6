#pragma once
// Command-line lists of the accuracy-cost benchmark's two programs (accuracy.cpp and
// palabos/accuracy.cpp): header only, so the Palabos side needs none of biofsi's libraries.
// Bad input ends the program with one line naming key, value and allowed range, exit 2.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace biofsi::bench {

struct OptionErrors {
  const char* program;
  bool print;  // false on the MPI ranks other than the first: one line in all
  [[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& allowed) const {
    if (print)
      std::fprintf(stderr, "%s: %s = %s is out of range; allowed: %s\n", program, key.c_str(), value.c_str(),
                   allowed.c_str());
    std::exit(2);
  }
};

// A comma list of numbers, each in [lo, hi].
inline std::vector<double> parse_numbers(const OptionErrors& errors, const std::string& key, const std::string& text,
                                         double lo, double hi) {
  std::vector<double> items;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(v >= lo && v <= hi))
      errors.bad(key, item, std::to_string(lo) + " .. " + std::to_string(hi));
    items.push_back(v);
  }
  if (items.empty()) errors.bad(key, text, "a comma list");
  return items;
}

// A comma list of names, each one of `allowed` (itself a comma list).
inline std::vector<std::string> parse_names(const OptionErrors& errors, const std::string& key, const std::string& text,
                                            const std::string& allowed) {
  std::vector<std::string> items;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (("," + allowed + ",").find("," + item + ",") == std::string::npos || item.empty())
      errors.bad(key, item, allowed);
    items.push_back(item);
  }
  if (items.empty()) errors.bad(key, text, allowed);
  return items;
}

// What both programs sweep over.
struct Sweep {
  std::string problem;
  std::vector<std::string> models;
  std::vector<double> taus{0.6, 0.9, 1.5, 3.0};
  std::vector<int> sizes{8, 16, 32};
  double tolerance = 1e-9;  // of the steady criterion
};

// Parses one of the sweep's options (models: the program's comma list of model names);
// returns false when `key` is not one of them.
inline bool parse_sweep_option(const OptionErrors& errors, const std::string& key, const std::string& value,
                               const std::string& models, Sweep& sweep) {
  if (key == "--problem") {
    sweep.problem = parse_names(errors, key, value, "poiseuille,duct,womersley").front();
  } else if (key == "--models") {
    sweep.models = parse_names(errors, key, value, models);
  } else if (key == "--taus") {
    sweep.taus = parse_numbers(errors, key, value, 0.51, 10);
  } else if (key == "--sizes") {
    sweep.sizes.clear();
    for (double v : parse_numbers(errors, key, value, 4, 512)) sweep.sizes.push_back(int(v));
  } else if (key == "--tolerance") {
    sweep.tolerance = parse_numbers(errors, key, value, 1e-15, 1e-3).front();
  } else {
    return false;
  }
  return true;
}

}  // namespace biofsi::bench
