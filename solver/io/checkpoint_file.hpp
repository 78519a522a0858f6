#pragma once
// One checkpoint file, whatever it holds: a header (magic, format version, the kind: which
// program and case wrote it, so a foreign file is refused) and named sections, each with its
// size and CRC-32 (boost/crc.hpp). Written whole by rename (atomic_file.hpp), so a crash
// leaves the previous checkpoint; read only after the whole file verified, so a truncated,
// garbled or foreign checkpoint is refused before anything is restored.
//
//   write_checkpoint(file, "cilium study 10x4x10 cells", {{"progress", [&](std::ostream& o) {...}}, ...});
//   const CheckpointReader in(file);           // verifies every section; CheckpointError if not
//   in.require_kind("cilium study 10x4x10 cells");
//   in.read("progress", [&](std::istream& i) {...});
//
// Layout (little-endian integers): "BIOFSICK", u32 version, u32 kind length, kind, u32 section
// count, then per section u32 name length, name, u64 payload size, payload, u32 CRC-32 of it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace biofsi::io {

// A checkpoint that cannot be used: the message names the file and what is wrong (bad checksum
// in section S, version V not supported, written by kind K, truncated). The caller's input: a
// command refuses it with exit 2 and leaves its run folder as it was.
class CheckpointError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct CheckpointSection {
  std::string name;
  std::function<void(std::ostream&)> write;  // the payload, any binary content
};

inline constexpr std::uint32_t checkpoint_format_version = 1;

// Writes the sections in order; a failed write is an io::WriteError and leaves `file` as it was.
void write_checkpoint(const std::filesystem::path& file, const std::string& kind,
                      const std::vector<CheckpointSection>& sections);

class CheckpointReader {
public:
  // Reads the header and checks every section's size and CRC; throws CheckpointError.
  explicit CheckpointReader(std::filesystem::path file);

  const std::string& kind() const { return kind_; }
  // Throws CheckpointError when the file's kind is not `expected`.
  void require_kind(const std::string& expected) const;
  bool has(const std::string& section) const;
  // Calls read on the section's payload; a missing section, or a reader that does not take
  // exactly the payload, is a CheckpointError.
  void read(const std::string& section, const std::function<void(std::istream&)>& read) const;
  const std::filesystem::path& file() const { return file_; }

private:
  struct Entry {
    std::string name;
    std::uint64_t offset, size;
  };
  [[noreturn]] void fail(const std::string& what) const;

  std::filesystem::path file_;
  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace biofsi::io
