// Steps 1-2 of the operator L (lagrangian.cpp): the cells' primitives, and the face states of every
// segment from its cells and the ghosts beyond its ends, through a padded stencil buffer.
//
// References: the paper, section 4.1.1 ((4.7)-(4.8): characteristic WENO3, W = L_i Q and back with
// R_i; scheme/reconstruction.hpp), section 4.1.3 ((4.17)-(4.18): no stencil crosses an interface,
// the neighbours outside a segment are ghosts; boundaries.hpp), (3.40) the radial return of the face
// deviators; MODEL.md section 4 (the WENO3 weights); solver/CONVENTIONS.md, "What a cell value means"
// (Step 1b) and "WENO3 on the Lagrangian mesh" (the stencil geometry, the widths and masses of ghosts).
//
// Reconstruction as a type: first order, or WENO3 with (weights, variables, mesh coefficients) as
// template arguments (WenoTag, with_reconstruction), so the segment loops are statically typed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>

#include <Eigen/Core>

#include "boundaries.hpp"
#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "ep1d/scheme/reconstruction.hpp"
#include "sweep_data.hpp"

namespace ep1d::scheme::op {

// ---- The reconstruction, as a type ------------------------------------------------------------
struct FirstOrderTag {};
template <WenoWeights W, ReconVariables V, WenoMesh M>
struct WenoTag {
  static constexpr WenoWeights weights = W;
  static constexpr ReconVariables variables = V;
  static constexpr WenoMesh mesh = M;
};

/// Calls f with the tag of the options' reconstruction (once per face sweep, sweeps.hpp).
template <class F>
void with_reconstruction(const Options& o, F&& f) {
  if (o.reconstruction == Reconstruction::first_order) return f(FirstOrderTag{});
  const auto by_weights = [&]<ReconVariables V, WenoMesh M>() {
    switch (o.weights) {
      case WenoWeights::js: return f(WenoTag<WenoWeights::js, V, M>{});
      case WenoWeights::z: return f(WenoTag<WenoWeights::z, V, M>{});
      case WenoWeights::liu_relative: return f(WenoTag<WenoWeights::liu_relative, V, M>{});
      case WenoWeights::z4: return f(WenoTag<WenoWeights::z4, V, M>{});
      case WenoWeights::z_squared: return f(WenoTag<WenoWeights::z_squared, V, M>{});
      case WenoWeights::z_hybrid: return f(WenoTag<WenoWeights::z_hybrid, V, M>{});
      case WenoWeights::liu: break;
    }
    return f(WenoTag<WenoWeights::liu, V, M>{});
  };
  const auto by_variables = [&]<WenoMesh M>() {
    switch (o.variables) {
      // primitive and primitive-eos reconstruct alike; they differ in the cells' p (Step 1b), a pass
      // before the reconstruction.
      case ReconVariables::primitive:
      case ReconVariables::primitive_eos: return by_weights.template operator()<ReconVariables::primitive, M>();
      case ReconVariables::characteristic_s: return by_weights.template operator()<ReconVariables::characteristic_s, M>();
      case ReconVariables::characteristic: break;
    }
    return by_weights.template operator()<ReconVariables::characteristic, M>();
  };
  if (o.mesh == WenoMesh::uniform) return by_variables.template operator()<WenoMesh::uniform>();
  return by_variables.template operator()<WenoMesh::cell_widths>();
}

// ---- Step 1: primitives of every cell of a segment ---------------------------------------------
template <LinearEos E>
void primitives(const Medium<E>& medium, MeshTotals in, const Segment& seg, CellPrimitives out) {
  const Medium<E> m = medium;  // a local copy: the stores below cannot alias its parameters
  for (std::size_t i = seg.begin; i < seg.end; ++i) {
    const double dx = in.x[i + 1] - in.x[i];
    const double rho = in.mass[i] / dx;
    const double u = in.momentum[i] / in.mass[i];
    const double e = in.energy[i] / in.mass[i] - 0.5 * u * u;
    out.rho[i] = rho;
    out.u[i] = u;
    out.p[i] = pressure(m.eos, rho, e);
    out.rho_energy[i] = in.energy[i] / dx;
  }
}

// ---- The padded stencil buffer -----------------------------------------------------------------
/// Ghost layers either side of a segment in the stencil.
inline constexpr std::size_t kPad = 2;

/// One segment's stencil: slot k holds cell seg.begin + k - kPad, slots 0-1 and len + 2 .. len + 3 the
/// second and first ghosts beyond the left and right ends (segment_end, end_ghost). Four values a slot
/// (Q or the primitives), and the width and mass the slot's stencil geometry reads (a ghost's from
/// ghost_extent_cell for both of its slots). Work storage: a sweep fills it, then reads it.
struct Stencil {
  std::span<double> values;  ///< 4 x (len + 2 kPad)
  std::span<double> width, mass;
  std::span<double> jump;  ///< len + 2 kPad: each cell's compression jump (0 for the ghosts; flattening only)

