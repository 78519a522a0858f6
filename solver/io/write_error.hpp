#pragma once
// A write that failed while a run was writing its outputs: a full disk, a file past the size
// limit or another I/O error. The run closes its folder as failed with this message (exit 1,
// README's failure contract), which names the file and, for a full disk, says so.
#include <filesystem>
#include <stdexcept>

namespace biofsi::io {

class WriteError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Throws WriteError for `file` from the errno the failed write left (`error`): "no space left
// on device writing FILE", "file size limit exceeded writing FILE" or "cannot write FILE (why)".
[[noreturn]] void throw_write_error(const std::filesystem::path& file, int error);
[[noreturn]] void throw_write_error(const std::filesystem::path& file);  // with errno as it is

}  // namespace biofsi::io
