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
inline std::vector<std::string> parse_names(const OptionErrors& errors, const std::string& key,
                                            const std::string& text, const std::string& allowed) {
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

// The problems both programs run.
inline std::string parse_problem(const OptionErrors& errors, const std::string& text) {
  return parse_names(errors, "--problem", text, "poiseuille,duct,womersley").front();
}

}  // namespace biofsi::bench
