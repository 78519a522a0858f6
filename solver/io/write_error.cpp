#include "io/write_error.hpp"

#include <cerrno>
#include <cstring>
#include <string>

namespace biofsi::io {

void throw_write_error(const std::filesystem::path& file) { throw_write_error(file, errno); }

void throw_write_error(const std::filesystem::path& file, int error) {
  if (error == ENOSPC || error == EDQUOT) throw WriteError("no space left on device writing " + file.string());
  if (error == EFBIG) throw WriteError("file size limit exceeded writing " + file.string());
  throw WriteError("cannot write " + file.string() +
                   (error != 0 ? " (" + std::string(std::strerror(error)) + ")" : ""));
}

}  // namespace biofsi::io
