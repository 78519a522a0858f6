#pragma once
// Plain values as their bytes on a binary stream, for the checkpoints (io/checkpoint_file.hpp
// sections): a double read back is the same double, bit for bit. In this machine's byte order:
// a checkpoint continues a run on the machine and build kind that wrote it.
#include <istream>
#include <ostream>
#include <stdexcept>
#include <type_traits>

namespace biofsi::core {

template <class T>
void put_binary(std::ostream& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

// Throws std::runtime_error when the stream ends before the value does.
template <class T>
T get_binary(std::istream& in) {
  static_assert(std::is_trivially_copyable_v<T>);
  T value{};
  if (!in.read(reinterpret_cast<char*>(&value), sizeof value)) throw std::runtime_error("the stream ends early");
  return value;
}

}  // namespace biofsi::core
