#include "boundary/faces.hpp"

#include <stdexcept>

namespace biofsi::boundary {

void check_consistent(const FaceConditions& faces) {
  for (int a = 0; a < 3; ++a) {
    const bool lo = faces[2 * a].type == Type::periodic, hi = faces[2 * a + 1].type == Type::periodic;
    if (lo != hi)
      throw std::invalid_argument("boundary " + to_string(Face(2 * a + (lo ? 1 : 0))) +
                                  " must be periodic because its opposite face is periodic");
  }
}

}  // namespace biofsi::boundary
