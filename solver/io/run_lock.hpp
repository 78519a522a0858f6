#pragma once
// The lock of a run folder: one process owns a run folder at a time (a resume while the run
// still runs would append to the files it writes). flock on <folder>/.lock, held for the
// lock's lifetime and released by the kernel when the process dies however it dies, so a
// killed run never leaves a stale lock. The file holds the owner's process id for the message.
#include <filesystem>
#include <stdexcept>

namespace biofsi::io {

// "run folder F is in use by process P": the caller's input (exit 2).
class RunFolderInUse : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class RunLock {
public:
  // Takes the lock without waiting; throws RunFolderInUse when another process holds it, and
  // std::runtime_error when the lock file cannot be made.
  explicit RunLock(const std::filesystem::path& folder);
  RunLock(RunLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RunLock& operator=(RunLock&&) = delete;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();

private:
  int fd_ = -1;
};

}  // namespace biofsi::io
