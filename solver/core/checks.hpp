#pragma once
// The one range check of every parameter struct's validate(): a value outside its allowed
// range is a std::invalid_argument whose message names the area, the parameter, the value
// and the range, e.g. "ctc: cell.mesh_level = 9 is outside the allowed range [1, 6]".
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

namespace biofsi {

inline void require_in_range(bool ok, std::string_view area, std::string_view name, double value,
                             std::string_view range) {
  if (ok) return;
  throw std::invalid_argument(fmt::format("{}: {} = {:g} is outside the allowed range {}", area, name, value, range));
}

}  // namespace biofsi
