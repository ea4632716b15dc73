// What lies beyond a segment's ends, for the scheme's sweeps (lagrangian.cpp): the boundary rules,
// one table entry per kind for the ghost and the node, and the ghosts a stencil sees beyond a
// segment end (a boundary ghost, an interface ghost (4.16)-(4.18), or the real cells across a
// periodic wrap into the same material).
//
// References: the paper, section 4.1.3 ((4.16) the material marker, (4.17)-(4.18) the interface
// ghost); scheme/lagrangian.hpp (the choices the paper leaves open: boundary ghosts and nodes);
// solver/CONVENTIONS.md, "WENO3 on the Lagrangian mesh" (the width and mass of a ghost).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/scheme/lagrangian.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "ep1d/scheme/scene.hpp"
#include "sweep_data.hpp"

namespace ep1d::scheme::op {

// ---- The boundary rules ------------------------------------------------------------------------

/// The ghost beyond the end cell: the other end's cells (periodic), the mirror image of the end cell
/// (u' = 2 u_b - u; rho, p, s equal) or its copy (zero gradient).
enum class GhostRule { wrap, mirror, copy };
/// The boundary node: solved as an interior node across the wrap (periodic); u* = u_b with sigma*
/// from the Riemann problem against the ghost; u* and sigma* from that problem; or sigma* = 0 with
/// u* from the one-sided problem (free_surface_velocity).
enum class NodeRule { wrap, imposed_velocity, riemann_with_ghost, free_surface };

struct BoundaryRule {
  GhostRule ghost;
  NodeRule node;
};

/// The one table of what each boundary kind (scene.hpp) does.
[[nodiscard]] constexpr BoundaryRule boundary_rule(BoundaryKind kind) noexcept {
  switch (kind) {
    case BoundaryKind::periodic: return {GhostRule::wrap, NodeRule::wrap};
    case BoundaryKind::piston:
    case BoundaryKind::wall: return {GhostRule::mirror, NodeRule::imposed_velocity};
    case BoundaryKind::free: return {GhostRule::copy, NodeRule::free_surface};
    case BoundaryKind::transmissive: break;
  }
  return {GhostRule::copy, NodeRule::riemann_with_ghost};
}

/// The ghost of the state w of an end cell (or of its face state, for the node) by the boundary's rule.
[[nodiscard]] EP1D_INLINE State boundary_ghost(const Boundary& b, State w) noexcept {
  if (boundary_rule(b.kind).ghost == GhostRule::mirror) w.u = 2.0 * b.u - w.u;
  return w;
}

/// The boundary node (not periodic) of the face state w of the end cell, by the boundary's rule.
/// `side`: the node is the domain's left end (node 0, the cell to its right) or its right end (node N).
template <class Solver, class Speeds, LinearEos E>
[[nodiscard]] EP1D_INLINE NodeFlux boundary_flux(const Solver& solver, Speeds speeds, const Medium<E>& m,
                                                 const Boundary& b, Side side, const State& w) {
  const bool left = side == Side::left;
  const NodeRule rule = boundary_rule(b.kind).node;
  if (rule == NodeRule::free_surface) {
    // sigma* = 0; u* from the one-sided problem (mirrored for a right surface).
    const WaveSpeeds ws = speeds;
    if (left) return {free_surface_velocity(m, w, ws), 0.0, 0.0};
    State wm = w;
    wm.u = -w.u;
    return {-free_surface_velocity(m, wm, ws), 0.0, 0.0};
  }
  // imposed_velocity, riemann_with_ghost: the Riemann problem between the face state and its ghost.
  const State g = boundary_ghost(b, w);
  const RiemannResult r = left ? solver(g, w, m, m, speeds) : solver(w, g, m, m, speeds);
  const double sigma = left ? r.sigma_star_right : r.sigma_star;
  return {rule == NodeRule::imposed_velocity ? b.u : r.u_star, sigma, sigma};
}

// ---- Beyond a segment end ----------------------------------------------------------------------

/// What lies beyond one end of a segment, two cells deep (layer 0 the first cell outward, layer 1
/// the second, read only by the four-point weights z4, z-squared and z-hybrid).
struct SegmentEnd {
  /// A boundary of a non-periodic domain (its rule applied to own[]), a periodic wrap into the same
  /// material (the real cells other[]), or an interface (4.17)-(4.18) (own[] and other[]).
  enum class Beyond { boundary, wrap_same_material, interface };
  Beyond beyond = Beyond::interface;
  Boundary boundary;  ///< Beyond::boundary only
  /// The end cell and the next one inward (the end cell again in a one-cell segment).
  std::size_t own[2] = {0, 0};
  /// The neighbour cell across the end's node and the next one outward if it exists and belongs to
  /// the same material (else the neighbour cell again). Unused at a boundary.
  std::size_t other[2] = {0, 0};
};

/// The end `side` of segment `seg` (segments are maximal runs of one material: mesh.hpp); `left`,
/// `right` are the domain's boundaries.
[[nodiscard]] inline SegmentEnd segment_end(std::span<const std::uint32_t> material, const Segment& seg, Side side,
                                            const Boundary& left, const Boundary& right) noexcept {
  const bool l = side == Side::left;
  const std::size_t n = material.size();
  const std::size_t len = seg.end - seg.begin;
  SegmentEnd e;
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t inward = std::min<std::size_t>(k + 1, len) - 1;
    e.own[k] = l ? seg.begin + inward : seg.end - 1 - inward;
  }
  const bool at_boundary = l ? seg.begin == 0 : seg.end == n;
  const Boundary& b = l ? left : right;
  if (at_boundary && boundary_rule(b.kind).ghost != GhostRule::wrap) {
    e.beyond = SegmentEnd::Beyond::boundary;
    e.boundary = b;
    return e;
  }
  const std::size_t first = at_boundary ? (l ? n - 1 : 0) : (l ? seg.begin - 1 : seg.end);
  const bool room = l ? first > 0 : first + 1 < n;
  const std::size_t next = l ? first - 1 : first + 1;
  e.other[0] = first;
  e.other[1] = room && material[next] == material[first] ? next : first;
  // The neighbour of a maximal run is another material except across the wrap.
  if (material[first] == seg.material) e.beyond = SegmentEnd::Beyond::wrap_same_material;
  return e;
}

