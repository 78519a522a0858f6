#include "io/scene_values.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/format.hpp"

namespace biofsi::io::detail {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// from_chars over the whole string (a leading '+' allowed); nullopt otherwise.
template <class T>
std::optional<T> parse_whole(const std::string& text) {
  std::string_view s = text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  T value{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

std::optional<double> parse_real(const std::string& text) {
  const auto x = parse_whole<double>(text);
  if (!x || !std::isfinite(*x)) return std::nullopt;  // nan and inf are never meant
  return x;
}

void check_range(const KeySpec& spec, double x) {
  if (!spec.range.contains(x)) throw ValueProblem{"is out of range: allowed " + spec.range.describe()};
}

std::array<double, 3> parse_vector3(const std::string& text) {
  // "a, b, c" (exactly two commas) or "a b c" (blank separated).
  std::vector<std::string> parts;
  if (text.find(',') != std::string::npos) {
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ',');) parts.push_back(trim(part));
    if (!text.empty() && text.back() == ',') parts.push_back("");
  } else {
    std::istringstream in(text);
    for (std::string part; in >> part;) parts.push_back(part);
  }
  const ValueProblem bad{"is not a 3-vector (expected 'x, y, z' or 'x y z')"};
  if (parts.size() != 3) throw bad;
  std::array<double, 3> v{};
  for (int i = 0; i < 3; ++i) {
    const auto x = parse_real(parts[i]);
    if (!x) throw bad;
    v[i] = *x;
  }
  return v;
}

bool parse_flag(const std::string& text) {
  const std::string t = lower(text);
  if (t == "true" || t == "yes" || t == "on" || t == "1") return true;
  if (t == "false" || t == "no" || t == "off" || t == "0") return false;
  throw ValueProblem{"is not a flag (expected true/false, yes/no, on/off or 1/0)"};
}

std::string parse_choice(const KeySpec& spec, const std::string& text) {
  if (std::find(spec.choices.begin(), spec.choices.end(), text) != spec.choices.end()) return text;
  std::string list;
  for (const auto& c : spec.choices) {
    if (!list.empty()) list += ", ";
    list += c;
  }
  throw ValueProblem{"is not one of: " + list};
}

}  // namespace

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

SceneValue parse_value(const KeySpec& spec, const std::string& text) {
  switch (spec.type) {
  case KeyType::real: {
    const auto x = parse_real(text);
    if (!x) throw ValueProblem{"is not a real number: allowed " + spec.range.describe()};
    check_range(spec, *x);
    return *x;
  }
  case KeyType::integer: {
    const auto n = parse_whole<long>(text);
    if (!n) throw ValueProblem{"is not an integer: allowed " + spec.range.describe()};
    check_range(spec, static_cast<double>(*n));
    return *n;
  }
  case KeyType::text:
    // '#' would start a comment when the resolved scene is read back.
    if (text.find_first_of("#\n") != std::string::npos) throw ValueProblem{"cannot contain '#' or a line break"};
    return text;
  case KeyType::flag:
    return parse_flag(text);
  case KeyType::choice:
    return parse_choice(spec, text);
  case KeyType::vector3:
    return parse_vector3(text);
  }
  throw ValueProblem{"has an undeclared type"};
}

std::string format_value(const SceneValue& value) {
  struct Formatter {
    std::string operator()(double x) const { return core::shortest_number(x); }
    std::string operator()(long n) const { return std::to_string(n); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::array<double, 3>& v) const {
      return core::shortest_number(v[0]) + ", " + core::shortest_number(v[1]) + ", " + core::shortest_number(v[2]);
    }
  };
  return std::visit(Formatter{}, value);
}

}  // namespace biofsi::io::detail
