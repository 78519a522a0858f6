#pragma once
// The folder a run writes everything into: results/<scene>/<run-id>/.
//
//   auto run = RunDirectory::create("results", scene, {app::git_revision(), BIOFSI_BUILD_TYPE});
//   CsvWriter probes(run.path("probes.csv"), {...});
//   run.commit();                                  // from here on the folder is kept
//   ...
//   run.close(RunOutcome::finished);               // or unstable / failed, with a message
//
// It is created only from a validated Scene, holds scene.ini (the resolved
// scene, see Scene::write_resolved) and run.json (scene, run id, git revision,
// build type, host, CPU model, thread count, start time, status; at close also the end
// time and wall time; a resumed run adds the time and CPU of its resumption). The folder is
// locked (run_lock.hpp) while the RunDirectory lives: a second process on it is refused. Until commit() it is a guard:
// destroyed uncommitted (the run threw before writing anything meaningful) it removes the whole folder.
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/run_lock.hpp"
#include "io/scene.hpp"

namespace biofsi::io {

// Facts about the build and machine that run.json records. The git revision
// and build type are compile-time facts of the program (the app target defines
// app::git_revision() and BIOFSI_BUILD_TYPE), so the caller passes them.
struct RunInfo {
  std::string git_revision = "unknown";
  std::string build_type = "unknown";
  int threads = 0;  // 0: omp_get_max_threads()
};

// The processor's name, the first "model name" line of a /proc/cpuinfo text ("unknown" if
// none): wall times of runs on shared machines compare only on the same CPU.
std::string cpu_model(std::istream& cpuinfo);

// create() throws std::invalid_argument for the caller's input: a run id that is not a plain
// folder name (checked before anything is created) or a results folder that cannot be made.
enum class RunOutcome { finished, unstable, interrupted, failed };  // interrupted: by SIGINT/SIGTERM

class RunDirectory {
public:
  // Creates <results_root>/<scene.name()>/<run_id>/. Without run_id the id is
  // the local start time YYYYmmdd-HHMMSS, with "-2", "-3", ... appended when
  // that folder exists; a given run_id that exists is an error (no overwrite).
  static RunDirectory create(const std::filesystem::path& results_root, const Scene& scene, const RunInfo& info = {},
                             const std::optional<std::string>& run_id = {});

  // Reopens a folder made by create() (for resume), whose lock the caller took first (so it
  // can check the folder's checkpoint before run.json changes). It is committed from the
  // start; run.json gets status "running" and a "resumed" time, and close()
  // adds this invocation's wall time to the earlier ones.
  static RunDirectory reopen(const std::filesystem::path& directory, RunLock lock);

  RunDirectory(RunDirectory&& other) noexcept;
  RunDirectory& operator=(RunDirectory&&) = delete;
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  // Uncommitted: removes the folder. Committed but never closed: records
  // status "failed: ended without close()".
  ~RunDirectory();

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path path(const std::string& name) const { return root_ / name; }
  std::string run_id() const { return root_.filename().string(); }

  void commit() { committed_ = true; }
  bool committed() const { return committed_; }
  // Commits and writes status "finished", "unstable: <message>" or
  // "failed: <message>", end time and wall time to run.json. Closing twice is an error.
  void close(RunOutcome outcome, const std::string& message = "");
  bool closed() const { return closed_; }

private:
  explicit RunDirectory(std::filesystem::path root);
  void set(const std::string& field, const std::string& json_literal);
  void write_run_json() const;
  double wall_seconds() const;

  std::filesystem::path root_;
  std::optional<RunLock> lock_;
  bool committed_ = false, closed_ = false, active_ = true;
  std::filesystem::path created_parent_;                     // the scene folder, if create() made it
  std::vector<std::pair<std::string, std::string>> fields_;  // run.json, in order
  double started_ = 0.0;                                     // steady clock, seconds
  double earlier_wall_seconds_ = 0.0;                        // from the invocations before a reopen
};

}  // namespace biofsi::io
