#pragma once
// Text <-> typed value conversion for scene keys (used by scene.cpp and
// scene_schema.cpp; not part of the public API).
#include <string>

#include "io/scene.hpp"

namespace biofsi::io::detail {

// Why a text is not a valid value for a key; the caller adds "<origin>: key 'K' = 'V' ".
struct ValueProblem {
  std::string why;  // e.g. "is not an integer", "is out of range: allowed (0.5, inf)"
};

// Parses and range-checks `text` for `spec`; throws ValueProblem.
SceneValue parse_value(const KeySpec& spec, const std::string& text);

// The canonical text of a value: shortest round-trip form for reals, so that
// parse_value(spec, format_value(v)) == v exactly.
std::string format_value(const SceneValue& value);

std::string trim(const std::string& s);

}  // namespace biofsi::io::detail
