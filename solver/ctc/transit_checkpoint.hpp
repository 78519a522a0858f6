#pragma once
// The checkpoint of a transit (run.checkpoint_every; `biofsi ctc --resume RUN_FOLDER`):
// <run>/checkpoint/ctc_state.bin, one io/checkpoint_file.hpp file of kind "ctc transit" (its
// format version, a CRC-32 per section, written whole by rename: a kill while writing leaves
// the previous one, and a flipped bit anywhere is refused). Its sections:
//   header   the case's fingerprint, the step, whether the run ended, how far the writers had
//            got (WrittenSoFar: the tables' bytes, the snapshots);
//   system, sampler   the state of transit_state.hpp (none once ended: nothing to continue).
// Binary, in this machine's byte order.
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "ctc/transit_loop.hpp"
#include "ctc/transit_writers.hpp"

namespace biofsi::ctc {

struct CheckpointHeader {
  std::uint64_t fingerprint = 0;  // of the case (checkpoint_fingerprint): another scene's is refused
  long step = 0;
  bool ended = false;  // the run reached its end (transit done or run.max_time)
  WrittenSoFar written;
};

std::filesystem::path checkpoint_file(const std::filesystem::path& run_folder);

// A case's fingerprint from its text (the scene's keys and values): 64-bit FNV-1a.
std::uint64_t checkpoint_fingerprint(std::string_view text);

// Writes the header and, unless it says ended, the state of `system` and `sampler`.
void write_checkpoint(const std::filesystem::path& file, const CheckpointHeader& header, const CtcSystem& system,
                      const TransitSampler& sampler);

// The header, after the whole file verified (io::CheckpointReader: magic, version, kind, every
// section's size and CRC): io::CheckpointError (a std::runtime_error) naming the file and what is wrong.
CheckpointHeader read_checkpoint_header(const std::filesystem::path& file);

// The start of a resumed transit: the checkpoint of `run_folder` (not ended, of the case with
// `fingerprint`) loaded into a system and a sampler built from `parameters`, its outputs checked
// to hold what it counted (check_cut_back). Throws std::runtime_error naming what is wrong; the
// folder is left as it is.
TransitStart resume_start(const CtcParameters& parameters, const std::filesystem::path& run_folder,
                          std::uint64_t fingerprint);

}  // namespace biofsi::ctc
