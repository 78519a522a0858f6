#include "io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

namespace biofsi::io {
namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string clock_text(double seconds) {
  const auto s = static_cast<long long>(seconds + 0.5);
  return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

ProgressStyle default_style(std::FILE* stream) {
  if (stream == nullptr) return ProgressStyle::off;
  return isatty(fileno(stream)) ? ProgressStyle::redraw : ProgressStyle::log_lines;
}

}  // namespace

ProgressLine::ProgressLine(std::string label, std::uint64_t total_steps, std::FILE* stream,
                           std::optional<ProgressStyle> style, double log_interval_s)
    : label_(std::move(label)), total_(total_steps), stream_(stream),
      style_(stream ? style.value_or(default_style(stream)) : ProgressStyle::off),
      interval_s_(style_ == ProgressStyle::log_lines ? log_interval_s : redraw_interval_s), start_time_(now_seconds()),
      last_draw_(start_time_) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(std::uint64_t step) {
  if (style_ == ProgressStyle::off || finished_) return;
  if (!first_step_) first_step_ = step, start_time_ = now_seconds();
  step_ = step;
  const double now = now_seconds();
  if (now - last_draw_ >= interval_s_) draw(now);
}

void ProgressLine::finish() {
  if (style_ == ProgressStyle::off || finished_) return;
  finished_ = true;
  draw(now_seconds());
  if (style_ == ProgressStyle::redraw) std::fputc('\n', stream_);
  std::fflush(stream_);
}

void ProgressLine::draw(double now) {
  last_draw_ = now;
  const double elapsed = now - start_time_;
  const double done = static_cast<double>(step_ - first_step_.value_or(step_));
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double percent = total_ ? 100.0 * static_cast<double>(step_) / static_cast<double>(total_) : 100.0;
  const std::string eta = rate > 0 && step_ < total_ ? clock_text(static_cast<double>(total_ - step_) / rate) : "-";
  const std::string line =
      fmt::format("{} {:>5.1f}%  {}/{} steps  {:.3g} steps/s  ETA {}", label_, percent, step_, total_, rate, eta);
  const std::size_t shown = line.size();
  if (style_ == ProgressStyle::log_lines) {
    fmt::print(stream_, "{}\n", line);
    std::fflush(stream_);
    return;
  }
  // Blanks over the rest of a longer previous line.
  fmt::print(stream_, "\r{}{}", line, std::string(last_length_ > shown ? last_length_ - shown : 0, ' '));
  std::fflush(stream_);
  last_length_ = shown;
}

}  // namespace biofsi::io
