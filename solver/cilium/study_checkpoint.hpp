#pragma once
// A study's checkpoint (StudyControl::resume): out/checkpoint/ holds both channels' states
// (cilium.*, reference.*: CiliumChannel::save) and study.txt, where the study stands.
#include <filesystem>
#include <vector>

#include "cilium/study_channels.hpp"

namespace biofsi::cilium {

// Where a study stands after a whole cycle: cycles done, samples taken, and that cycle's
// tip trajectory (for the next periodicity test), kept in full precision.
struct StudyProgress {
  int periods = 0;
  long sample = 0;
  std::vector<double> deflection;
};

// Writes the state after a whole cycle into `dir` (each file atomically).
void save_checkpoint(const std::filesystem::path& dir, const StudyChannels& channels, const StudyProgress& now);
// Loads it into channels built for the same case; throws std::runtime_error naming the file.
StudyProgress load_checkpoint(const std::filesystem::path& dir, StudyChannels& channels);

// Keeps the header of series.csv and the rows of the cycles before `cycles` (column 0 = cycle).
void truncate_series(const std::filesystem::path& file, int cycles);

}  // namespace biofsi::cilium
