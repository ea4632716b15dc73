// ep1d/harness/variants.hpp — the one table of named scheme variants.
//
// A variant is a named list of `--set` overrides (PATH=VALUE, applied to a scene as `ep1d run
// --set` does), with a short label for report tables and a one-line summary. Scene cards (their
// golden variants, order bands and error bounds: harness/scene_card.hpp), the goldens
// (harness/golden.hpp: a golden's id is SCENE/VARIANT), the reports and the tests refer to a variant
// by its name; no other table spells these overrides. An unknown name is an InputError listing the
// known names, with the nearest one offered (core/suggest.hpp).
//
// A variant with `cells` > 0 runs at that resolution whatever the scene's (the fine-mesh reference
// golden); the others run at the scene's or the caller's.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ep1d::harness {

struct Variant {
  std::string_view name;
  std::span<const std::string_view> sets;  ///< --set overrides, PATH=VALUE
  std::string_view label;                  ///< short, for report tables ("mhllcep weno3-z4")
  std::string_view summary;                ///< one line (a golden's "variant" field)
  std::size_t cells = 0;                   ///< 0: the scene's (or the caller's) resolution
};

/// Every named variant, in table order (the order goldens are listed and checked in).
[[nodiscard]] std::span<const Variant> variants() noexcept;

/// The variant named `name`; an unknown name is InputError(path, "unknown WHAT \"name\"; expected
/// ...; did you mean ...?"), `what` naming the role ("variant", "golden variant").
[[nodiscard]] const Variant& find_variant(std::string_view name, const std::string& path,
                                          std::string_view what = "variant");

/// The variant's overrides as strings (for io::RunRequest and StudySpec).
[[nodiscard]] std::vector<std::string> variant_sets(const Variant& v);
[[nodiscard]] std::vector<std::string> variant_sets(std::string_view name, const std::string& path);

}  // namespace ep1d::harness
