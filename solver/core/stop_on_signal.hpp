#pragma once
// SIGINT and SIGTERM (Ctrl-C, `kill`, a batch system's time limit) ask a long run to stop at
// the end of its current step, so that it writes its summary and closes its run folder as
// interrupted instead of dying in the middle of a file. A second signal kills as usual.
#include <csignal>
#include <stdexcept>
#include <string>

namespace biofsi::core {

namespace detail {
inline volatile std::sig_atomic_t stop_requested = 0;
inline void request_stop(int signal) {
  stop_requested = 1;
  std::signal(signal, SIG_DFL);  // the next one of the same kind is fatal
}
}  // namespace detail

// While alive, the first SIGINT or SIGTERM only sets requested(); the previous handlers come
// back on destruction.
class StopOnSignal {
public:
  StopOnSignal() {
    detail::stop_requested = 0;
    previous_interrupt_ = std::signal(SIGINT, detail::request_stop);
    previous_terminate_ = std::signal(SIGTERM, detail::request_stop);
  }
  ~StopOnSignal() {
    std::signal(SIGINT, previous_interrupt_);
    std::signal(SIGTERM, previous_terminate_);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  bool requested() const { return detail::stop_requested != 0; }

private:
  using Handler = void (*)(int);
  Handler previous_interrupt_, previous_terminate_;
};

// Thrown by a study after it wrote its outputs up to the interruption.
class Interrupted : public std::exception {
public:
  explicit Interrupted(std::string what) : what_(std::move(what)) {}
  const char* what() const noexcept override { return what_.c_str(); }

private:
  std::string what_;
};

}  // namespace biofsi::core