  [[nodiscard]] EP1D_INLINE Arr4 at(std::size_t k) const noexcept { return Eigen::Map<const Arr4>(values.data() + 4 * k); }
  EP1D_INLINE void put(std::size_t k, const Arr4& v) const noexcept { Eigen::Map<Arr4>(values.data() + 4 * k) = v; }
};

/// Step 2a: the segment's cells and its ghosts into the stencil. cell_value(i) and ghost_value(State)
/// give a slot's four values; `outer` fills the second ghosts (else they repeat the first: only the
/// four-point weights read them), `masses` the masses (only u in primitive variables reads them).
template <LinearEos E, class CellValue, class GhostValue>
EP1D_INLINE void fill_stencil(const Medium<E>& m, const Cells& cells, const Segment& seg, const SegmentEnd& lo,
                              const SegmentEnd& hi, bool outer, bool masses, const CellValue& cell_value,
                              const GhostValue& ghost_value, Stencil st) {
  const std::size_t top = seg.end - seg.begin + kPad;  // the right end's first ghost
  st.put(1, ghost_value(end_ghost(m, cells, lo, 0)));
  st.put(0, outer ? ghost_value(end_ghost(m, cells, lo, 1)) : st.at(1));
  st.put(top, ghost_value(end_ghost(m, cells, hi, 0)));
  st.put(top + 1, outer ? ghost_value(end_ghost(m, cells, hi, 1)) : st.at(top));
  const std::size_t el = ghost_extent_cell(lo), er = ghost_extent_cell(hi);
  st.width[0] = st.width[1] = cells.width(el);
  st.width[top] = st.width[top + 1] = cells.width(er);
  for (std::size_t i = seg.begin, k = kPad; i < seg.end; ++i, ++k) {
    st.put(k, cell_value(i));
    st.width[k] = cells.width(i);
  }
  if (masses) {
    st.mass[0] = st.mass[1] = cells.mass[el];
    st.mass[top] = st.mass[top + 1] = cells.mass[er];
    for (std::size_t i = seg.begin, k = kPad; i < seg.end; ++i, ++k) st.mass[k] = cells.mass[i];
  }
}

/// The values a characteristic reconstruction and Step 1b read: Q = (rho, rho u, rho E, s) of a real
/// cell from the stored totals (no EOS call), of a ghost from its primitive state (own EOS).
[[nodiscard]] EP1D_INLINE Arr4 conserved_of(const Cells& cells, std::size_t i) noexcept {
  Arr4 q;
  q << cells.rho[i], cells.rho[i] * cells.u[i], cells.rho_energy[i], cells.s[i];
  return q;
}
/// The values a primitive reconstruction reads: (rho, u, p, s).
[[nodiscard]] EP1D_INLINE Arr4 primitives_of(const State& w) noexcept {
  Arr4 v;
  v << w.rho, w.u, w.p, w.s;
  return v;
}

/// The stencil geometry of slot k (CONVENTIONS.md, "WENO3 on the Lagrangian mesh"): every field on
/// the cell widths (the characteristic fields: Q is per unit volume), or in primitive variables
/// rho, p, s on the widths and u (a mass average: momentum / mass) on the masses.
template <ReconVariables V>
[[nodiscard]] EP1D_INLINE StencilGeometry stencil_geometry(const Stencil& st, std::size_t k) noexcept {
  const StencilWidths x = stencil_widths(st.width[k - 1], st.width[k], st.width[k + 1]);
  if constexpr (V != ReconVariables::primitive) {
    return uniform_geometry(x);
  } else {
    const StencilWidths w = stencil_widths(st.mass[k - 1], st.mass[k], st.mass[k + 1]);
    StencilGeometry g;
    g.l << x.l, w.l, x.l, x.l;
    g.r << x.r, w.r, x.r, x.r;
    g.dp0 << x.dp0, w.dp0, x.dp0, x.dp0;
    g.dm0 << x.dm0, w.dm0, x.dm0, x.dm0;
    return g;
  }
}

// ---- Step 1b (scheme.variables=primitive): p of a cell as the cell average of p -------------------
/// Step 1 gives p(rho_i, e_i), the EOS of the cell's averages; the volume average of p over the
/// cell differs from it by (1/2) tr(H_P cov(Q)) = O(dx^2) (H_P the Hessian of p(Q) in the
/// conserved variables Q = (rho, rho u, rho E), cov(Q) = dx^2/12 Q_x Q_x^T), and reconstructing the
/// former as if it were the latter caps the scheme at second order (CONVENTIONS.md, "What a cell
/// value means"). The two-point rule along the cell's linear profile of Q,
///   p_i = (p(Q_i + d) + p(Q_i - d)) / 2,   d = dx_i Q_x / sqrt(12),
/// is that average to O(dx^4) (the odd terms cancel and the profile's third moment is O(dx^4)).
/// Q_x is the monotonised-central slope of the neighbours' averages, minmod(central, 2 left,
/// 2 right) per component: the central difference on smooth data (its O(dx^2) error moves p_i by
/// O(dx^4)), zero at extrema (where Q_x = O(dx), an O(dx^4) change), and inside the neighbours'
/// range across a shock. The neighbours outside a segment are its ghosts (4.17)-(4.18). Writes the
/// change of each cell's p into dp; the caller adds it once every segment is done (a ghost reads its
/// neighbour segment's p).
template <LinearEos E>
void average_pressures(const Medium<E>& m, Cells cells, const Segment& seg, const SegmentEnd& lo,
                       const SegmentEnd& hi, Stencil st, std::span<double> dp) {
  const auto q_ghost = [&](const State& w) { return Arr4(conserved(m, w).array()); };
  const auto q_real = [&](std::size_t k) { return conserved_of(cells, k); };
  fill_stencil(m, cells, seg, lo, hi, false, false, q_real, q_ghost, st);
  const auto p_of = [&](const Arr4& q) {
    const double u = q[1] / q[0];
    return pressure(m.eos, q[0], q[2] / q[0] - 0.5 * u * u);
  };
  const auto mc = [](double c, double l, double r) {
    if (l * r <= 0.0) return 0.0;
    const double a = std::min({std::abs(c), 2.0 * std::abs(l), 2.0 * std::abs(r)});
    return l > 0.0 ? a : -a;
  };
  for (std::size_t i = seg.begin, k = kPad; i < seg.end; ++i, ++k) {
    const Arr4 qm = st.at(k - 1), q0 = st.at(k), qp = st.at(k + 1);
    const double hm = st.width[k - 1], h0 = st.width[k], hp = st.width[k + 1];
    const double a = 0.5 * (hm + h0), b = 0.5 * (h0 + hp);
    Arr4 d = Arr4::Zero();  // s (lane 3) does not enter p
    for (int c = 0; c < 3; ++c)
      d[c] = mc((qp[c] - qm[c]) / (a + b), (q0[c] - qm[c]) / a, (qp[c] - q0[c]) / b) * h0 / std::sqrt(12.0);
    const Arr4 lo_q = q0 - d, hi_q = q0 + d;
    double change = 0.0;
    if (lo_q[0] > 0.0 && hi_q[0] > 0.0) {
      change = 0.5 * (p_of(lo_q) + p_of(hi_q)) - cells.p[i];
      if (!std::isfinite(change)) change = 0.0;
    }
    dp[i] = change;
  }
}

// ---- Step 2: the face states of a segment ------------------------------------------------------
/// Stores the two face states of cell i (`minus` at x_{i-1/2}^+, `plus` at x_{i+1/2}^-; `w` is the
/// cell's state). A face with rho <= 0 or a non-finite value sends both back to the cell average
/// (first order in this cell).
template <LinearEos E>
EP1D_INLINE void store_faces(const Medium<E>& m, std::size_t i, const State& w, State minus, State plus,
                             Faces out) noexcept {
  const auto bad = [](const State& f) {
    // 0 x is NaN exactly when x is infinite or NaN, so `z != z` is the four isfinite tests in one.
    const double z = 0.0 * f.rho + 0.0 * f.u + 0.0 * f.p + 0.0 * f.s;
    return !(f.rho > 0.0) || z != z;
  };
  if (bad(minus) || bad(plus)) minus = plus = w;
  // Step 2e: the radial return (3.40) of the face deviators, for a material with a yield surface
  // only; a fluid's faces carry s = 0, a hypo-elastic solid's are left alone. The branch tests the
  // segment's medium, the same for every face of the loop (hoisted by the compiler), and keeps the
  // return in this one pass over the faces.
  if (m.plastic()) {
    minus.s = radial_return(minus.s, m.Y0);
    plus.s = radial_return(plus.s, m.Y0);
  } else if (!m.strength) {
    minus.s = plus.s = 0.0;
  }
  out.right[i] = minus;
  out.left[i + 1] = plus;
}

/// First order: both faces of a cell carry its average.
template <LinearEos E>
void reconstruct(const Medium<E>&, Cells cells, const Segment& seg, const SegmentEnd&, const SegmentEnd&,
                 Stencil, Flattening, Faces out, FirstOrderTag) {
  for (std::size_t i = seg.begin; i < seg.end; ++i) {
    const State w = cells.state(i);
    out.right[i] = w;
    out.left[i + 1] = w;
  }
}

/// z-hybrid's shock sensor over one segment (reconstruction.hpp, ZHybrid): the blend of every
/// stencil of the segment, from the largest jump between neighbouring cells of the segment in u or
/// in sigma = s - p, each relative to that field's range over the segment's cells. One pass over the
/// cells; the sensor does not look across the segment's ends (an interface carries continuous u and
/// sigma, a boundary none).
[[nodiscard]] inline double z_hybrid_segment_blend(Cells cells, const Segment& seg) noexcept {
  if (seg.end - seg.begin < 2) return 0.0;
  const auto sigma = [&](std::size_t i) { return cells.s[i] - cells.p[i]; };
  double u_lo = cells.u[seg.begin], u_hi = u_lo, s_lo = sigma(seg.begin), s_hi = s_lo, du = 0.0, ds = 0.0;
  for (std::size_t i = seg.begin + 1; i < seg.end; ++i) {
    const double u = cells.u[i], s = sigma(i);
    u_lo = std::min(u_lo, u);
    u_hi = std::max(u_hi, u);
    s_lo = std::min(s_lo, s);
    s_hi = std::max(s_hi, s);
    du = std::max(du, std::abs(u - cells.u[i - 1]));
    ds = std::max(ds, std::abs(s - sigma(i - 1)));
  }
  // a field uniform over the material has no jumps to weigh: its jumps count as zero
  const double ju = u_hi > u_lo ? du / (u_hi - u_lo) : 0.0;
  const double js = s_hi > s_lo ? ds / (s_hi - s_lo) : 0.0;
  return z_hybrid_blend(std::max(ju, js));
}

/// Strong-shock flattening's sensor (reconstruction.hpp, ShockFlattening): every cell's compression
/// jump |sigma_{i+1} - sigma_{i-1}| where u_{i+1} < u_{i-1}, else 0, into the stencil's slots (the
/// ghosts' slots 0). The neighbours are the segment's own, clamped at its ends: the sensor does not
/// look across an interface or a boundary. One pass over the cells.
inline void compression_jumps(Cells cells, const Segment& seg, Stencil st) noexcept {
  const std::size_t len = seg.end - seg.begin;
  std::fill(st.jump.begin(), st.jump.begin() + static_cast<std::ptrdiff_t>(len + 2 * kPad), 0.0);
  const auto sigma = [&](std::size_t i) { return cells.s[i] - cells.p[i]; };
  for (std::size_t i = seg.begin; i < seg.end; ++i) {
    const std::size_t l = i > seg.begin ? i - 1 : i, r = i + 1 < seg.end ? i + 1 : i;
    if (cells.u[r] < cells.u[l]) st.jump[kPad + i - seg.begin] = std::abs(sigma(r) - sigma(l));
  }
}

/// The largest compression jump within ShockFlattening::reach of slot k (the ghosts' slots hold 0).
[[nodiscard]] EP1D_INLINE double largest_jump_about(const Stencil& st, std::size_t k) noexcept {
  static_assert(ShockFlattening::reach <= kPad, "the window stays inside the padded stencil");
  double j = 0.0;
  for (std::size_t q = k - ShockFlattening::reach; q <= k + ShockFlattening::reach; ++q) j = std::max(j, st.jump[q]);
  return j;
}

/// WENO3 over the segment's padded stencil (Step 2a), one cell at a time over plain indices: slot k
/// is cell i, its stencil slots k - 2 .. k + 2 (the three-point weights read k - 1 .. k + 1).
template <LinearEos E, WenoWeights W, ReconVariables V, WenoMesh M>
[[gnu::noinline]] EP1D_FLATTEN void reconstruct(const Medium<E>& medium, Cells cells, const Segment& seg,
                                                const SegmentEnd& lo, const SegmentEnd& hi, Stencil st,
                                                Flattening flattening, Faces out, WenoTag<W, V, M>) {
  const Medium<E> m = medium;  // a local copy: the face stores cannot alias its parameters
  constexpr bool uniform = M == WenoMesh::uniform;
  constexpr bool four = kFourPoint<W>;
  constexpr bool prim = V == ReconVariables::primitive;
  // Step 2a: the values and the ghosts (4.17)-(4.18) into the stencil: the primitives (rho, u, p, s),
  // or Q = (rho, rho u, rho E, s).
  if constexpr (prim) {
    const auto v_real = [&](std::size_t i) { return primitives_of(cells.state(i)); };
    fill_stencil(m, cells, seg, lo, hi, four, !uniform, v_real, primitives_of, st);
  } else {
    const auto q_real = [&](std::size_t i) { return conserved_of(cells, i); };
    const auto q_ghost = [&](const State& w) { return Arr4(conserved(m, w).array()); };
    fill_stencil(m, cells, seg, lo, hi, four, false, q_real, q_ghost, st);
  }
  // Step 2 (CONVENTIONS.md, "WENO3 on the Lagrangian mesh"): the candidates and ideal weights of
  // the stencil's cell widths, unless the paper's uniform-mesh ones are asked for.
  StencilGeometry geo;
  // z-hybrid: the blend of the segment's stencils, from its shock sensor (one pass over the cells)
  constexpr bool hybrid = W == WenoWeights::z_hybrid;
  double blend = 0.0;
  if constexpr (hybrid) blend = z_hybrid_segment_blend(cells, seg);
  // Strong-shock flattening (ShockFlattening): in a material that can yield, the sensor's jumps
  // first; each cell keeps the fraction `keep` of its face increments.
  const bool flatten = flattening == Flattening::strong_shocks && m.plastic();
  if (flatten) compression_jumps(cells, seg, st);
  for (std::size_t i = seg.begin, k = kPad; i < seg.end; ++i, ++k) {
    const State w = cells.state(i);
    const Arr4 vmm = st.at(k - 2), vm = st.at(k - 1), v0 = st.at(k), vp = st.at(k + 1), vpp = st.at(k + 2);
    if constexpr (!uniform) geo = stencil_geometry<V>(st, k);
    State minus, plus;
    if constexpr (prim) {
      // Step 2b-c: component-wise WENO3 in (rho, u, p, s).
      Arr4 noise = Arr4::Zero();
      if constexpr (four) {
        // the fields' natural scales (rho, c, rho c^2, rho c^2) for the noise floor
        const CharacteristicBasis b = characteristic_basis(m, w);
        const double kb = b.rho * b.c * b.c;
        noise << z4_noise_floor(b.rho), z4_noise_floor(b.c), z4_noise_floor(kb), z4_noise_floor(kb);
      }
      const FacePair d = face_increments<W, uniform>(vm - vmm, v0 - vm, vp - v0, vpp - vp, noise, geo, blend);
      const double keep =
          flatten ? 1.0 - flattening_fraction(largest_jump_about(st, k), w.rho * elastic_sound_speed2(m, w)) : 1.0;
      const Arr4 fm = v0 + keep * d.minus, fp = v0 + keep * d.plus;
      minus = State{fm[0], fm[1], fm[2], fm[3]};
      plus = State{fp[0], fp[1], fp[2], fp[3]};
    } else {
      // Step 2b (4.7): W = L_i Q for the stencil cells, L_i from the state of cell i. WENO3 is
      // invariant under adding a constant, so the fields are taken relative to cell i,
      // dW_k = L_i (Q_k - Q_i): the same reconstruction, without the cancellation of projecting
      // absolute values (uniform data then reproduce Q_i exactly).
      const CharacteristicBasis b = characteristic_basis(m, w);
      const Arr4 cm = b.to_characteristic(vm - v0);
      const Arr4 cp = b.to_characteristic(vp - v0);
      // Step 2c: WENO3 on each characteristic field (both faces of the cell at once); relative to
      // cell i the centre value is 0, so the increments are the face values.
      Arr4 noise = Arr4::Zero(), cmm = -cm, cpp = cp;
      if constexpr (four) {
        cmm = b.to_characteristic(vmm - v0);
        cpp = b.to_characteristic(vpp - v0);
        // the characteristic fields' natural scales (L_V rows: density, pressure, and the two
        // dimensionless acoustic amplitudes) for the noise floor
        noise << z4_noise_floor(b.rho), z4_noise_floor(b.rho * b.c * b.c), z4_noise_floor(1.0), z4_noise_floor(1.0);
      }
      const FacePair f = face_increments<W, uniform>(cm - cmm, -cm, cp, cpp - cp, noise, geo, blend);
      const double keep = flatten ? 1.0 - flattening_fraction(largest_jump_about(st, k), b.rho * b.c * b.c) : 1.0;
      // Step 2d (4.8): back to Q with R_i, then to primitives with the own EOS.
      minus = primitive(m, Arr4(v0 + b.from_characteristic(keep * f.minus)));
      plus = primitive(m, Arr4(v0 + b.from_characteristic(keep * f.plus)));
      if constexpr (V == ReconVariables::characteristic_s) {
        // characteristic-s: s_xx component-wise. Recombined from the characteristic fields, a
        // stencil uniform at the yield surface gets faces on both sides of it; the radial return
        // clips only those beyond, biasing the faces towards elastic states (the piston's
        // precursor plateau deficit, verification/suites/scheme/convergence_test.cpp).
        const double ns = z4_noise_floor(b.rho * b.c * b.c);
        if constexpr (uniform && four) {
          minus.s = four_point<W>(vp[3], v0[3], vm[3], vmm[3], ns, blend);
          plus.s = four_point<W>(vm[3], v0[3], vp[3], vpp[3], ns, blend);
        } else if constexpr (uniform) {
          minus.s = weno3<W>(vp[3], v0[3], vm[3]);
          plus.s = weno3<W>(vm[3], v0[3], vp[3]);
        } else {
          // the raw differences of Q, of which lane 3 is s's
          const FacePair fs =
              face_increments<W, false>(vm - vmm, v0 - vm, vp - v0, vpp - vp, Arr4::Constant(ns), geo, blend);
          minus.s = v0[3] + fs.minus[3];
          plus.s = v0[3] + fs.plus[3];
        }
        if (flatten) {  // guarded: v0 + (s - v0) need not round back to s
          minus.s = v0[3] + keep * (minus.s - v0[3]);
          plus.s = v0[3] + keep * (plus.s - v0[3]);
        }
      }
    }
    store_faces(m, i, w, minus, plus, out);
  }
}

}  // namespace ep1d::scheme::op
