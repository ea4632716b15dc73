// ep1d/harness/scene_card.hpp — a scene's promises, in one place beside it.
//
// verification/scenes/cards/SCENE.json holds what the project promises about SCENE.json:
//   golden        the golden variants it is held to, by tier (read by `ep1d golden` and the CTest
//                 registration);
//   reference     how its errors are measured: "exact" (the exact Riemann solution), "fine-mesh"
//                 (the same scheme at `cells`) or "file" (its approved golden of variant `golden`);
//   ladders       named refinement ladders (cells, coarse to fine; each with its own reference or
//                 the card's), read by the convergence tests, the reports and the CTest fixtures;
//   orders        the acceptance band (the required fitted L1 order per reconstruction, on a
//                 ladder: what the reports call met or below) and the order bands the tests hold,
//                 each naming a variant (harness/variants.hpp), a ladder, the minimum fitted L1
//                 order per field and why that bound;
//   exact_bounds  L1 errors against the exact solution at one N, absolute or relative to another
//                 variant, each with why;
//   report        which report sections cover the scene, on which ladder, in which rank;
//   published     the published values it is compared with (source, normalisation, resolutions,
//                 norms: Table 5.1 on the accuracy card);
//   authors       the authors' own code's L1 errors at several N, in the measure of
//                 reference.hpp's l1_against_exact_averages, and the bounds held against them
//                 (a variant, a factor, why) at every N and field.
// Nothing else restates them. Cards are strict data: an unknown key, an unknown variant, a ladder
// that does not increase, a band on an unknown ladder, ... is an InputError naming the file and
// the field.
//
// A scene without a card (a user's scene folder) has the default card: golden variants mhllcep
// and hllce, nothing else.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ep1d/core/options.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/harness/study.hpp"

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

/// How a study's errors are measured.
struct CardReference {
  ReferenceKind kind = ReferenceKind::exact;
  std::size_t cells = 0;  ///< fine-mesh: the reference's N
  std::string golden;     ///< file: the golden variant whose approved output is the reference
};

/// A named refinement ladder.
struct Ladder {
  std::string name;
  std::vector<std::size_t> cells;  ///< strictly increasing, at least two levels
  CardReference reference;
};

/// A field and a number (an order, an L1 error).
struct FieldValue {
  Field field;
  double value;
};

/// The fields an order band or an error bound measures: rho, u, p, s_xx.
inline constexpr Field kMeasuredFields[] = {Field::rho, Field::u, Field::p, Field::s_xx};

/// The acceptance band: the fitted L1 order each reconstruction is required to reach on `ladder`
/// (the reports' "met" / "below"). A band below it is a recorded shortfall.
struct Acceptance {
  std::string ladder;
  std::vector<std::pair<Reconstruction, double>> min_order;
  std::string why;
  /// The required order for `r`, if the card states one.
  [[nodiscard]] std::optional<double> for_reconstruction(Reconstruction r) const noexcept;
};

/// An order band the tests hold: fitted L1 order >= min_order per field, `variant` on `ladder`.
struct OrderBand {
  std::string variant;
  std::string ladder;
  std::vector<FieldValue> min_order;  ///< the fields checked, in kMeasuredFields order
  std::string why;
};

/// An L1 error bound against the exact solution at N = cells: for every listed field,
/// L1(variant) <= times x value (at_most) or >= times x value (at_least), value multiplied by
/// L1(of) at the same N when `of` names a variant.
struct ErrorBound {
  std::string name;  ///< kebab-case, unique on the card (the test's name)
  std::string variant;
  std::size_t cells = 0;
  bool at_most = true;
  std::vector<FieldValue> l1;
  double times = 1.0;
  std::string of;  ///< "" or a variant
  std::string why;
};

/// A field's figures at a table's resolutions.
struct FieldSeries {
  Field field;
  std::vector<double> values;  ///< one per resolution
};

/// A bound held against the authors' table: at every N of the table and for every field of it,
/// L1(variant) <= times x the authors' L1.
struct AuthorsBound {
  std::string variant;
  double times = 1.0;
  std::string why;
};

/// The authors' own code's L1 errors on the scene against the exact solution, measured like
/// l1_against_exact_averages (reference.hpp: the exact cell averages on matched masses), and the
/// bounds the project holds against them.
struct AuthorsTable {
  std::string source;               ///< what was run, and how the figures were taken
  std::vector<std::size_t> cells;   ///< strictly increasing
  std::vector<FieldSeries> l1;      ///< the measured fields, in kMeasuredFields order
  std::vector<AuthorsBound> bounds;
};

/// The report sections a scene appears in.
inline constexpr std::string_view kReportSections[] = {"scheme-level", "work-precision"};

struct ReportEntry {
  int rank = 0;        ///< scenes appear in increasing rank
  std::string ladder;  ///< the studies' ladder
  std::vector<std::string> sections;
  [[nodiscard]] bool covers(std::string_view section) const;
};

struct SceneCard {
  std::string scene;                       ///< the scene file's stem
  std::vector<std::string> golden_fast;    ///< golden variants checked in the fast tier
  std::vector<std::string> golden_slow;    ///< golden variants checked in the slow tier (fine meshes)
  std::optional<CardReference> reference;  ///< the ladders' default reference
  std::vector<Ladder> ladders;
  std::optional<Acceptance> acceptance;
  std::vector<OrderBand> bands;
  std::vector<ErrorBound> exact_bounds;
  std::optional<ReportEntry> report;
  std::optional<PublishedTable> published;
  std::optional<AuthorsTable> authors;

  /// The ladder named `name`; throws InputError naming the card's ladders.
  [[nodiscard]] const Ladder& ladder(std::string_view name) const;
};

/// "SCENE_VARIANT_LADDER" with dashes as underscores: a band's stable test name.
[[nodiscard]] std::string band_id(const SceneCard& card, const OrderBand& band);

/// scenes_dir/cards/SCENE.json.
[[nodiscard]] std::string scene_card_path(const std::string& scenes_dir, const std::string& scene);

/// The card of `scene` in `scenes_dir` (the default card when the file does not exist). Variant
/// names are checked against the variant table (variants.hpp).
[[nodiscard]] SceneCard load_scene_card(const std::string& scenes_dir, const std::string& scene);

/// The cards of every scene file in `scenes_dir` (sorted by scene name).
[[nodiscard]] std::vector<SceneCard> load_scene_cards(const std::string& scenes_dir);

/// A card's ladder as a study (scene file, the variant's overrides, cells, reference); a file
/// reference is golden_dir/SCENE/VARIANT.json.
[[nodiscard]] StudySpec card_study(const std::string& scenes_dir, const std::string& golden_dir, const SceneCard& card,
                                   const Ladder& ladder, std::string_view variant);

}  // namespace ep1d::harness
