#pragma once
// A progress line for long runs, e.g.
//   channel  42.0%  42000/100000 steps  1.53e+03 steps/s  ETA 0:00:38
// On a terminal it is redrawn in place with '\r' at most every 0.5 s; written to a file
// (a sweep's per-case log) it is a whole line every log_interval_s instead, so a log shows
// how far a long case is and when it will end. finish() (or the destructor) draws the final
// state and ends the line.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

namespace biofsi::io {

enum class ProgressStyle { off, redraw, log_lines };

class ProgressLine {
public:
  // style: nullopt = redraw on a terminal, log lines otherwise (off without a stream).
  ProgressLine(std::string label, std::uint64_t total_steps, std::FILE* stream = stderr,
               std::optional<ProgressStyle> style = std::nullopt, double log_interval_s = 60.0);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Cheap to call every step: it reads the clock and draws only when 0.5 s (a log line:
  // log_interval_s) have passed since the last drawing (or the start).
  void update(std::uint64_t step);
  void finish();  // draws the last step given and a newline (once)
  ProgressStyle style() const { return style_; }

  static constexpr double redraw_interval_s = 0.5;

private:
  void draw(double now);

  std::string label_;
  std::uint64_t total_;
  std::FILE* stream_;
  ProgressStyle style_;
  double interval_s_;
  bool finished_ = false;
  double start_time_, last_draw_;
  std::optional<std::uint64_t> first_step_;  // steps/s count from here (a resumed run starts > 0)
  std::uint64_t step_ = 0;
  std::size_t last_length_ = 0;
};

}  // namespace biofsi::io
