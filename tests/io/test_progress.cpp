// The progress line: redrawn at most every 0.5 s on a terminal and ended with a newline,
// whole lines at the log interval in a file, silent when off.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "io/progress.hpp"

namespace biofsi::io {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

TEST(ProgressLine, SilentWithoutAStreamOrWhenOff) {
  ProgressLine none("run", 100, nullptr);
  EXPECT_EQ(none.style(), ProgressStyle::off);
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine progress("run", 100, f, ProgressStyle::off);
    for (std::uint64_t s = 0; s <= 100; ++s) progress.update(s);
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

TEST(ProgressLine, WholeLinesAtTheLogIntervalWhenTheStreamIsAFile) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine progress("case", 100, f, std::nullopt, 0.2);
    EXPECT_EQ(progress.style(), ProgressStyle::log_lines);  // a file is not a terminal
    progress.update(0);
    progress.update(10);  // well under 0.2 s: nothing yet
    EXPECT_EQ(contents(f), "");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    progress.update(50);
    progress.update(51);  // too soon after the last line
    progress.update(100);
  }  // the destructor writes the final line
  const std::string all = contents(f);
  EXPECT_EQ(std::count(all.begin(), all.end(), '\r'), 0) << all;
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 2) << all;
  EXPECT_NE(all.find("case  50.0%  50/100 steps"), std::string::npos) << all;
  EXPECT_NE(all.find("case 100.0%  100/100 steps"), std::string::npos) << all;
  std::fclose(f);
}

TEST(ProgressLine, RedrawsAtMostEveryHalfSecondAndEndsTheLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine progress("channel", 1000, f, ProgressStyle::redraw);
    for (std::uint64_t s = 0; s < 500; ++s) progress.update(s);  // well under 0.5 s: no drawing yet
    EXPECT_EQ(contents(f), "");
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    progress.update(500);
    progress.update(501);  // too soon after the last drawing
    const std::string once = contents(f);
    EXPECT_EQ(std::count(once.begin(), once.end(), '\r'), 1) << once;
    EXPECT_NE(once.find("channel  50.0%  500/1000 steps"), std::string::npos) << once;
    EXPECT_NE(once.find("steps/s  ETA 0:00:0"), std::string::npos) << once;
    progress.update(1000);
    progress.finish();
    progress.finish();  // once only
  }
  const std::string all = contents(f);
  EXPECT_EQ(std::count(all.begin(), all.end(), '\r'), 2) << all;
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 1) << all;
  EXPECT_NE(all.find("100.0%  1000/1000 steps"), std::string::npos) << all;
  EXPECT_EQ(all.back(), '\n');
  std::fclose(f);
}

}  // namespace
}  // namespace biofsi::io
