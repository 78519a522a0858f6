// The study's stop rule (PeriodicStop), its periodicity measure and the cut of series.csv on a
// resume: the pieces of cilium/study.hpp that need no channel to test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "cilium/study_checkpoint.hpp"
#include "cilium/study_loop.hpp"
#include "cilium/study_summary.hpp"

namespace biofsi::cilium {
namespace {

TEST(StudyLoop, PeriodicStopCheckpointsEveryCycleAndEndsOnPeriodicityOrTheLastCycle) {
  std::vector<int> saved;
  PeriodicStop stop(3, 5, 0.01, [&](const StudyProgress& now) { saved.push_back(now.periods); });
  StudyProgress now;
  now.periods = 1;
  EXPECT_FALSE(stop.end_of_cycle(now, INFINITY));
  now.periods = 2;
  EXPECT_FALSE(stop.end_of_cycle(now, 0.001));  // periodic, but before min_periods
  now.periods = 3;
  EXPECT_FALSE(stop.end_of_cycle(now, 0.01));  // not below the tolerance
  now.periods = 4;
  EXPECT_EQ(stop.end_of_cycle(now, 0.009), StudyEnd::periodic);
  now.periods = 5;
  EXPECT_EQ(stop.end_of_cycle(now, 0.5), StudyEnd::max_periods);
  EXPECT_EQ(saved, (std::vector<int>{1, 2, 3, 4, 5}));
}

TEST(StudyLoop, CycleChangeIsTheLargestDifferenceOverTheAmplitude) {
  EXPECT_DOUBLE_EQ(cycle_change({0.1, -0.2, 0.3}, {0.1, -0.25, 0.4}), 0.1 / 0.4);
  EXPECT_EQ(cycle_change({1, 2}, {0, 0}), 0);  // no amplitude: no change measured
}

TEST(StudyCheckpoint, TruncateSeriesKeepsTheHeaderAndTheCheckpointedCycles) {
  const auto file = std::filesystem::temp_directory_path() / "biofsi_test_truncate_series.csv";
  std::ofstream(file) << "cycle,t\n0,0.1\n0,0.2\n1,1.1\n2,2.1\n";
  truncate_series(file, 2);
  std::stringstream kept;
  kept << std::ifstream(file).rdbuf();
  EXPECT_EQ(kept.str(), "cycle,t\n0,0.1\n0,0.2\n1,1.1\n");
  std::filesystem::remove(file);
}

// A row cut by a kill or a full disk (no line break) goes, even within the checkpointed cycles.
TEST(StudyCheckpoint, TruncateSeriesDropsARowCutMidway) {
  const auto file = std::filesystem::temp_directory_path() / "biofsi_test_truncate_half_row.csv";
  std::ofstream(file) << "cycle,t\n0,0.1\n0,0.2\n1,1.";
  truncate_series(file, 2);
  std::stringstream kept;
  kept << std::ifstream(file).rdbuf();
  EXPECT_EQ(kept.str(), "cycle,t\n0,0.1\n0,0.2\n");
  std::filesystem::remove(file);
}

TEST(StudyLoop, StudyEndIsThePolicysRule) {
  EXPECT_EQ(study_end(1, INFINITY, 1, 2, 0.01), std::nullopt);
  EXPECT_EQ(study_end(2, INFINITY, 1, 2, 0.01), StudyEnd::max_periods);
  EXPECT_EQ(study_end(2, 0.001, 1, 8, 0.01), StudyEnd::periodic);
  EXPECT_EQ(study_end(2, 0.001, 3, 8, 0.01), std::nullopt);  // periodic only after min_periods
}

}  // namespace
}  // namespace biofsi::cilium
