#pragma once
// A study's checkpoint (StudyControl::resume): out/checkpoint/study.ckpt, one checkpoint file
// (io/checkpoint_file.hpp: checksummed sections, written by rename) with where the study
// stands ("progress") and both channels' states ("cilium.*", "reference.*": CiliumChannel::save).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cilium/study_channels.hpp"

namespace biofsi::cilium {

// Where a study stands after a whole cycle: cycles done, samples taken, that cycle's tip
// trajectory (for the next periodicity test) and its change from the cycle before (whether
// the study had ended periodic), kept in full precision.
struct StudyProgress {
  int periods = 0;
  long sample = 0;
  double change = INFINITY;
  std::vector<double> deflection;
};

// The checkpoint file in a checkpoint folder.
std::filesystem::path checkpoint_file(const std::filesystem::path& dir);
// The kind a study's checkpoint carries: the lattice of its case and whether it has the
// reference channel, so that the checkpoint of another case is refused before it is read.
std::string checkpoint_kind(const LatticeSetup& setup, bool reference);

// Writes the state after a whole cycle into `dir` (one file, atomically).
void save_checkpoint(const std::filesystem::path& dir, const StudyChannels& channels, const StudyProgress& now);
// Verifies the whole checkpoint in `dir` against `kind` and returns where it stands; throws
// io::CheckpointError naming the file and what is wrong. Nothing is restored.
StudyProgress read_progress(const std::filesystem::path& dir, const std::string& kind);
// Verifies it and loads it into channels built for the same case (io::CheckpointError).
StudyProgress load_checkpoint(const std::filesystem::path& dir, StudyChannels& channels);

// Keeps the header of series.csv and its whole rows of the cycles before `cycles` (column 0 =
// cycle): a row cut by a kill or a full disk, and the rows after the checkpoint, go.
void truncate_series(const std::filesystem::path& file, int cycles);

}  // namespace biofsi::cilium
