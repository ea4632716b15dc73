// ep1d/harness/study.hpp — a convergence study of one scene: a ladder of resolutions against a
// reference (exact, a fine mesh of the same scheme, or a stored output), error norms per field,
// observed orders, the log-log fit and the GCI (harness/convergence.hpp).
//
// Normalisations (named):
//   absolute  L1 = sum |e| dx, L2 = sqrt(sum e^2 dx), Linf = max |e| (volume-weighted, SI units);
//             "relative" divides by the same norm of the reference.
//   paper     Table 5.1 of the paper (MODEL.md section 2 item 9): L1 = mean over cells of |e| / scale,
//             Linf = max |e| / scale, scale = rho0 for rho, max |ref| for the other fields.
// The default is `paper` for a scene with smooth (non-constant) initial data, `absolute` otherwise.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "ep1d/core/registry.hpp"
#include "ep1d/harness/convergence.hpp"
#include "ep1d/harness/plateau.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::harness {

enum class ReferenceKind { exact, fine_mesh, file };
inline constexpr std::array<Choice<ReferenceKind>, 3> kReferenceKinds{{
    {"exact", ReferenceKind::exact, "the exact Riemann solution sampled at the cell centres"},
    {"fine-mesh", ReferenceKind::fine_mesh, "the same scheme on a fine mesh, projected in the mass coordinate"},
    {"file", ReferenceKind::file, "a stored ep1d run output, projected in the mass coordinate"},
}};
constexpr std::span<const Choice<ReferenceKind>> choices(ReferenceKind) noexcept { return kReferenceKinds; }
constexpr std::string_view choice_kind(ReferenceKind) noexcept { return "reference"; }

enum class Normalisation { absolute, paper };
inline constexpr std::array<Choice<Normalisation>, 2> kNormalisations{{
    {"absolute", Normalisation::absolute, "volume-weighted sums, SI units (plus relative norms)"},
    {"paper", Normalisation::paper, "Table 5.1: cell means; rho / rho0, other fields / max |ref|"},
}};
constexpr std::span<const Choice<Normalisation>> choices(Normalisation) noexcept { return kNormalisations; }
constexpr std::string_view choice_kind(Normalisation) noexcept { return "normalisation"; }

/// One level of a study as it ran: the built-in scheme's run, or an external code's output.
struct LevelRun {
  Profile profile;
  double t = 0.0;                 ///< the time of the output
  double wall_s = 0.0;
  double ns_per_cell_step = 0.0;  ///< 0 when unknown (an external code does not report its steps)
  io::OrderedJson options;        ///< the scheme options recorded with it (null for an external code)
};
/// Runs one level: the scene as loaded at that resolution (its layers' cell counts scaled), and N.
using LevelRunner = std::function<LevelRun(const scheme::Scene& scene, std::size_t cells)>;

struct StudySpec {
  std::string scene_file;
  std::vector<std::string> sets;      ///< --set overrides applied to the scene
  std::vector<std::size_t> cells;     ///< coarse to fine
  ReferenceKind reference = ReferenceKind::exact;
  std::size_t reference_cells = 0;    ///< fine-mesh
  std::string reference_file;         ///< file
  std::optional<Normalisation> normalisation;  ///< empty: the scene's default (see above)
  unsigned threads = 2;               ///< independent runs in parallel
  std::optional<io::Json> scene_json;  ///< an in-memory scene document (a family member) instead of scene_file
  LevelRunner runner;                 ///< empty: the built-in scheme (scheme::run with the scene's options)
};

struct FieldErrors {
  std::vector<Norms> norms;      ///< per level, in the chosen normalisation
  std::vector<Norms> relative;   ///< absolute normalisation only: norms / reference norms
};

struct StudyResult {
  std::string scene;
  io::OrderedJson options;      ///< the resolved scheme options (of the first level)
  std::vector<std::size_t> cells;
  std::vector<double> h;        ///< mean cell size per level (domain length / N)
  ReferenceKind reference;
  std::string reference_detail; ///< what the reference was (event, N, file)
  Normalisation normalisation;
  std::array<FieldErrors, kFields.size()> fields;
  std::vector<PlateauStudy> plateaus;  ///< exact reference only: every constant state (harness/plateau.hpp)
  std::vector<double> wall_s;   ///< per level
  std::vector<double> ns_per_cell_step;
  std::vector<double> mass_error;  ///< per level: (total mass of the output - initial mass) / initial mass
};

[[nodiscard]] StudyResult run_study(const StudySpec& spec);
[[nodiscard]] io::OrderedJson to_json(const StudyResult& r);
/// The study as Markdown: fields x levels (L1, order, Linf, order), then the plateaus.
[[nodiscard]] std::string to_markdown(const StudyResult& r);

}  // namespace ep1d::harness
