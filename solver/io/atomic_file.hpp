#pragma once
// Writing a whole file so that a crash never leaves a half-written one: the
// content goes to a temporary name in the same folder, which is then renamed
// over the target (rename is atomic within one file system).
#include <filesystem>
#include <functional>
#include <ostream>

namespace biofsi::io {

// Calls write(stream) on a binary stream for "<file>.tmp-<pid>", then renames
// it to `file`. If write throws or the stream fails, the temporary is removed,
// `file` is left as it was, and the error propagates (io::WriteError
// naming the file for a stream failure: write_error.hpp).
void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write);

}  // namespace biofsi::io
