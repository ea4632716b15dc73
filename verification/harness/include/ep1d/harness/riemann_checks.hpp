// ep1d/harness/riemann_checks.hpp — the Riemann-solver invariants as named checks, for any solver.
//
// A check is an invariant with its own seeded problem generator, a measured residual per problem
// and a pass bound with its reason (README.md, "Verifying your solver"). The checks
// see a solver only as a `RiemannSubject`: a batch of problems in, one answer per problem out. The
// built-in solvers and external commands (riemann_protocol.hpp) are subjects alike, so the suite's
// own typed tests and `ep1d verify riemann` run the same definitions.
//
// An answer may omit what a solver does not compute (the right star stress, the star states, the
// wave speeds, the precursor). A check that needs an omitted quantity is "not applicable" for that
// solver, which fails it only when the solver claims it. A missing, malformed or non-finite answer
// is a bad answer: it fails every check it belongs to and is reported with its problem.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/registry.hpp"
#include "ep1d/core/state.hpp"

namespace ep1d::harness {

/// The classes of problems the generators draw from (the card's accuracy table is by class).
enum class ProblemClass {
  elastic,         ///< both sides inside the yield surface, small velocity jump (elastic waves only)
  at_yield,        ///< one or both sides on the yield surface (compression or tension)
  pre_stressed,    ///< GPa-level pressures and deviators inside the surface, moderate jumps
  impact,          ///< a collision, 50 .. 1500 m/s closing speed (elastic precursor + plastic shock)
  release,         ///< separating sides, above cavitation (rarefactions, tension yield)
  multi_material,  ///< two different metals under stress (the contact carries a stress-deviator jump)
  fluid,           ///< shear modulus and yield strength zero (ideal gas, stiffened gas, fluid metal)
};
inline constexpr std::array<Choice<ProblemClass>, 7> kProblemClassChoices{{
    {"elastic", ProblemClass::elastic, "inside the yield surface, a small velocity jump: elastic waves only"},
    {"at-yield", ProblemClass::at_yield, "one or both sides on the yield surface"},
    {"pre-stressed", ProblemClass::pre_stressed, "GPa-level pressures and deviators inside the surface"},
    {"impact", ProblemClass::impact, "a collision at 50 .. 1500 m/s"},
    {"release", ProblemClass::release, "separating sides, above cavitation"},
    {"multi-material", ProblemClass::multi_material, "two different metals under stress"},
    {"fluid", ProblemClass::fluid, "gases, water and a fluid metal"},
}};
constexpr std::span<const Choice<ProblemClass>> choices(ProblemClass) noexcept { return kProblemClassChoices; }
constexpr std::string_view choice_kind(ProblemClass) noexcept { return "problem class"; }

/// One Riemann problem as posed to a solver under test. Materials are carried by value: the
/// protocol writes them inline, so an external solver needs no table of names.
struct RiemannProblem {
  std::string id;  ///< "<check>/<index>", unique within one verification
  ProblemClass problem_class = ProblemClass::elastic;
  State left, right;
  Material left_material, right_material;

  [[nodiscard]] std::string describe() const;  ///< one line: materials and states
};

/// A state a solver reports: primitives and, when given, the specific internal energy.
struct ReportedState {
  double rho = 0, u = 0, p = 0, s = 0;
  std::optional<double> e;
  [[nodiscard]] double sigma() const noexcept { return s - p; }
};

/// What a solver said about one problem. `error` non-empty: a bad answer (no line, not JSON, a
/// missing key, a non-finite number, the solver's own {"error": ...}); the rest is then unset.
struct RiemannAnswer {
  std::string error;
  double u_star = 0, sigma_star = 0;
  std::optional<double> sigma_star_right;  ///< the stress on the right of the contact, if it can differ
  std::optional<ReportedState> left_star, right_star;
  std::optional<double> lambda_left, lambda_right;
  bool plastic_left = false, plastic_right = false;
  /// The state behind an elastic precursor and its speed (two-wave solvers, when plastic).
  std::optional<ReportedState> precursor_left, precursor_right;
  std::optional<double> lambda_precursor_left, lambda_precursor_right;

  [[nodiscard]] bool ok() const noexcept { return error.empty(); }
  [[nodiscard]] double sigma_right() const noexcept { return sigma_star_right.value_or(sigma_star); }
};

/// A solver under test. `solve` returns exactly one answer per problem, in order.
class RiemannSubject {
 public:
  virtual ~RiemannSubject() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual std::vector<RiemannAnswer> solve(std::span<const RiemannProblem> problems) = 0;
};

/// What one check found.
struct CheckResult {
  std::string check;        ///< the check's name
  bool claimed = false;     ///< the solver claims this invariant
  bool applicable = true;   ///< false: the solver does not report what the check needs (`reason` says what)
  std::size_t problems = 0;     ///< problems posed
  std::size_t failures = 0;     ///< answered problems whose residual exceeds the bound
  std::size_t bad_answers = 0;  ///< problems without a usable answer
  double worst = 0.0;           ///< the largest residual (in the check's unit, see Check::unit)
  double bound = 0.0;
  std::string worst_problem;    ///< id and description of the problem with the largest residual
  std::string worst_detail;     ///< what was measured there (the two numbers compared)
  std::string first_bad_answer; ///< id and message of the first bad answer
  std::string reason;           ///< why not applicable

