// ep1d/harness/scene_card.hpp — a scene's promises, in one place beside it.
//
// verification/scenes/cards/SCENE.json holds what the project promises about SCENE.json: the golden
// variants it is held to (by tier), and the published values it is compared with (their source,
// normalisation, resolutions and norms). The golden list, the golden CTest registration, the
// reports and the tests all read the card; nothing else restates it. Cards are strict data: an
// unknown key, an unknown variant or a malformed table is an InputError naming the file and field.
//
// A scene without a card (a user's scene folder) has the default card: golden variants mhllcep
// and hllce, nothing published.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ep1d/harness/reference.hpp"

namespace ep1d::harness {

/// One field's published norms at the table's resolutions.
struct PublishedField {
  Field field;
  std::vector<double> L1;    ///< one per resolution
  std::vector<double> Linf;  ///< one per resolution
};

/// A published convergence table (e.g. the paper's Table 5.1).
struct PublishedTable {
  std::string source;         ///< where the figures are printed
  std::string normalisation;  ///< the harness normalisation they are in ("paper", "absolute")
  std::vector<std::size_t> cells;
  std::vector<PublishedField> fields;

  /// The field's entry; throws InputError when the table has no such field.
  [[nodiscard]] const PublishedField& at(Field field) const;
  /// Index of N in `cells`, if the table has that resolution.
  [[nodiscard]] std::optional<std::size_t> find_level(std::size_t n) const noexcept;
  /// Index of N in `cells`; throws InputError when the table has no such resolution.
  [[nodiscard]] std::size_t level(std::size_t n) const;
};

struct SceneCard {
  std::string scene;                       ///< the scene file's stem
  std::vector<std::string> golden_fast;    ///< golden variants checked in the fast tier
  std::vector<std::string> golden_slow;    ///< golden variants checked in the slow tier (fine meshes)
  std::optional<PublishedTable> published;
};

/// scenes_dir/cards/SCENE.json.
[[nodiscard]] std::string scene_card_path(const std::string& scenes_dir, const std::string& scene);

/// The card of `scene` in `scenes_dir` (the default card when the file does not exist). Variant
/// names are checked against the golden variant table (golden.hpp).
[[nodiscard]] SceneCard load_scene_card(const std::string& scenes_dir, const std::string& scene);

}  // namespace ep1d::harness
