#include "io/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace biofsi::io {

void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write) {
  std::filesystem::path temporary = file;
  temporary += ".tmp-" + std::to_string(::getpid());
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + temporary.string());
    write(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
    out.close();
    std::filesystem::rename(temporary, file);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

}  // namespace biofsi::io