  [[nodiscard]] bool passed() const noexcept { return applicable && failures == 0 && bad_answers == 0; }
  /// Counts against the solver: a claimed check that did not pass.
  [[nodiscard]] bool broken() const noexcept { return claimed && !passed(); }
  /// One line for a terminal or a test failure: the check, the verdict, the worst residual and its problem.
  [[nodiscard]] std::string message() const;
};

/// One named invariant.
struct Check {
  std::string_view name;
  std::string_view what;          ///< the invariant, one sentence
  std::string_view unit;          ///< what the residual is measured in ("relative to the stress scale")
  double bound;                   ///< pass bound on the residual
  std::string_view bound_reason;  ///< why this bound (round-off scale, measured spread)
  std::size_t default_problems;   ///< problems posed by default
  /// The check's problems (seeded, reproducible; fewer than `n` only where a class is filtered).
  std::vector<RiemannProblem> (*generate)(std::uint64_t seed, std::size_t n);
  /// Its evaluation: the problems as generated and the subject's answers to `pose(problems)`.
  CheckResult (*evaluate)(const Check& self, std::span<const RiemannProblem> problems,
                          std::span<const RiemannAnswer> answers);
  /// The problems actually sent (a check comparing two solves, e.g. mirror symmetry, sends each
  /// problem and its image; default: the problems themselves).
  std::vector<RiemannProblem> (*pose)(std::span<const RiemannProblem> problems) = nullptr;
};

/// Every check, in report order.
[[nodiscard]] std::span<const Check> riemann_checks() noexcept;
/// The check named `name`; throws InputError(path, "unknown check ...; did you mean ...") otherwise.
[[nodiscard]] const Check& riemann_check(std::string_view name, const std::string& path = "check");

/// The built-in configurations of the league table (ep1d verify league, reports/riemann-league.md):
/// every solver with the paper's speeds, and MHLLCEP with the other strategies.
struct SolverConfig {
  RiemannSolverKind solver;
  WaveSpeeds wave_speeds;
};
[[nodiscard]] std::vector<SolverConfig> league_builtins();

/// The checks a built-in solver claims with a wave-speed strategy (what ep1d list says it satisfies).
[[nodiscard]] std::vector<std::string> builtin_claims(RiemannSolverKind solver, WaveSpeeds wave_speeds);

/// Accuracy against the exact solver, by problem class and, for impacts, by closing speed
/// (reported, not a pass/fail check).
struct ClassAccuracy {
  std::string label;  ///< the class's name, or "impact 300–800 m/s"
  ProblemClass problem_class = ProblemClass::elastic;
  std::size_t problems = 0, compared = 0;  ///< posed; answered and solvable by the exact solver
  std::size_t bad_answers = 0;
  double u_median = 0, u_max = 0;          ///< |u* - u*_exact| / (|du| + |dsigma| / min(rho c), >= 1 mm/s)
  double sigma_median = 0, sigma_max = 0;  ///< |sigma* - sigma*_exact| / max(|sigma*_exact|, stress jump)
  std::string worst_problem;               ///< id and description of the largest sigma error
};

struct VerifyOptions {
  std::uint64_t seed = 20190601;
  double problems_scale = 1.0;           ///< multiplies each check's default problem count
  std::vector<std::string> checks;       ///< empty: all
  std::vector<std::string> claims;       ///< the checks the solver claims
  std::size_t accuracy_problems = 60;    ///< per problem class
};

/// A solver's report card.
struct RiemannCard {
  std::string solver;
  VerifyOptions options;
  std::vector<CheckResult> checks;
  std::vector<ClassAccuracy> accuracy;
  double seconds_per_problem = 0.0;  ///< the subject's wall time per answered problem, all batches

  [[nodiscard]] bool broken() const noexcept;  ///< a claimed check did not pass
};

/// Runs one check against a subject.
[[nodiscard]] CheckResult run_check(const Check& check, RiemannSubject& subject, std::uint64_t seed,
                                    std::size_t problems, bool claimed);
/// Runs every selected check and the accuracy table.
[[nodiscard]] RiemannCard verify_riemann(RiemannSubject& subject, const VerifyOptions& options);

/// The problems of one class for the accuracy table (also a generator for users' own tests).
[[nodiscard]] std::vector<RiemannProblem> class_problems(ProblemClass c, std::uint64_t seed, std::size_t n);

}  // namespace ep1d::harness
