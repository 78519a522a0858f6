// Scene: loading a scene file with Boost.Program_options, the --set overrides,
// typed access and the resolved copy written into a run directory.
#include "io/scene.hpp"

#include <boost/program_options.hpp>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "io/scene_values.hpp"

namespace po = boost::program_options;

namespace biofsi::io {

// Builds a Scene from the file's options and the overrides, one check at a time.
class SceneLoader {
public:
  SceneLoader(const SceneSchema& schema, const std::filesystem::path& file)
      : scene_(schema, file), file_prefix_("scene " + file.string()) {}

  Scene run(const std::vector<std::string>& overrides) {
    read_file();
    for (const auto& o : overrides) read_override(o);
    for (const auto& spec : scene_.schema_.keys()) resolve(spec);
    return std::move(scene_);
  }

private:
  struct Raw {
    std::string text;
    Scene::Origin origin;
    std::string override_text;
  };

  [[noreturn]] void fail(const std::string& prefix, const std::string& what) const {
    throw SceneError(prefix + ": " + what);
  }

  std::string unknown_key_message(const std::string& key) const {
    const auto near = scene_.schema_.suggest(key);
    return "unknown key '" + key + "'" + (near ? " (did you mean '" + *near + "'?)" : "");
  }

  void read_file() {
    if (std::filesystem::is_directory(scene_.file_)) fail(file_prefix_, "is a folder, not a scene file");
    std::ifstream file(scene_.file_);
    if (!file) fail(file_prefix_, "cannot open the file");
    text_.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    // A UTF-8 byte order mark (some editors write one) is no part of the first line.
    if (text_.rfind(utf8_bom, 0) == 0) text_.erase(0, utf8_bom.size());
    std::istringstream in(text_);
    // Every key is declared as a string: the typed checks are ours, so that the
    // messages name the key, the value and the allowed range.
    po::options_description description;
    for (const auto& spec : scene_.schema_.keys())
      description.add_options()(spec.key.c_str(), po::value<std::string>(), spec.help.c_str());
    po::parsed_options parsed(&description);
    try {
      parsed = po::parse_config_file(in, description, /*allow_unregistered=*/true);
    } catch (const po::invalid_config_file_syntax& e) {
      fail(file_prefix_, malformed_line_message(e.tokens()));
    } catch (const po::error& e) {
      fail(file_prefix_, e.what());
    }
    for (const auto& option : parsed.options) {
      const std::string& key = option.string_key;
      const std::string value = option.value.empty() ? "" : option.value.front();
      if (option.unregistered) fail(file_prefix_, unknown_key_message(key));
      const auto [it, inserted] = raw_.try_emplace(key, Raw{value, Scene::Origin::file, ""});
      if (!inserted)
        fail(file_prefix_, "duplicate key '" + key + "' (first '" + it->second.text + "', again '" + value + "')");
    }
  }

  // Boost reports the offending text only; find its line number for the message.
  std::string malformed_line_message(const std::string& text) const {
    std::istringstream in(text_);
    int number = 0;
    for (std::string line; std::getline(in, line);) {
      ++number;
      if (detail::trim(line.substr(0, line.find('#'))) == text) break;
    }
    return "malformed line " + std::to_string(number) + " '" + text + "' (expected 'key = value' or '[section]')";
  }

  void read_override(const std::string& assignment) {
    const std::string prefix = "--set " + assignment;
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || detail::trim(assignment.substr(0, eq)).empty()) fail(prefix, "expected key=value");
    const std::string key = detail::trim(assignment.substr(0, eq));
    const std::string value = detail::trim(assignment.substr(eq + 1));
    if (!scene_.schema_.find(key)) fail(prefix, unknown_key_message(key));
    if (!overridden_.insert(key).second) fail(prefix, "key '" + key + "' is set twice by --set");
    raw_[key] = Raw{value, Scene::Origin::override, assignment};
  }

