// Step 3 of the operator L (lagrangian.cpp): the Riemann problem at every node, from the face states
// of Step 2 to u* and sigma* (4.2), (4.4)-(4.5), with one retry-then-stop path for every node.
//
// References: the paper, section 4 ((4.2) nodes move with u*; the Lagrangian flux F = (0, -sigma*,
// -sigma* u*), MODEL.md section 1 item 7), section 4.1.3 (interfaces: the two-material Riemann
// problem); boundaries.hpp (the boundary nodes' rules); solver/CONVENTIONS.md, "Errors and exit codes"
// (the node failure's message).
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "boundaries.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/riemann/solvers.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "sweep_data.hpp"

namespace ep1d::scheme::op {

/// The node whose flux is taken, and the cells whose averages a retry takes (the end cell twice at a
/// boundary; across the periodic wrap cells N - 1 and 0).
struct NodeSite {
  std::size_t node, cell_left, cell_right;
};

/// NaN iff one of the three is not finite (0 x is NaN exactly for an infinite or NaN x).
[[nodiscard]] EP1D_INLINE bool finite(const NodeFlux& q) noexcept {
  const double z = 0.0 * q.u_star + 0.0 * q.sigma_left + 0.0 * q.sigma_right;
  return z == z;
}

/// The node's Riemann problem (4.2): only u* and sigma* are read, so an inlined solver computes
/// neither its diagnostic star states nor its wave structure beyond them.
template <class Solver, class Speeds, LinearEos EL, LinearEos ER>
[[nodiscard]] EP1D_INLINE NodeFlux riemann_flux(const Solver& solver, Speeds ws, const Medium<EL>& ml,
                                                const Medium<ER>& mr, const State& l, const State& r) {
  const RiemannResult q = solver(l, r, ml, mr, ws);
  return {q.u_star, q.sigma_star, q.sigma_star_right};
}

/// The run stops at node `site.node`: no finite flux even from the cell averages `l`, `r`
/// (PhysicsError; the run loop adds the step and time).
template <LinearEos EL, LinearEos ER>
[[noreturn, gnu::noinline, gnu::cold]] void throw_node_failure(const Cells& cells, std::span<const Material> materials,
                                                               const NodeSite& site, const State& l, const State& r,
                                                               const Medium<EL>& ml, const Medium<ER>& mr) {
  const auto describe = [](const State& w, double c2) {
    return "rho = " + format_number(w.rho) + ", u = " + format_number(w.u) + ", p = " + format_number(w.p) +
           ", s_xx = " + format_number(w.s) + ", c^2 = " + format_number(c2);
  };
  const std::size_t cl = site.cell_left, cr = site.cell_right;
  throw PhysicsError("blow-up at node " + std::to_string(site.node) + " between cells " + std::to_string(cl) + " and " +
                     std::to_string(cr) + " (" + materials[cells.material[cl]].name + " | " +
                     materials[cells.material[cr]].name + ", x = " + format_number(cells.x[site.node]) +
                     "): no finite Riemann solution, even from the cell averages: left " +
                     describe(l, elastic_sound_speed2(ml, l)) + "; right " + describe(r, elastic_sound_speed2(mr, r)));
}

/// A node whose face states gave no finite flux (e.g. c^2 <= 0 at a face of a near-vacuum gas:
/// Toro's test 2 with characteristic WENO3) is solved again from the two cell averages (first order
/// at that node, this stage); when even those fail, the run stops.
template <class Flux, LinearEos EL, LinearEos ER>
[[gnu::noinline, gnu::cold]] NodeFlux retry_from_averages(const Flux& flux, const Cells& cells,
                                                          std::span<const Material> materials, const NodeSite& site,
                                                          const Medium<EL>& ml, const Medium<ER>& mr) {
  const State l = cells.state(site.cell_left), r = cells.state(site.cell_right);
  const NodeFlux q = flux(l, r);
  if (!finite(q)) throw_node_failure(cells, materials, site, l, r, ml, mr);
  return q;
}

/// Step 3, the one path of every node: `flux` (left state, right state) -> NodeFlux from the face
/// states l, r; when it is not finite, retry_from_averages.
template <class Flux, LinearEos EL, LinearEos ER>
[[nodiscard]] EP1D_INLINE NodeFlux node_flux(const Flux& flux, const State& l, const State& r, const Cells& cells,
                                             std::span<const Material> materials, const NodeSite& site,
                                             const Medium<EL>& ml, const Medium<ER>& mr) {
  const NodeFlux q = flux(l, r);
  if (finite(q)) [[likely]] return q;
  return retry_from_averages(flux, cells, materials, site, ml, mr);
}

/// Step 3a: the nodes inside one segment (one material): the hot loop, statically typed end to end.
template <class Solver, class Speeds, LinearEos E>
[[gnu::noinline]] EP1D_FLATTEN void solve_segment_nodes(const Solver& solver, Speeds ws, const Medium<E>& m,
                                                        const Segment& seg, ConstFaces faces, const Cells& cells,
                                                        std::span<const Material> materials, Nodes out) {
  const auto flux = [&](const State& l, const State& r) EP1D_LAMBDA_INLINE {
    return riemann_flux(solver, ws, m, m, l, r);
  };
  for (std::size_t f = seg.begin + 1; f < seg.end; ++f)
    out.set(f, node_flux(flux, faces.left[f], faces.right[f], cells, materials, {f, f - 1, f}, m, m));
}

/// Every node's Riemann problem: Step 3a inside the segments, 3b the interfaces (4.1.3), 3c the
/// boundaries (the periodic wrap is one node, N and 0, between cells N - 1 and 0).
template <class Solver, class Speeds>
[[gnu::noinline]] void solve_nodes(const Solver& solver, Speeds ws, std::span<const Segment> segs,
                                   std::span<const Material> materials, const Boundary& left, const Boundary& right,
                                   ConstFaces faces, const Cells& cells, Nodes out) {
  const std::size_t n = cells.size();
  const auto material_of = [&](std::size_t i) -> const Material& { return materials[cells.material[i]]; };
  // Step 3a: nodes inside a segment.
  for (const Segment& seg : segs)
    with_medium(materials[seg.material],
                [&](const auto& m) { solve_segment_nodes(solver, ws, m, seg, faces, cells, materials, out); });
  // Step 3b: interfaces, the Riemann solver with the two materials.
  for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
    const std::size_t f = segs[k].end;
    with_media(materials[segs[k].material], materials[segs[k + 1].material], [&](const auto& ml, const auto& mr) {
      const auto flux = [&](const State& l, const State& r) { return riemann_flux(solver, ws, ml, mr, l, r); };
      out.set(f, node_flux(flux, faces.left[f], faces.right[f], cells, materials, {f, f - 1, f}, ml, mr));
    });
  }
  // Step 3c: the boundaries, by their rules (boundaries.hpp).
  if (boundary_rule(left.kind).node == NodeRule::wrap) {
    with_media(material_of(n - 1), material_of(0), [&](const auto& ml, const auto& mr) {
      const auto flux = [&](const State& l, const State& r) { return riemann_flux(solver, ws, ml, mr, l, r); };
      const NodeFlux q = node_flux(flux, faces.left[n], faces.right[0], cells, materials, {0, n - 1, 0}, ml, mr);
      out.set(0, q);
      out.set(n, q);
    });
    return;
  }
  // A boundary node's flux reads the face state of the end cell only; a retry takes that cell's
  // average (the site names it on both sides).
  with_medium(material_of(0), [&](const auto& m) {
    const auto flux = [&](const State&, const State& w) { return boundary_flux(solver, ws, m, left, Side::left, w); };
    out.set(0, node_flux(flux, faces.right[0], faces.right[0], cells, materials, {0, 0, 0}, m, m));
  });
  with_medium(material_of(n - 1), [&](const auto& m) {
    const auto flux = [&](const State& w, const State&) { return boundary_flux(solver, ws, m, right, Side::right, w); };
    out.set(n, node_flux(flux, faces.left[n], faces.left[n], cells, materials, {n, n - 1, n - 1}, m, m));
  });
}

}  // namespace ep1d::scheme::op
