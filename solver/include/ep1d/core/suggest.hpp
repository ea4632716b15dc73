// ep1d/core/suggest.hpp — the nearest known name to a misspelt one, for "unknown ..." messages:
//   unknown material "aluminum"; built-in materials are ...; did you mean "aluminium"?
//
// Every lookup of a name in a fixed set (registry choices, built-in materials, EOS types, JSON
// keys, command-line options, commands and sub-commands) lists the known names with
// `name_list(known)` ("a", "b" or "c") and appends `did_you_mean(name, known)` after it, so the
// wording is the same everywhere.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ep1d {

/// The optimal string alignment distance (restricted Damerau–Levenshtein): the fewest insertions,
/// deletions, substitutions and transpositions of two adjacent characters turning `a` into `b`, no
/// substring edited twice. ASCII letters compare case-insensitively ("Copper" is 0 from "copper").
[[nodiscard]] inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  const auto same = [](char x, char y) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    return lower(x) == lower(y);
  };
  const std::size_t n = a.size(), m = b.size();
  // Three rows of the (n + 1) x (m + 1) table: i - 2 (for a transposition), i - 1 and i.
  std::vector<std::size_t> before(m + 1), prev(m + 1), row(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t substitute = prev[j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1);
      row[j] = std::min({prev[j] + 1, row[j - 1] + 1, substitute});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
        row[j] = std::min(row[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, row);
  }
  return prev[m];
}

/// Whether a candidate `distance` edits away from `name` is worth offering: at most
/// max(1, |name| / 3) edits, and fewer than the longer of the two has characters (a one-letter key
/// is not offered another one-letter key: that is a replacement, not a typo).
[[nodiscard]] inline bool close_enough(std::string_view name, std::string_view candidate, std::size_t distance) {
  const std::size_t budget = name.size() / 3 > 1 ? name.size() / 3 : 1;
  return distance <= budget && distance < std::max(name.size(), candidate.size());
}

/// The candidate nearest to `name` when it is close enough (`close_enough`); of equally near ones
/// the first in the candidates' order, so the suggestion depends only on the table. `proj` maps an
/// element of `candidates` to its name (a table of structs: `&Entry::name`).
template <class Range, class Proj = std::identity>
[[nodiscard]] std::optional<std::string_view> nearest_name(std::string_view name, const Range& candidates,
                                                           Proj proj = {}) {
  std::optional<std::string_view> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::string_view candidate = std::invoke(proj, c);
    const std::size_t d = edit_distance(name, candidate);
    if (!close_enough(name, candidate, d) || (best && d >= best_distance)) continue;
    best = candidate;
    best_distance = d;
  }
  return best;
}

/// The names of `candidates` quoted and joined for a message: `"a", "b" or "c"` (`"a"` alone, `"a"
/// or "b"` for two, "" for none). `proj` maps an element to its name, as for `nearest_name`;
/// `prefix` is written before each name (e.g. "--" for options).
template <class Range, class Proj = std::identity>
[[nodiscard]] std::string name_list(const Range& candidates, Proj proj = {}, std::string_view prefix = {}) {
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& c : candidates) ++count;
  std::string out;
  std::size_t i = 0;
  for (const auto& c : candidates) {
    if (i) out += (i + 1 == count) ? " or " : ", ";
    out += '"';
    out += prefix;
    out += std::string_view(std::invoke(proj, c));
    out += '"';
    ++i;
  }
  return out;
}

/// `; did you mean "X"?` for the nearest close candidate (`prefix` written before it, e.g. "--" for
/// an option), or "" when none is close. Appended at the end of an "unknown ..." message.
template <class Range, class Proj = std::identity>
[[nodiscard]] std::string did_you_mean(std::string_view name, const Range& candidates, Proj proj = {},
                                       std::string_view prefix = {}) {
  const auto best = nearest_name(name, candidates, proj);
  if (!best) return {};
  return "; did you mean \"" + std::string(prefix) + std::string(*best) + "\"?";
}

}  // namespace ep1d
