// The checkpoint container: what is written reads back section by section, and a flipped
// bit, a cut, another kind or another format version is refused before anything is read.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "io/checkpoint_file.hpp"
#include "test_support.hpp"

namespace biofsi::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

void write_example(const fs::path& file) {
  write_checkpoint(file, "example 3x4x5",
                   {{"numbers", [](std::ostream& out) { out << "1 2 3"; }},
                    {"empty", [](std::ostream&) {}},
                    {"big", [](std::ostream& out) { out << std::string(100000, 'x'); }}});
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void set_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

std::string refusal(const fs::path& file) {
  try {
    const CheckpointReader reader(file);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CheckpointFile, SectionsReadBackInFull) {
  TempDir dir;
  const fs::path file = dir.path() / "state.ckpt";
  write_example(file);
  const CheckpointReader reader(file);
  EXPECT_EQ(reader.kind(), "example 3x4x5");
  EXPECT_NO_THROW(reader.require_kind("example 3x4x5"));
  EXPECT_TRUE(reader.has("empty"));
  int a = 0, b = 0, c = 0;
  reader.read("numbers", [&](std::istream& in) { in >> a >> b >> c; });
  EXPECT_EQ(a + b + c, 6);
  std::string big(100000, '\0');
  reader.read("big", [&](std::istream& in) { in.read(big.data(), std::streamsize(big.size())); });
  EXPECT_EQ(big, std::string(100000, 'x'));
  EXPECT_THROW(reader.read("numbers", [](std::istream& in) { in.get(); }), CheckpointError);  // not the whole payload
  EXPECT_THROW(reader.read("missing", [](std::istream&) {}), CheckpointError);
}

TEST(CheckpointFile, ABitFlipIsABadChecksumNamingTheSection) {
  TempDir dir;
  const fs::path file = dir.path() / "state.ckpt";
  write_example(file);
  std::string bytes = bytes_of(file);
  bytes[bytes.size() - 5000] ^= 0x10;  // inside "big"
  set_bytes(file, bytes);
  EXPECT_NE(refusal(file).find("bad checksum in section 'big'"), std::string::npos) << refusal(file);
}

TEST(CheckpointFile, ACutFileIsTruncated) {
  TempDir dir;
  const fs::path file = dir.path() / "state.ckpt";
  write_example(file);
  const std::string bytes = bytes_of(file);
  for (const std::size_t keep : {std::size_t(0), std::size_t(5), std::size_t(30), bytes.size() - 1}) {
    set_bytes(file, bytes.substr(0, keep));
    const std::string why = refusal(file);
    EXPECT_TRUE(why.find("truncated") != std::string::npos || why.find("not a biofsi checkpoint") != std::string::npos)
        << keep << ": " << why;
  }
  set_bytes(file, bytes + "extra");
  EXPECT_NE(refusal(file).find("5 bytes after the last section"), std::string::npos);
}

TEST(CheckpointFile, AnotherKindOrVersionIsRefused) {
  TempDir dir;
  const fs::path file = dir.path() / "state.ckpt";
  write_example(file);
  try {
    CheckpointReader(file).require_kind("example 9x9x9");
    ADD_FAILURE() << "another kind was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("written by 'example 3x4x5'"), std::string::npos) << e.what();
  }
  std::string bytes = bytes_of(file);
  bytes[8] = 7;  // the version's low byte
  set_bytes(file, bytes);
  EXPECT_NE(refusal(file).find("format version 7 not supported"), std::string::npos) << refusal(file);
}

}  // namespace
}  // namespace biofsi::io
