// ep1d/scheme/run.hpp — run a Scene to t_end: the time loop, the conservation ledger, timing.
//
// References: the paper, section 4.2 (time step) and section 5 (the scenes); MODEL.md section 7
// (dt = cfl min_i dx_i / c_i). The last step is shortened to land exactly on t_end.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "ep1d/core/options.hpp"
#include "ep1d/scheme/lagrangian.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::scheme {

/// Cell-wise output arrays at t (Eulerian cell centres).
struct CellData {
  std::vector<double> x, dx, rho, u, p, s, sigma, e;
  std::vector<std::uint32_t> material;  ///< index into RunResult::material_names
};

struct RunResult {
  std::string scene;
  Options options;
  double t = 0.0;
  std::size_t steps = 0;
  Mesh mesh;                          ///< the final Lagrangian state
  CellData cells;
  std::vector<double> node_x, node_u;  ///< node positions and u* at t
  std::vector<double> node_sigma_left, node_sigma_right;  ///< sigma* at t on each side of every node
  std::vector<std::string> material_names;
  Totals initial, final;
  BoundaryWork boundary_work;
  double wall_s = 0.0;
  [[nodiscard]] double cell_steps() const noexcept { return double(steps) * double(mesh.cells()); }
  [[nodiscard]] double ns_per_cell_step() const noexcept {
    return steps ? wall_s * 1e9 / cell_steps() : 0.0;
  }
};

struct RunControl {
  /// Called after every step (outside the kernels): step count, t. Empty: no call.
  std::function<void(std::size_t step, double t)> on_step;
  std::size_t max_steps = 100'000'000;  ///< a guard against a collapsing dt (PhysicsError beyond)
};

/// Runs scene with scene.options. Throws PhysicsError (cell, step, t) on a blow-up.
[[nodiscard]] RunResult run(const Scene& scene, const RunControl& control = {});
[[nodiscard]] RunResult run(const Scene& scene, const Options& options, const RunControl& control = {});

/// Output arrays of a scheme's current state.
[[nodiscard]] CellData cell_data(const LagrangianScheme& scheme);

}  // namespace ep1d::scheme
