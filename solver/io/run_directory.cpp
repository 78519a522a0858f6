#include "io/run_directory.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <stdexcept>

#include "core/format.hpp"
#include "io/atomic_file.hpp"
#include "io/scene_values.hpp"
#include "io/write_error.hpp"

namespace biofsi::io {
namespace fs = std::filesystem;
namespace {

std::string local_time(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm parts{};
  localtime_r(&now, &parts);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, format, &parts);
  return buffer;
}

std::string iso_time() { return local_time("%Y-%m-%dT%H:%M:%S%z"); }

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string host_name() {
  char buffer[256] = {};
  if (gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

std::string this_cpu() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  return cpu_model(cpuinfo);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      out += fmt::format("\\u{:04x}", int(c));
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

void check_run_id(const std::string& id) {
  if (id.empty() || id == "." || id == ".." || id.find('/') != std::string::npos)
    throw std::invalid_argument("run id '" + id + "' is not a plain folder name");
}

// Reads back the flat run.json that write_run_json() writes: one
// "field": literal pair per line; literals are kept as JSON text.
std::vector<std::pair<std::string, std::string>> read_run_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot reopen run directory: cannot read " + file.string());
  std::vector<std::pair<std::string, std::string>> fields;
  for (std::string line; std::getline(in, line);) {
    const auto open = line.find('"');
    const auto close = line.find("\":", open + 1);
    if (open == std::string::npos || close == std::string::npos) continue;
    std::string literal = detail::trim(line.substr(close + 2));
    if (!literal.empty() && literal.back() == ',') literal.pop_back();
    fields.emplace_back(line.substr(open + 1, close - open - 1), literal);
  }
  return fields;
}

}  // namespace

RunDirectory::RunDirectory(fs::path root) : root_(std::move(root)), started_(steady_seconds()) {}

RunDirectory::RunDirectory(RunDirectory&& other) noexcept
    : root_(std::move(other.root_)), lock_(std::move(other.lock_)), committed_(other.committed_),
      closed_(other.closed_), active_(other.active_), created_parent_(std::move(other.created_parent_)),
      fields_(std::move(other.fields_)), started_(other.started_), earlier_wall_seconds_(other.earlier_wall_seconds_) {
  other.active_ = false;
}

std::string cpu_model(std::istream& cpuinfo) {
  const std::string key = "model name";
  for (std::string line; std::getline(cpuinfo, line);) {
    const std::size_t colon = line.find(':');
    if (line.compare(0, key.size(), key) != 0 || colon == std::string::npos) continue;
    const std::size_t first = line.find_first_not_of(" \t", colon + 1);
    if (first != std::string::npos) return line.substr(first, line.find_last_not_of(" \t\r") + 1 - first);
  }
  return "unknown";
}

RunDirectory::~RunDirectory() {
  if (!active_) return;
  try {
    if (!committed_) {
      fs::remove_all(root_);
      if (!created_parent_.empty() && fs::is_empty(created_parent_)) fs::remove(created_parent_);
    } else if (!closed_) {
      close(RunOutcome::failed, "ended without close()");
    }
  } catch (...) {
    // A destructor must not throw; the folder is then left as it is.
  }
}

RunDirectory RunDirectory::create(const fs::path& results_root, const Scene& scene, const RunInfo& info,
                                  const std::optional<std::string>& run_id) {
  if (run_id) check_run_id(*run_id);  // before any folder exists
  const fs::path parent = results_root / scene.name();
  const bool parent_existed = fs::exists(parent);
  std::error_code error;
  fs::create_directories(parent, error);
  if (error)
    throw std::invalid_argument("the results folder " + parent.string() + " cannot be created (" + error.message() +
                                ")");
  fs::path root;
  if (run_id) {
    root = parent / *run_id;
    if (!fs::create_directory(root)) throw std::runtime_error("run directory " + root.string() + " already exists");
  } else {
    const std::string stamp = local_time("%Y%m%d-%H%M%S");
    root = parent / stamp;
    for (int suffix = 2; !fs::create_directory(root); ++suffix) root = parent / (stamp + "-" + std::to_string(suffix));
  }
  RunDirectory run(root);  // from here on, a throw removes the folder again
  run.lock_.emplace(root);
  if (!parent_existed) run.created_parent_ = parent;
  run.set("scene", json_string(scene.name()));
  run.set("scene_file", json_string(fs::absolute(scene.file()).string()));
  run.set("run_id", json_string(run.run_id()));
  run.set("git_revision", json_string(info.git_revision));
  run.set("build_type", json_string(info.build_type));
  run.set("host", json_string(host_name()));
  run.set("cpu", json_string(this_cpu()));
  run.set("threads", std::to_string(info.threads > 0 ? info.threads : omp_get_max_threads()));
  run.set("start_time", json_string(iso_time()));
  run.set("status", json_string("running"));
  write_file_atomically(run.path("scene.ini"), [&](std::ostream& out) { scene.write_resolved(out); });
  run.write_run_json();
  return run;
}

RunDirectory RunDirectory::reopen(const fs::path& directory, RunLock lock) {
  if (!fs::is_directory(directory))
    throw std::runtime_error("cannot reopen run directory " + directory.string() + ": no such folder");
  RunDirectory run(directory);
  run.lock_.emplace(std::move(lock));
  run.committed_ = true;
  run.fields_ = read_run_json(run.path("run.json"));
  for (const auto& [field, literal] : run.fields_)
    if (field == "wall_time_s") run.earlier_wall_seconds_ = std::stod(literal);
  run.set("status", json_string("running"));
  run.set("resumed", json_string(iso_time()));
  run.set("resumed_cpu", json_string(this_cpu()));
  run.write_run_json();
  return run;
}

void RunDirectory::set(const std::string& field, const std::string& json_literal) {
  for (auto& [name, literal] : fields_)
    if (name == field) {
      literal = json_literal;
      return;
    }
  fields_.emplace_back(field, json_literal);
}

// By rename, so a crash never leaves half a run.json; on a full disk, where the new copy has
// no room beside the old one, in place (the old one's space takes the new one), so that a
// run that failed for want of space still closes its run.json as failed.
void RunDirectory::write_run_json() const {
  const auto write = [&](std::ostream& out) {
    out << "{\n";
    for (std::size_t i = 0; i < fields_.size(); ++i)
      out << "  " << json_string(fields_[i].first) << ": " << fields_[i].second
          << (i + 1 < fields_.size() ? ",\n" : "\n");
    out << "}\n";
  };
  try {
    write_file_atomically(path("run.json"), write);
  } catch (const WriteError&) {
    std::ofstream out(path("run.json"), std::ios::trunc);
    write(out);
    out.flush();
    if (!out) throw_write_error(path("run.json"));
  }
}

double RunDirectory::wall_seconds() const { return earlier_wall_seconds_ + steady_seconds() - started_; }

void RunDirectory::close(RunOutcome outcome, const std::string& message) {
  if (closed_) throw std::logic_error("run directory " + root_.string() + " closed twice");
  committed_ = true;
  closed_ = true;
  const std::string suffix = message.empty() ? "" : ": " + message;
  const std::string status = outcome == RunOutcome::finished      ? "finished" + suffix
                             : outcome == RunOutcome::unstable    ? "unstable" + suffix
                             : outcome == RunOutcome::interrupted ? "interrupted" + suffix
                                                                  : "failed" + suffix;
  set("status", json_string(status));
  set("end_time", json_string(iso_time()));
  set("wall_time_s", core::shortest_number(wall_seconds()));
  write_run_json();
}

}  // namespace biofsi::io
