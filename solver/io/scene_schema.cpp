// SceneSchema: key declarations, nearest-key suggestions and the help table.
#include <algorithm>
#include <cctype>
#include <limits>
#include <sstream>

#include "core/format.hpp"
#include "io/scene.hpp"
#include "io/scene_values.hpp"

namespace biofsi::io {
namespace {

// Optimal-string-alignment distance: Levenshtein plus adjacent transpositions,
// so the common typo "tua" for "tau" costs 1.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

bool valid_key_name(const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos) return false;
  return std::all_of(key.begin(), key.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-' || c == '.'; });
}

std::string choices_text(const KeySpec& spec) {
  std::string list;
  for (const auto& c : spec.choices) {
    if (!list.empty()) list += ", ";
    list += c;
  }
  return "one of: " + list;
}

}  // namespace

bool Range::contains(double x) const {
  if (min && (min_inclusive ? x < *min : x <= *min)) return false;
  if (max && (max_inclusive ? x > *max : x >= *max)) return false;
  return true;
}

std::string Range::describe() const {
  std::string text = min ? std::string(min_inclusive ? "[" : "(") : std::string("(");
  text += min ? core::shortest_number(*min) : std::string("-inf");
  text += ", ";
  text += max ? core::shortest_number(*max) : std::string("inf");
  text += max && max_inclusive ? ']' : ')';
  return text;
}

std::string KeySpec::section() const {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

std::string KeySpec::leaf() const {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

SceneSchema& SceneSchema::declare(KeySpec spec) {
  if (!valid_key_name(spec.key)) throw std::logic_error("scene schema: malformed key name '" + spec.key + "'");
  if (index_.count(spec.key)) throw std::logic_error("scene schema: key '" + spec.key + "' declared twice");
  if (spec.type == KeyType::choice && spec.choices.empty())
    throw std::logic_error("scene schema: choice key '" + spec.key + "' has no allowed values");
  if (spec.default_value) {
    // The default must pass the same checks as a value in a file.
    try {
      detail::parse_value(spec, detail::format_value(*spec.default_value));
    } catch (const detail::ValueProblem& p) {
      throw std::logic_error("scene schema: default of key '" + spec.key + "' = '" +
                             detail::format_value(*spec.default_value) + "' " + p.why);
    }
  }
  index_[spec.key] = keys_.size();
  keys_.push_back(std::move(spec));
  return *this;
}

SceneSchema& SceneSchema::real(std::string key, std::optional<double> default_value, std::string unit, std::string help,
                               Range range) {
  std::optional<SceneValue> d;
  if (default_value) d = *default_value;
  return declare({std::move(key), KeyType::real, d, std::move(unit), std::move(help), range, {}});
}

SceneSchema& SceneSchema::integer(std::string key, std::optional<long> default_value, std::string unit,
                                  std::string help, Range range) {
  std::optional<SceneValue> d;
  if (default_value) d = *default_value;
  return declare({std::move(key), KeyType::integer, d, std::move(unit), std::move(help), range, {}});
}

SceneSchema& SceneSchema::text(std::string key, std::optional<std::string> default_value, std::string help) {
  std::optional<SceneValue> d;
  if (default_value) d = *default_value;
  return declare({std::move(key), KeyType::text, d, "", std::move(help), {}, {}});
}

SceneSchema& SceneSchema::flag(std::string key, bool default_value, std::string help) {
  return declare({std::move(key), KeyType::flag, SceneValue(default_value), "", std::move(help), {}, {}});
}

SceneSchema& SceneSchema::choice(std::string key, std::optional<std::string> default_value,
                                 std::vector<std::string> allowed, std::string help) {
  std::optional<SceneValue> d;
  if (default_value) d = *default_value;
  return declare({std::move(key), KeyType::choice, d, "", std::move(help), {}, std::move(allowed)});
}

SceneSchema& SceneSchema::vector3(std::string key, std::optional<std::array<double, 3>> default_value, std::string unit,
                                  std::string help) {
  std::optional<SceneValue> d;
  if (default_value) d = *default_value;
  return declare({std::move(key), KeyType::vector3, d, std::move(unit), std::move(help), {}, {}});
}

const KeySpec* SceneSchema::find(const std::string& key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr : &keys_[it->second];
}

std::optional<std::string> SceneSchema::suggest(const std::string& unknown_key) const {
  // First the right name in the wrong section ("domain.tau" -> "fluid.tau"),
  // if exactly one key has that last component.
  const KeySpec probe{unknown_key, KeyType::text, std::nullopt, "", "", {}, {}};
  const KeySpec* same_leaf = nullptr;
  int same_leaf_count = 0;
  for (const auto& spec : keys_)
    if (spec.leaf() == probe.leaf()) same_leaf = &spec, ++same_leaf_count;
  if (same_leaf_count == 1) return same_leaf->key;
  // Otherwise the key closest in spelling, within max(2, length/3) edits.
  const std::size_t limit = std::max<std::size_t>(2, unknown_key.size() / 3);
  std::size_t best = std::numeric_limits<std::size_t>::max();
  const KeySpec* nearest = nullptr;
  for (const auto& spec : keys_) {
    const std::size_t d = edit_distance(unknown_key, spec.key);
    if (d < best) best = d, nearest = &spec;
  }
  if (nearest && best <= limit) return nearest->key;
  return std::nullopt;
}

std::string SceneSchema::help_text() const {
  const std::vector<std::string> header = {"key", "type", "default", "unit", "allowed", "help"};
  std::vector<std::vector<std::string>> rows = {header};
  for (const auto& spec : keys_) {
    const std::string allowed = spec.type == KeyType::choice ? choices_text(spec)
                                : spec.range.bounded()       ? spec.range.describe()
                                                             : "";
    std::string default_text = spec.default_value ? detail::format_value(*spec.default_value) : "(required)";
    if (default_text.empty()) default_text = "\"\"";  // an empty text, not a missing column
    rows.push_back({spec.key, to_string(spec.type), default_text, spec.unit, allowed, spec.help});
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::ostringstream out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + 2, ' ');
    }
    out << detail::trim(line) << '\n';
  }
  return out.str();
}

}  // namespace biofsi::io
