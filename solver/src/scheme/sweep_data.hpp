// The explicit data of the scheme's sweeps (lagrangian.cpp): what each step of the operator L and
// of a Shu-Osher stage reads and writes, as spans over the scheme's arrays. A sweep takes the views
// it reads as const and the ones it writes as mutable; none reads the LagrangianScheme.
//
// References: the paper, section 4 ((4.3) cell averages; (4.4)-(4.5) the update from u*, sigma*);
// solver/CONVENTIONS.md, "Indexing" (node f is the left face of cell f) and "What a cell value means".
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/state.hpp"

namespace ep1d::scheme::op {

/// A segment end, or which side of a node.
enum class Side { left, right };

/// The cell primitives Step 1 writes: rho = m / dx, u = momentum / m, p (the EOS of the averages;
/// with Step 1b the cell average of p), rho E = energy / dx.
struct CellPrimitives {
  std::span<double> rho, u, p, rho_energy;
};

/// The mesh as the stage reads it (Step 1): nodes, masses, and the integrated conserved variables.
struct MeshTotals {
  std::span<const double> x, mass, momentum, energy;
};

/// Every cell as Steps 1b-3 read it: the primitives of Step 1, the deviator s (a volume average),
/// the node positions (N + 1), masses and material markers.
struct Cells {
  std::span<const double> rho, u, p, rho_energy, s;
  std::span<const double> x, mass;
  std::span<const std::uint32_t> material;

  [[nodiscard]] std::size_t size() const noexcept { return rho.size(); }
  [[nodiscard]] EP1D_INLINE State state(std::size_t i) const noexcept { return {rho[i], u[i], p[i], s[i]}; }
  [[nodiscard]] EP1D_INLINE double width(std::size_t i) const noexcept { return x[i + 1] - x[i]; }
};

/// Face states, Step 2's output and Step 3's input: left[f] is the state just left of node f (from
/// cell f - 1), right[f] just right of it (from cell f); N + 1 each.
struct Faces {
  std::span<State> left, right;
};
struct ConstFaces {
  std::span<const State> left, right;
};

/// One node's result: u*, and sigma* on either side of the contact (the stress the cell on that side
/// takes; equal for MHLLCEP, HLLCE's may differ).
struct NodeFlux {
  double u_star, sigma_left, sigma_right;
};

/// Every node's result, Step 3's output and Step 4's input; N + 1 each.
struct Nodes {
  std::span<double> u_star, sigma_left, sigma_right;
  EP1D_INLINE void set(std::size_t f, const NodeFlux& q) const noexcept {
    u_star[f] = q.u_star;
    sigma_left[f] = q.sigma_left;
    sigma_right[f] = q.sigma_right;
  }
};
struct ConstNodes {
  std::span<const double> u_star, sigma_left, sigma_right;
};

/// The conserved state a Shu-Osher stage advances in place: node positions and, per cell, momentum,
/// energy and s (the mass never changes).
struct Conserved {
  std::span<double> x, momentum, energy, s;
};
/// U^(0) of (4.19)-(4.21): the same at the start of the step.
struct ConservedStart {
  std::span<const double> x, momentum, energy, s;
};

}  // namespace ep1d::scheme::op
