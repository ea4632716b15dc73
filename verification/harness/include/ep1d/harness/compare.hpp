// ep1d/harness/compare.hpp — one scene, several Riemann solvers side by side (`ep1d compare`):
// errors against the exact solution (Riemann-type scenes) or a fine-mesh reference golden, the
// Cauchy-stress jump each solver leaves at the material interfaces, and the cost.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ep1d/core/options.hpp"
#include "ep1d/harness/convergence.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/scheme/run.hpp"

namespace ep1d::harness {

/// max over material interfaces of |sigma_i - sigma_{i+1}| between the two adjacent cells (0 for a
/// single-material run). The exact solution has sigma continuous at a contact.
[[nodiscard]] double interface_sigma_jump(const scheme::RunResult& r);

struct CompareSpec {
  std::string scene_file;
  std::vector<RiemannSolverKind> solvers{RiemannSolverKind::mhllcep, RiemannSolverKind::hllce};
  std::size_t cells = 0;            ///< 0: the scene's own
  std::vector<std::string> sets;    ///< --set overrides (before the solver choice)
  std::string reference_file;       ///< used when the scene is not Riemann-type (e.g. a reference golden)
};

struct CompareRow {
  RiemannSolverKind solver;
  std::optional<std::array<Norms, kFields.size()>> errors;  ///< absolute norms per field (none without a reference)
  double sigma_jump = 0.0;
  double wall_s = 0.0, ns_per_cell_step = 0.0;
  std::size_t steps = 0;
};

struct CompareResult {
  std::string scene;
  std::size_t cells = 0;
  std::string reference;  ///< "exact (interface between layers 0 and 1)", "golden/wilkins/reference.json", "none"
  std::vector<CompareRow> rows;
};

[[nodiscard]] CompareResult compare(const CompareSpec& spec);
[[nodiscard]] std::string to_markdown(const CompareResult& r);

}  // namespace ep1d::harness