  void resolve(const KeySpec& spec) {
    const auto it = raw_.find(spec.key);
    if (it == raw_.end()) {
      if (!spec.default_value) fail(file_prefix_, missing_key_message(spec));
      const SceneValue& v = *spec.default_value;
      scene_.entries_[spec.key] = {v, detail::format_value(v), Scene::Origin::default_value, ""};
      return;
    }
    const Raw& raw = it->second;
    const std::string prefix = raw.origin == Scene::Origin::file ? file_prefix_ : "--set " + raw.override_text;
    try {
      const SceneValue v = detail::parse_value(spec, raw.text);
      scene_.entries_[spec.key] = {v, detail::format_value(v), raw.origin, raw.override_text};
    } catch (const detail::ValueProblem& p) {
      fail(prefix, "key '" + spec.key + "' = '" + raw.text + "' " + p.why);
    }
  }

  static std::string missing_key_message(const KeySpec& spec) {
    std::string what = to_string(spec.type);
    if (!spec.unit.empty()) what += ", " + spec.unit;
    return "missing required key '" + spec.key + "' (" + what + ": " + spec.help + ")";
  }

  static constexpr std::string_view utf8_bom = "\xEF\xBB\xBF";
  Scene scene_;
  std::string file_prefix_;
  std::string text_;  // the file's contents, without a byte order mark
  std::map<std::string, Raw> raw_;
  std::set<std::string> overridden_;
};

Scene Scene::load(const SceneSchema& schema, const std::filesystem::path& file,
                  const std::vector<std::string>& overrides) {
  return SceneLoader(schema, file).run(overrides);
}

const Scene::Entry& Scene::entry(const std::string& key, KeyType type) const {
  const KeySpec* spec = schema_.find(key);
  if (!spec) throw std::logic_error("scene: key '" + key + "' is not declared in the schema");
  if (spec->type != type)
    throw std::logic_error("scene: key '" + key + "' is a " + to_string(spec->type) + ", read as a " + to_string(type));
  return entries_.at(key);
}

double Scene::real(const std::string& key) const { return std::get<double>(entry(key, KeyType::real).value); }
long Scene::integer(const std::string& key) const { return std::get<long>(entry(key, KeyType::integer).value); }
std::string Scene::text(const std::string& key) const { return std::get<std::string>(entry(key, KeyType::text).value); }
bool Scene::flag(const std::string& key) const { return std::get<bool>(entry(key, KeyType::flag).value); }
std::string Scene::choice(const std::string& key) const {
  return std::get<std::string>(entry(key, KeyType::choice).value);
}
std::array<double, 3> Scene::vector3(const std::string& key) const {
  return std::get<std::array<double, 3>>(entry(key, KeyType::vector3).value);
}

bool Scene::given(const std::string& key) const {
  if (!schema_.find(key)) throw std::logic_error("scene: key '" + key + "' is not declared in the schema");
  return entries_.at(key).origin != Origin::default_value;
}

std::string Scene::value_text(const std::string& key) const {
  if (!schema_.find(key)) throw std::logic_error("scene: key '" + key + "' is not declared in the schema");
  return entries_.at(key).text;
}

std::string Scene::origin_prefix(const Entry& e) const {
  return e.origin == Origin::override ? "--set " + e.override_text : "scene " + file_.string();
}

void Scene::fail(const std::string& key, const std::string& why) const {
  if (!schema_.find(key)) throw std::logic_error("scene: key '" + key + "' is not declared in the schema");
  const Entry& e = entries_.at(key);
  const std::string note = e.origin == Origin::default_value ? " (default)" : "";
  throw SceneError(origin_prefix(e) + ": key '" + key + "' = '" + e.text + "'" + note + " " + why);
}

void Scene::write_resolved(std::ostream& out) const {
  out << "# biofsi scene '" << name() << "', resolved from " << file_.string() << "\n"
      << "# Every key is written; '# default' marks values not set in the file or by --set.\n";
  // Top-level keys first: after a [section] line INI has no way back to the top.
  std::vector<std::string> sections = {""};
  for (const auto& spec : schema_.keys())
    if (std::find(sections.begin(), sections.end(), spec.section()) == sections.end())
      sections.push_back(spec.section());
  for (const auto& section : sections) {
    if (!section.empty()) out << "\n[" << section << "]\n";
    for (const auto& spec : schema_.keys()) {
      if (spec.section() != section) continue;
      const Entry& e = entries_.at(spec.key);
      out << spec.leaf() << " = " << e.text;
      if (e.origin == Origin::default_value) out << "  # default";
      if (e.origin == Origin::override) out << "  # --set";
      out << "\n";
    }
  }
}

}  // namespace biofsi::io
