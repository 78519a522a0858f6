#pragma once
// Scenes: the INI files that describe one run.
//
// A scene file is read with Boost.Program_options (parse_config_file), so
// sections become key prefixes:
//
//     name = channel            # top-level key "name"
//     [domain]
//     nx = 64                   # key "domain.nx"
//     [boundary.zmin]
//     type = bounce_back        # key "boundary.zmin.type"
//
// Every key a program accepts is declared once in a SceneSchema, with its type,
// default (or "required"), unit, help text and allowed range or choices; the
// sections exist implicitly through the keys. Scene::load validates the whole
// file against the schema and the "key=value" overrides given by --set, so a
// Scene that exists is complete and valid. Every problem is a SceneError whose
// message is one line naming the file (or the override), the key, the value and
// what is allowed, e.g.
//
//     scene channel.ini: key 'fluid.tau' = '0.4' is out of range: allowed (0.5, inf)
//     scene channel.ini: unknown key 'fluid.tua' (did you mean 'fluid.tau'?)
//     --set fluid.tau=0.4: key 'fluid.tau' = '0.4' is out of range: allowed (0.5, inf)
//
// Syntax notes (those of Boost's config parser): '#' starts a comment anywhere
// on a line, so text values cannot contain '#'; leading and trailing blanks of
// keys and values are dropped.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/enum_names.hpp"

namespace biofsi::io {

// An interval of allowed values for real and integer keys; unbounded by default.
struct Range {
  std::optional<double> min, max;
  bool min_inclusive = true, max_inclusive = true;

  static Range at_least(double x) { return {x, std::nullopt, true, true}; }       // [x, inf)
  static Range greater_than(double x) { return {x, std::nullopt, false, true}; }  // (x, inf)
  static Range at_most(double x) { return {std::nullopt, x, true, true}; }        // (-inf, x]
  static Range less_than(double x) { return {std::nullopt, x, true, false}; }     // (-inf, x)
  static Range between(double a, double b) { return {a, b, true, true}; }         // [a, b]
  static Range positive() { return greater_than(0.0); }                           // (0, inf)

  bool bounded() const { return min.has_value() || max.has_value(); }
  bool contains(double x) const;
  std::string describe() const;  // "(0.5, inf)", "[1, 64]", ...
};

enum class KeyType { real, integer, text, flag, choice, vector3 };
constexpr std::array<core::Named<KeyType>, 6> enum_table(KeyType) {
  return {{{KeyType::real, "real"},
           {KeyType::integer, "integer"},
           {KeyType::text, "text"},
           {KeyType::flag, "flag"},
           {KeyType::choice, "choice"},
           {KeyType::vector3, "vector3"}}};
}
using core::to_string;

// A resolved value; a choice is held as its std::string.
using SceneValue = std::variant<double, long, std::string, bool, std::array<double, 3>>;

// One declared key.
struct KeySpec {
  std::string key;
  KeyType type;
  std::optional<SceneValue> default_value;  // nullopt: the key is required
  std::string unit;                         // "" for dimensionless / not applicable
  std::string help;
  Range range;                       // real and integer keys
  std::vector<std::string> choices;  // choice keys

  std::string section() const;  // "boundary.zmin" for "boundary.zmin.type", "" for "name"
  std::string leaf() const;     // "type"
};

// The registry of every key a program accepts. Declaring a key twice, a
// malformed key name, or a default outside its own range is a programming
// error (std::logic_error), reported at declaration.
class SceneSchema {
public:
  SceneSchema& real(std::string key, std::optional<double> default_value, std::string unit, std::string help,
                    Range range = {});
  SceneSchema& integer(std::string key, std::optional<long> default_value, std::string unit, std::string help,
                       Range range = {});
  SceneSchema& text(std::string key, std::optional<std::string> default_value, std::string help);
  SceneSchema& flag(std::string key, bool default_value, std::string help);
  SceneSchema& choice(std::string key, std::optional<std::string> default_value, std::vector<std::string> allowed,
                      std::string help);
  // A choice among the names of an enumeration (core/enum_names.hpp): its one table gives
  // the allowed names, so the schema and the parser (Scene::choice_of) cannot disagree.
  template <class E>
  SceneSchema& choice_of(std::string key, E default_value, std::string help) {
    return choice(std::move(key), core::to_string(default_value), core::names_of<E>(), std::move(help));
  }
  // Written "a, b, c" or "a b c".
  SceneSchema& vector3(std::string key, std::optional<std::array<double, 3>> default_value, std::string unit,
                       std::string help);

  const std::vector<KeySpec>& keys() const { return keys_; }  // in declaration order
  const KeySpec* find(const std::string& key) const;          // nullptr if undeclared
  // The declared key nearest to an unknown one (edit distance), if any is close.
  std::optional<std::string> suggest(const std::string& unknown_key) const;
  // A table of every key: key, type, default, unit, range or choices, help.
  std::string help_text() const;

private:
  SceneSchema& declare(KeySpec spec);
  std::vector<KeySpec> keys_;
  std::map<std::string, std::size_t> index_;
};

class SceneError : public std::runtime_error {
public:
  explicit SceneError(const std::string& message) : std::runtime_error(message) {}
};

// A validated scene: every declared key has a value (given or default).
// The typed accessors throw std::logic_error for an undeclared key or one of
// another type: that is a bug in the caller, not in the scene file.
class Scene {
public:
  static Scene load(const SceneSchema& schema, const std::filesystem::path& file,
                    const std::vector<std::string>& overrides = {});

  double real(const std::string& key) const;
  long integer(const std::string& key) const;
  std::string text(const std::string& key) const;
  bool flag(const std::string& key) const;
  std::string choice(const std::string& key) const;
  template <class E>
  E choice_of(const std::string& key) const {
    return core::from_string<E>(choice(key), key);
  }
  std::array<double, 3> vector3(const std::string& key) const;

  bool given(const std::string& key) const;              // set in the file or by --set (not a default)
  std::string value_text(const std::string& key) const;  // canonical text, as write_resolved writes it

  const std::filesystem::path& file() const { return file_; }
  std::string name() const { return file_.stem().string(); }
  const SceneSchema& schema() const { return schema_; }

  // Every key with its resolved value, as an INI file that loads back to the
  // same values (then all of them count as given); a trailing comment marks
  // the defaults and the --set overrides.
  void write_resolved(std::ostream& out) const;

  // For cross-key checks done by the caller, in the same one-line format:
  //   "<file or --set>: key 'K' = 'V' <why>", e.g. why = "exceeds domain.nx = 64".
  [[noreturn]] void fail(const std::string& key, const std::string& why) const;

private:
  enum class Origin { default_value, file, override };
  struct Entry {
    SceneValue value;
    std::string text;
    Origin origin;
    std::string override_text;  // the "key=value" given to --set
  };
  Scene(SceneSchema schema, std::filesystem::path file) : schema_(std::move(schema)), file_(std::move(file)) {}
  const Entry& entry(const std::string& key, KeyType type) const;
  std::string origin_prefix(const Entry& e) const;

  SceneSchema schema_;
  std::filesystem::path file_;
  std::map<std::string, Entry> entries_;

  friend class SceneLoader;
};

}  // namespace biofsi::io