/// Ghost cell for the own cell `wi` standing in for the other-material neighbour `wo` (4.17)-(4.18):
/// sigma and u from the real neighbour, p and rho reflected from the own cell, so s' = sigma_other +
/// p_own. A fluid own side has s = 0, so there p' = -sigma_other.
template <LinearEos E>
[[nodiscard]] EP1D_INLINE State interface_ghost(const Medium<E>& m, const State& wi, const State& wo) noexcept {
  if (!m.strength) return {wi.rho, wo.u, -wo.sigma(), 0.0};
  return {wi.rho, wo.u, wi.p, wo.sigma() + wi.p};
}

/// The stencil's stand-in for the cell `layer` (0: first, 1: second) cells beyond the end: a boundary
/// mirrors or copies the own cell of that layer, an interface takes sigma and u from the neighbour's
/// cell of that layer and p, rho from the own one; across a periodic wrap into the same material the
/// neighbour's cell itself.
template <LinearEos E>
[[nodiscard]] EP1D_INLINE State end_ghost(const Medium<E>& m, const Cells& cells, const SegmentEnd& e,
                                          std::size_t layer) noexcept {
  switch (e.beyond) {
    case SegmentEnd::Beyond::boundary: return boundary_ghost(e.boundary, cells.state(e.own[layer]));
    case SegmentEnd::Beyond::wrap_same_material: return cells.state(e.other[layer]);
    case SegmentEnd::Beyond::interface: break;
  }
  return interface_ghost(m, cells.state(e.own[layer]), cells.state(e.other[layer]));
}

/// The cell the first ghost takes its width and mass from: across a periodic wrap into the same
/// material the real neighbour; otherwise the own end cell, which the ghost mirrors or copies
/// (boundaries, and the p, rho of an interface ghost (4.17)-(4.18)).
[[nodiscard]] EP1D_INLINE std::size_t ghost_extent_cell(const SegmentEnd& e) noexcept {
  return e.beyond == SegmentEnd::Beyond::wrap_same_material ? e.other[0] : e.own[0];
}

}  // namespace ep1d::scheme::op
