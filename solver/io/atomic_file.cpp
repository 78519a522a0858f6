#include "io/atomic_file.hpp"

#include <unistd.h>

#include <fstream>

#include "io/write_error.hpp"

namespace biofsi::io {

void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write) {
  std::filesystem::path temporary = file;
  temporary += ".tmp-" + std::to_string(::getpid());
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw_write_error(temporary);  // a full disk may refuse even the new file
    write(out);
    out.flush();
    if (!out) throw_write_error(file);
    out.close();
    if (!out) throw_write_error(file);
    std::filesystem::rename(temporary, file);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

}  // namespace biofsi::io
