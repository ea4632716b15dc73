// ep1d/core/registry.hpp — run-time names for every numerical choice.
//
// Each choice is an enum class with one table of {name, value, summary}. Parsing a name, printing
// a name and listing the choices (`ep1d list`) all read that table: there are no string if/else
// chains and no integer codes anywhere else. A table is found by ADL on the enum:
//   constexpr std::span<const Choice<E>> choices(E) noexcept;   // E's table
//   constexpr std::string_view choice_kind(E) noexcept;          // e.g. "wave_speeds"
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "ep1d/core/error.hpp"
#include "ep1d/core/suggest.hpp"

namespace ep1d {

template <class E>
struct Choice {
  std::string_view name;
  E value;
  std::string_view summary;
};

template <class E>
concept NamedChoice = requires(E e) {
  { choices(e) } -> std::convertible_to<std::span<const Choice<E>>>;
  { choice_kind(e) } -> std::convertible_to<std::string_view>;
};

template <NamedChoice E>
[[nodiscard]] constexpr std::string_view name_of(E value) noexcept {
  for (const auto& c : choices(E{}))
    if (c.value == value) return c.name;
  return "?";  // unreachable for a value that came from the table
}

/// "a", "b" or "c": for error messages.
template <NamedChoice E>
[[nodiscard]] std::string choice_list() {
  return name_list(choices(E{}), &Choice<E>::name);
}

/// Looks a name up in E's table; an unknown name is an InputError at `path` listing the choices
/// and offering the nearest one (core/suggest.hpp).
template <NamedChoice E>
[[nodiscard]] E parse_choice(std::string_view name, const std::string& path) {
  for (const auto& c : choices(E{}))
    if (c.name == name) return c.value;
  throw InputError(path, "unknown " + std::string(choice_kind(E{})) + " \"" + std::string(name) +
                             "\"; expected " + choice_list<E>() + did_you_mean(name, choices(E{}), &Choice<E>::name));
}

}  // namespace ep1d
