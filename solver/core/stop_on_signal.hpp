#pragma once
// SIGINT and SIGTERM (Ctrl-C, `kill`, a batch system's time limit, GNU timeout, which signals
// the whole process group) ask a run to stop at its next safe point, so that it closes its
// files and its run folder as interrupted instead of dying in the middle of a file. The run
// commands hold one guard from their first line to their last write; further signals while
// the run closes are only counted, never fatal: a second Ctrl-C during the final write must
// not leave a half file or run.json at "running".
#include <csignal>
#include <stdexcept>
#include <string>

namespace biofsi::core {

namespace detail {
inline volatile std::sig_atomic_t stop_requested = 0;
inline volatile std::sig_atomic_t signals_received = 0;
inline volatile std::sig_atomic_t first_signal = 0;
inline int guards = 0;  // nested guards (a command's, then a study's own) share one request
inline void request_stop(int signal) {
  if (stop_requested == 0) first_signal = signal;
  stop_requested = 1;
  signals_received = signals_received + 1;
}
}  // namespace detail

// While alive, SIGINT and SIGTERM only set requested(). The outermost guard clears the request
// and installs the handler; a guard made inside it keeps the request the outer one saw (a
// signal during setup is not lost when the loop's own guard starts). The previous handlers
// come back when the outermost guard ends. SIGXFSZ is ignored meanwhile: a file past the
// size limit then fails its write (EFBIG), which the run reports like a full disk, instead
// of killing it mid-row.
class StopOnSignal {
public:
  StopOnSignal() {
    if (detail::guards++ > 0) return;
    detail::stop_requested = 0;
    detail::signals_received = 0;
    detail::first_signal = 0;
    previous_interrupt_ = std::signal(SIGINT, detail::request_stop);
    previous_terminate_ = std::signal(SIGTERM, detail::request_stop);
    previous_file_size_ = std::signal(SIGXFSZ, SIG_IGN);
    outermost_ = true;
  }
  ~StopOnSignal() {
    --detail::guards;
    if (!outermost_) return;
    std::signal(SIGINT, previous_interrupt_);
    std::signal(SIGTERM, previous_terminate_);
    std::signal(SIGXFSZ, previous_file_size_);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  bool requested() const { return detail::stop_requested != 0; }
  int signals() const { return detail::signals_received; }

private:
  using Handler = void (*)(int);
  Handler previous_interrupt_ = SIG_DFL, previous_terminate_ = SIG_DFL, previous_file_size_ = SIG_DFL;
  bool outermost_ = false;
};

// Thrown by a run that stopped on a signal after it closed what it had written.
class Interrupted : public std::exception {
public:
  explicit Interrupted(std::string what) : what_(std::move(what)) {}
  const char* what() const noexcept override { return what_.c_str(); }

private:
  std::string what_;
};

inline bool stop_requested() { return detail::stop_requested != 0; }

// The name of the signal that asked for the stop ("SIGINT", "SIGTERM").
inline std::string stop_signal_name() { return detail::first_signal == SIGINT ? "SIGINT" : "SIGTERM"; }

// A safe point of a long setup: throws Interrupted("interrupted by SIG... during <where>")
// when a stop was requested, so setup ends before the time loop starts.
inline void stop_point(const std::string& where) {
  if (stop_requested()) throw Interrupted("interrupted by " + stop_signal_name() + " during " + where);
}

}  // namespace biofsi::core
