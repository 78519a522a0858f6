// The checkpoint file (ctc/transit_checkpoint.hpp): its header reads back as written, a flip
// of any byte (header or state) and a file of another length are refused, and resume_start continues a
// saved system at its step only for the case it was written for. The payload's bit-exactness is
// test_transit_state.cpp's; the command line's resume is tests/app/bad_scenes.sh, group ctc_resume.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "ctc/transit_checkpoint.hpp"

using namespace biofsi::ctc;
namespace fs = std::filesystem;

namespace {

// One per test process (CTest runs each test in its own), removed at the end.
struct TemporaryFolder {
  fs::path path = fs::temp_directory_path() / ("biofsi_test_transit_checkpoint_" + std::to_string(::getpid()));
  TemporaryFolder() { fs::create_directories(path); }
  ~TemporaryFolder() { fs::remove_all(path); }
};

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

CheckpointHeader some_header(bool ended) {
  CheckpointHeader h;
  h.fingerprint = checkpoint_fingerprint("name=small\n");
  h.step = 0;
  h.ended = ended;
  h.written.table_bytes = {0, 0, 0};
  h.written.snapshots = 0;
  return h;
}

}  // namespace

TEST(TransitCheckpoint, HeaderReadsBackAndAnyFlippedHeaderByteIsRefused) {
  const TemporaryFolder folder;
  const CtcParameters p = small_straight_case();
  const TransitStart start = TransitStart::fresh(p);
  CheckpointHeader h = some_header(true);
  h.step = 1234;
  h.written.table_bytes = {101, 202, 303};
  h.written.snapshots = 7;
  const fs::path file = folder.path / "ctc_state.bin";
  write_checkpoint(file, h, *start.system, *start.sampler);
  const CheckpointHeader back = read_checkpoint_header(file);
  EXPECT_EQ(back.fingerprint, h.fingerprint);
  EXPECT_EQ(back.step, h.step);
  EXPECT_TRUE(back.ended);
  EXPECT_EQ(back.written.table_bytes, h.written.table_bytes);
  EXPECT_EQ(back.written.snapshots, h.written.snapshots);
  const std::string bytes = bytes_of(file);  // an ended run's file is its header section alone
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::string flipped = bytes;
    flipped[k] = static_cast<char>(flipped[k] ^ 0x10);
    write_bytes(file, flipped);
    EXPECT_THROW(read_checkpoint_header(file), std::runtime_error) << "byte " << k;
  }
}

TEST(TransitCheckpoint, ResumeStartContinuesTheSavedStepOfItsOwnCaseOnly) {
  const TemporaryFolder folder;
  const CtcParameters p = small_straight_case();
  TransitStart first = TransitStart::fresh(p);
  for (int n = 0; n < 5; ++n) first.system->step(), first.sampler->count_step();
  for (const char* table : WrittenSoFar::tables) write_bytes(folder.path / table, "");
  CheckpointHeader h = some_header(false);
  h.step = first.system->step_count();
  const fs::path file = checkpoint_file(folder.path);
  write_checkpoint(file, h, *first.system, *first.sampler);

  const TransitStart resumed = resume_start(p, folder.path, h.fingerprint);
  EXPECT_EQ(resumed.system->step_count(), 5);
  ASSERT_TRUE(resumed.resumed.has_value());
  EXPECT_THROW(resume_start(p, folder.path, h.fingerprint + 1), std::runtime_error);  // another scene's

  const std::string bytes = bytes_of(file);
  for (const std::size_t k : {bytes.size() / 3, bytes.size() / 2, bytes.size() - 5}) {  // in the state
    std::string flipped = bytes;
    flipped[k] = static_cast<char>(flipped[k] ^ 0x01);
    write_bytes(file, flipped);
    EXPECT_THROW(resume_start(p, folder.path, h.fingerprint), std::runtime_error) << "byte " << k;
  }
  write_bytes(file, bytes.substr(0, bytes.size() - 1));
  EXPECT_THROW(read_checkpoint_header(file), std::runtime_error);  // truncated
  write_bytes(file, bytes + '\0');
  EXPECT_THROW(read_checkpoint_header(file), std::runtime_error);  // longer than it counts
}
