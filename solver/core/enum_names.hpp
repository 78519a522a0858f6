#pragma once
// One table per enumeration, and every conversion between its values and their names derived
// from it: the scene parsers, their lists of choices, the run records and the messages all
// read the same table, so a name cannot be spelt two ways and a value cannot be forgotten by
// one parser ("anything not bgk is MRT").
//
// An enumeration takes part by declaring, in its own namespace (found by argument-dependent
// lookup),
//   constexpr std::array<core::Named<Collision>, 2> enum_table(Collision) {
//     return {{{Collision::bgk, "bgk"}, {Collision::mrt, "mrt"}}};
//   }
// and `using core::to_string;` there, so that `lbm::to_string(c)` keeps working. A table may
// carry more than the name: any struct with the members `value` and `name` will do
// (boundary/faces.hpp keeps each condition's properties in its row).
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace biofsi::core {

template <class E>
struct Named {
  E value;
  std::string_view name;
};

// The table of E, through the enumeration's own enum_table.
template <class E>
constexpr auto table_of() {
  return enum_table(E{});
}

// The row of `value` in its table.
template <class E>
constexpr auto row_of(E value) {
  for (const auto& entry : table_of<E>())
    if (entry.value == value) return entry;
  throw std::logic_error("an enumerator has no row in its enum_table");
}

template <class E, class = decltype(enum_table(E{}))>
std::string to_string(E value) {
  return std::string(row_of(value).name);
}

// Every name of E, in table order (a scene key's choices).
template <class E>
std::vector<std::string> names_of() {
  std::vector<std::string> out;
  for (const auto& entry : table_of<E>()) out.emplace_back(entry.name);
  return out;
}

// "a, b or c", for messages.
template <class E>
std::string choices_text() {
  const auto names = names_of<E>();
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  return out;
}

// The value named `name`; throws std::invalid_argument naming `what`, the name and the choices.
template <class E>
E from_string(std::string_view name, std::string_view what) {
  for (const auto& entry : table_of<E>())
    if (entry.name == name) return entry.value;
  throw std::invalid_argument(std::string(what) + " '" + std::string(name) + "' is not one of " + choices_text<E>());
}

// Every value of E, in table order (loops over all models, compile-time dispatch tables).
template <class E>
constexpr auto values_of() {
  constexpr auto table = table_of<E>();
  std::array<E, table.size()> out{};
  for (std::size_t k = 0; k < table.size(); ++k) out[k] = table[k].value;
  return out;
}

namespace detail {
template <class E, class Fn, std::size_t... K>
auto dispatch(E value, Fn&& fn, std::index_sequence<K...>) {
  constexpr auto values = values_of<E>();
  decltype(fn(std::integral_constant<E, values[0]>{})) out{};
  ((value == values[K] ? (void)(out = fn(std::integral_constant<E, values[K]>{})) : void()), ...);
  return out;
}
}  // namespace detail

// Run-time value to compile-time constant: calls fn(std::integral_constant<E, value>{}), so fn
// is instantiated once for every enumerator of the table and a new enumerator is compiled in
// without another switch (flow/fluid.cpp picks its kernel variant this way).
template <class E, class Fn>
auto dispatch(E value, Fn&& fn) {
  return detail::dispatch(value, std::forward<Fn>(fn), std::make_index_sequence<table_of<E>().size()>{});
}

}  // namespace biofsi::core
