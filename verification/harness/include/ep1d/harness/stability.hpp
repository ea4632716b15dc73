// ep1d/harness/stability.hpp — robustness measurements of one scheme run (the hard scenes,
// verification/scenes/hard/*.json) and the reports/stability.md section.
//
// A run either reaches t_end or stops on a PhysicsError (the documented blow-up diagnostic: cell,
// step, t). For a run that reaches t_end: every output value finite, minimum density and cell size,
// the conservation defects (mass exactly; momentum and energy net of the boundary ledger), and for a
// Riemann-type scene (harness/reference.hpp) the error against the exact solution sampled at the
// Eulerian cell centres:
//   L1_rel(q)   = sum_i |q_i - q_exact(x_i)| dx_i / (L range(q_exact)),  L the material's length at t;
//                 i.e. the fraction of the domain's jump smeared away (dimensionless).
//   overshoot(q) = max_i max(q_i - max q_exact, min q_exact - q_i, 0) / range(q_exact): how far the
//                 scheme leaves the range of the exact solution (over/undershoots at shocks,
//                 contacts and fan edges), as a fraction of the jump.
// q runs over rho, u, p, sigma (and s_xx when the scene has strength); a field whose exact range is
// below 1e-12 of its scale (e.g. u in a quiescent tube) is not normalised by it and is skipped.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ep1d/scheme/scene.hpp"

namespace ep1d::harness {

struct StabilityOutcome {
  std::string scene;
  std::size_t cells = 0;
  double cfl = 0.0;
  bool reached_t_end = false;
  std::string diagnostic;  ///< the PhysicsError message when the run stopped
  // A run that reached t_end:
  bool all_finite = false;  ///< every cell and node value finite
  double t = 0.0;
  std::size_t steps = 0;
  double min_rho = 0.0, min_dx = 0.0;
  double mass_defect_rel = 0.0, momentum_defect_rel = 0.0, energy_defect_rel = 0.0;
  // Against the exact solution (Riemann-type scenes only): rho, u, p, s_xx, sigma (NaN: skipped).
  bool has_exact = false;
  std::string exact_error;  ///< a Riemann-type scene whose exact solution does not exist (cavitation)
  std::array<double, 5> l1_rel{};
  std::array<double, 5> overshoot{};
  [[nodiscard]] double max_overshoot() const noexcept;
  [[nodiscard]] double max_l1_rel() const noexcept;
  double wall_s = 0.0;
};

/// Runs the scene (its own options and cell counts) and measures it. PhysicsError is caught and
/// recorded; InputError (bad scene) propagates.
[[nodiscard]] StabilityOutcome assess_stability(const scheme::Scene& scene);

/// The hard scenes of the report: file stem under <scenes_dir>/hard and the report's N (0: the
/// scene's own cell counts).
struct StabilityCase {
  std::string scene;
  std::size_t cells = 0;
};
[[nodiscard]] std::vector<StabilityCase> stability_cases();

/// Runs every case (on `threads` threads) and returns the Markdown body of reports/stability.md.
[[nodiscard]] std::string stability_report(const std::string& scenes_dir, unsigned threads);

/// One Markdown table of outcomes.
[[nodiscard]] std::string stability_table(const std::vector<StabilityOutcome>& outcomes);

}  // namespace ep1d::harness
