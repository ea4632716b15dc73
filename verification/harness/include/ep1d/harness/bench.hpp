// ep1d/harness/bench.hpp — the headline performance figures behind `ep1d bench` and
// reports/performance.md, timed with std::chrono on one thread.
//
// The configurations here are shared with the Google Benchmark suite (verification/bench/) and the
// allocation test (verification/perf/), so every figure names the same scene, state and options.
//
// Method (timing): every figure is a repeated measurement (warm-up first, then k repetitions); we
// report the best (minimum: the least disturbed by the other processes on this shared 2-core
// machine) and the median, of the thread's CPU time (wall time is recorded beside it: it also
// counts the time the scheduler gives to the other processes). Riemann, EOS and reconstruction figures are per call, calibrated so one
// repetition lasts a few milliseconds. Scheme figures are per cell-step: wall time of the step loop
// (stable_dt + step, as scheme::run) divided by cells x steps. Two kinds of scheme window:
//   full run      t = 0 to the scene's t_end (what `ep1d run` and the callgrind figure measure);
//   early window  t = 0 to t_end / 16 at every N: the same physical state at every N, so the
//                 flatness sweep N = 64 ... 6400 compares like with like (a full run at N = 6400
//                 costs ~6e7 cell-steps, too long for a 60 s command).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::harness {

// ---- The configurations -------------------------------------------------------------------------

/// One Riemann problem of the suite.
struct RiemannBenchCase {
  std::string name;         ///< "uniform", "elastic", "plastic", "cu-al", "fluid"
  std::string description;
  State left, right;
  Material left_material, right_material;
};
/// uniform (copper at rest both sides: most faces of a run), elastic (copper, 1 m/s jump),
/// plastic (copper, 40 m/s: precursor + plastic wave each side), cu-al (impact-plastic's interface,
/// 60 m/s), fluid (Sod, ideal gas 1.4).
[[nodiscard]] std::vector<RiemannBenchCase> riemann_bench_cases();

/// Scenes of the suite, built from verification/scenes/*.json (scenes_dir) with cells total:
///   piston               piston.json: copper, single material, plastic (the authors' anchor scene)
///   piston-elastic       the same with Y0 = 3e12 Pa (strength, never yields: the elastic kernels)
///   piston-fluid         the same with mu = 0, Y0 = 0 (Hydrodynamic: no deviator work at all)
///   piston-two-material  piston split at x = 0.5 into copper | copper' (Hugoniot slope 1 + 1e-9
///                        relative: the same physics to ~1e-9, but an interface: ghost cells and a
///                        two-material Riemann problem; the multi-material path)
///   impact-elastic, impact-plastic   the paper's Cu/Al impacts (two materials)
[[nodiscard]] std::span<const std::string_view> bench_scene_names() noexcept;
[[nodiscard]] scheme::Scene bench_scene(std::string_view name, const std::string& scenes_dir, std::size_t cells);

/// Scheme variants (Options): the paper's scheme and one change at a time.
///   paper        mhllcep, paper speeds, WENO3 characteristic (liu), SSPRK3  (Options{})
///   hllce        as paper with HLLCE
///   primitive    as paper, WENO3 in primitive variables
///   weno-js, weno-z   as paper with the js / z weights
///   first-order  piecewise constant + forward Euler (one stage per step)
///   first-order-rk3   piecewise constant + SSPRK3 (three stages: isolates the reconstruction cost)
[[nodiscard]] std::span<const std::string_view> bench_variant_names() noexcept;
[[nodiscard]] Options bench_variant(std::string_view name);

/// Default scenes folder: "verification/scenes" when it exists here, else the source tree's.
[[nodiscard]] std::string default_scenes_dir();

// ---- The figures --------------------------------------------------------------------------------

/// Per unit (call or cell-step). best/median: thread CPU time (the headline: the machine is shared,
/// and wall time counts the time the scheduler gives to other processes); wall_*: steady_clock.
struct Timing {
  double best_ns = 0.0;    ///< minimum over the repetitions
  double median_ns = 0.0;
  double wall_best_ns = 0.0, wall_median_ns = 0.0;
  std::size_t repetitions = 0;
  double units_per_rep = 0.0;  ///< calls or cell-steps per repetition
};

struct CallFigure {
  std::string group;   ///< "riemann", "exact", "eos", "reconstruction"
  std::string name;    ///< e.g. "mhllcep/paper/plastic"
  std::string note;
  Timing timing;
};

struct SchemeFigure {
  std::string scene, variant;
  std::string window;  ///< "full" or "early"
  std::size_t cells = 0, steps = 0;  ///< steps per repetition
  Timing timing;       ///< per cell-step
};

struct BenchSpec {
  bool quick = false;  ///< fewer repetitions, no N = 6400 full sweep extras (for `ep1d report`)
  std::string scenes_dir = default_scenes_dir();
};

struct BenchResult {
  bool quick = false;
  std::vector<CallFigure> calls;
  std::vector<SchemeFigure> scheme;
  double total_s = 0.0;
  [[nodiscard]] const CallFigure* call(std::string_view name) const noexcept;
  [[nodiscard]] const SchemeFigure* find(std::string_view scene, std::string_view variant, std::string_view window,
                                         std::size_t cells) const noexcept;
};

/// Times everything (one thread). Progress lines go to stderr. Default ~40 s, quick ~15 s.
[[nodiscard]] BenchResult run_bench(const BenchSpec& spec);

/// JSON of the figures, with provenance.
[[nodiscard]] io::OrderedJson to_json(const BenchResult& r);
/// The Markdown tables `ep1d bench` prints.
[[nodiscard]] std::string to_markdown(const BenchResult& r);

/// reports/performance.md: the figures of r, the authors' anchor side by side, and (when
/// callgrind_json exists: ctest/callgrind-cell-step.sh output) the instruction counts.
[[nodiscard]] std::string performance_report(const BenchResult& r, const std::string& callgrind_json);

// ---- The authors' anchor, measured on this machine ----------------------------------
inline constexpr double kAnchorNsPerCellStep = 460.0;          ///< Fortran WENO3+RK3+HLLC-EP, piston N = 400
inline constexpr double kAnchorInstructionsPerCellStep = 5000.0;  ///< 1.15e9 Ir / (400 x 573)
inline constexpr double kTargetInstructionsPerCellStep = 1000.0;
inline constexpr double kMoonshotInstructionsPerCellStep = 500.0;
inline constexpr double kTargetNsPerCellStep = 100.0;
inline constexpr double kTargetRiemannNs = 40.0;
inline constexpr double kTargetExactShockNs = 3000.0;
inline constexpr double kTargetExactFansNs = 20000.0;

}  // namespace ep1d::harness
