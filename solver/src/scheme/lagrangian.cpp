// The cell-centred Lagrangian scheme (scheme/lagrangian.hpp): operator L and the Shu-Osher stages.
//
// Dispatch: step() visits the Riemann solver kind and the reconstruction once per step; inside, each
// segment (one material) is visited once per stage with with_medium, each interface with with_media.
// The loops over cells and faces are statically typed: no virtual call, std::function or variant
// visit per face, and no allocation (every array is sized in the constructor).
#include "ep1d/scheme/lagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <cstdint>
#include <string>
#include <type_traits>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/riemann/solvers.hpp"
#include "ep1d/scheme/reconstruction.hpp"
#include "nodes.hpp"

namespace ep1d::scheme {
namespace {

// ---- The reconstruction, as a type ------------------------------------------------------------
struct FirstOrderTag {};
template <WenoWeights W, ReconVariables V, WenoMesh M>
struct WenoTag {
  static constexpr WenoWeights weights = W;
  static constexpr ReconVariables variables = V;
  static constexpr WenoMesh mesh = M;
};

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

}  // namespace

struct LagrangianScheme::Impl {
  // ---- Step 1: primitives of every cell of a segment ---------------------------------------------
  template <LinearEos E>
  static void primitives(LagrangianScheme& S, const Medium<E>& m, const Segment& seg) {
    const Mesh& mesh = S.mesh_;
    for (std::size_t i = seg.begin; i < seg.end; ++i) {
      const double dx = mesh.x[i + 1] - mesh.x[i];
      const double rho = mesh.mass[i] / dx;
      const double u = mesh.momentum[i] / mesh.mass[i];
      const double e = mesh.energy[i] / mesh.mass[i] - 0.5 * u * u;
      S.rho_[i] = rho;
      S.u_[i] = u;
      S.p_[i] = pressure(m.eos, rho, e);
      S.rho_energy_[i] = mesh.energy[i] / dx;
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
  /// change of each cell's p into dp_; apply_average_pressures adds it once every segment is done
  /// (a ghost reads its neighbour segment's p).
  template <LinearEos E>
  static void average_pressures(LagrangianScheme& S, const Medium<E>& m, const Segment& seg) {
    const Mesh& mesh = S.mesh_;
    const auto q_real = [&](std::size_t k) {
      Eigen::Array3d q;
      q << S.rho_[k], S.rho_[k] * S.u_[k], S.rho_energy_[k];
      return q;
    };
    const auto q_ghost = [&](bool left) {
      const Vec4 q = conserved(m, segment_ghost(S, m, seg, left));
      return Eigen::Array3d(q[0], q[1], q[2]);
    };
    const auto p_of = [&](const Eigen::Array3d& q) {
      const double u = q[1] / q[0];
      return pressure(m.eos, q[0], q[2] / q[0] - 0.5 * u * u);
    };
    const auto mc = [](double c, double l, double r) {
      if (l * r <= 0.0) return 0.0;
      const double a = std::min({std::abs(c), 2.0 * std::abs(l), 2.0 * std::abs(r)});
      return l > 0.0 ? a : -a;
    };
    const Extent ghost_l = ghost_extent(S, seg, true), ghost_r = ghost_extent(S, seg, false);
    Eigen::Array3d qm = q_ghost(true), q0 = q_real(seg.begin);
    double hm = ghost_l.width, h0 = mesh.x[seg.begin + 1] - mesh.x[seg.begin];
    for (std::size_t i = seg.begin; i < seg.end; ++i) {
      const bool last = i + 1 == seg.end;
      const Eigen::Array3d qp = last ? q_ghost(false) : q_real(i + 1);
      const double hp = last ? ghost_r.width : mesh.x[i + 2] - mesh.x[i + 1];
      const double a = 0.5 * (hm + h0), b = 0.5 * (h0 + hp);
      Eigen::Array3d d;
      for (int k = 0; k < 3; ++k)
        d[k] = mc((qp[k] - qm[k]) / (a + b), (q0[k] - qm[k]) / a, (qp[k] - q0[k]) / b) * h0 / std::sqrt(12.0);
      const Eigen::Array3d lo = q0 - d, hi = q0 + d;
      double dp = 0.0;
      if (lo[0] > 0.0 && hi[0] > 0.0) {
        dp = 0.5 * (p_of(lo) + p_of(hi)) - S.p_[i];
        if (!std::isfinite(dp)) dp = 0.0;
      }
      S.dp_[i] = dp;
      qm = q0;
      q0 = qp;
      hm = h0;
      h0 = hp;
    }
  }
  static void apply_average_pressures(LagrangianScheme& S) noexcept {
    for (std::size_t i = 0; i < S.p_.size(); ++i) S.p_[i] += S.dp_[i];
  }

  [[nodiscard]] static State cell(const LagrangianScheme& S, std::size_t i) noexcept {
    return {S.rho_[i], S.u_[i], S.p_[i], S.mesh_.s[i]};
  }

  /// Ghost cell for the own cell `own` standing in for the other-material neighbour `other`
  /// (4.17)-(4.18): sigma and u from the real neighbour, p and rho reflected from the own cell,
  /// so s' = sigma_other + p_own. A fluid own side has s = 0, so there p' = -sigma_other.
  template <LinearEos E>
  [[nodiscard]] static State interface_ghost(const LagrangianScheme& S, const Medium<E>& m, std::size_t own,
                                             std::size_t other) noexcept {
    const State wo = cell(S, other), wi = cell(S, own);
    if (!m.strength) return {wi.rho, wo.u, -wo.sigma(), 0.0};
    return {wi.rho, wo.u, wi.p, wo.sigma() + wi.p};
  }

  /// The boundary ghost of the end cell `i`: wall and piston mirror it (u' = 2 u_b - u), free and
  /// transmissive copy it (zero gradient).
  [[nodiscard]] static State boundary_ghost(const LagrangianScheme& S, const Boundary& b, std::size_t i) noexcept {
    return op::boundary_ghost(b, cell(S, i));
  }

  /// The stencil's stand-in for cell begin-1 (left) or end (right) of a segment (layer 1), and for
  /// begin-2 or end+1 (layer 2, read only by the four-point weights z4 and z-squared). Layer 2 applies the same
  /// rule one cell further out: a boundary mirrors (wall, piston) or copies (free, transmissive) the
  /// second cell from the end, an interface takes sigma and u from the neighbour's second cell and
  /// p, rho from the own second cell; a one-cell segment or neighbour repeats layer 1.
  template <LinearEos E>
  [[nodiscard]] static State segment_ghost(const LagrangianScheme& S, const Medium<E>& m, const Segment& seg,
                                           bool left, std::size_t layer = 1) noexcept {
    const Mesh& mesh = S.mesh_;
    const std::size_t n = mesh.cells();
    const std::size_t len = seg.end - seg.begin;
    const std::size_t k = std::min(layer, len) - 1;  // cells inward from the end cell
    const std::size_t own = left ? seg.begin + k : seg.end - 1 - k;
    const bool at_boundary = left ? seg.begin == 0 : seg.end == n;
    if (at_boundary && !S.periodic_) return boundary_ghost(S, left ? S.left_ : S.right_, own);
    const std::size_t first = at_boundary ? (left ? n - 1 : 0) : (left ? seg.begin - 1 : seg.end);
    std::size_t other = first;
    if (layer > 1) {
      // one more cell outward, if it exists and belongs to the same neighbour material
      const bool room = left ? first > 0 : first + 1 < n;
      const std::size_t next = left ? first - 1 : first + 1;
      if (room && mesh.material[next] == mesh.material[first]) other = next;
    }
    if (mesh.material[other] == seg.material) return cell(S, other);  // periodic wrap, same material
    return interface_ghost(S, m, own, other);
  }

  // ---- Step 2: reconstruction of the face states of a segment ------------------------------------
  template <LinearEos E>
  static void store_faces(LagrangianScheme& S, const Medium<E>& m, std::size_t i, State minus, State plus) noexcept {
    // minus: the state at x_{i-1/2}^+ ; plus: at x_{i+1/2}^-.
    const auto bad = [](const State& w) {
      // 0 x is NaN exactly when x is infinite or NaN, so `z != z` is the four isfinite tests in one.
      const double z = 0.0 * w.rho + 0.0 * w.u + 0.0 * w.p + 0.0 * w.s;
      return !(w.rho > 0.0) || z != z;
    };
    if (bad(minus) || bad(plus)) minus = plus = cell(S, i);  // first order in this cell
    // Step 2d: the radial return (3.40) of the face deviators, for a material with a yield surface
    // only; a fluid's faces carry s = 0, a hypo-elastic solid's are left alone. The branch tests the
    // segment's medium, the same for every face of the loop (hoisted by the compiler), and keeps the
    // return in this one pass over the faces.
    if (m.plastic()) {
      minus.s = radial_return(minus.s, m.Y0);
      plus.s = radial_return(plus.s, m.Y0);
    } else if (!m.strength) {
      minus.s = plus.s = 0.0;
    }
    S.face_right_[i] = minus;
    S.face_left_[i + 1] = plus;
  }

  template <LinearEos E>
  static void reconstruct(LagrangianScheme& S, [[maybe_unused]] const Medium<E>& m, const Segment& seg, FirstOrderTag) {
    for (std::size_t i = seg.begin; i < seg.end; ++i) {
      const State w = cell(S, i);
      S.face_right_[i] = w;
      S.face_left_[i + 1] = w;
    }
  }

  /// The width and mass that stand for the ghost beside a segment end (layer 1): across a periodic
  /// wrap into the same material, the real neighbour's; otherwise the own end cell's, which the
  /// ghost mirrors or copies (boundaries, and the p, rho of an interface ghost (4.17)-(4.18)).
  struct Extent {
    double width, mass;
  };
  [[nodiscard]] static Extent cell_extent(const LagrangianScheme& S, std::size_t k) noexcept {
    return {S.mesh_.x[k + 1] - S.mesh_.x[k], S.mesh_.mass[k]};
  }
  [[nodiscard]] static Extent ghost_extent(const LagrangianScheme& S, const Segment& seg, bool left) noexcept {
    const Mesh& mesh = S.mesh_;
    const std::size_t n = mesh.cells();
    const std::size_t own = left ? seg.begin : seg.end - 1;
    const bool at_boundary = left ? seg.begin == 0 : seg.end == n;
    if (at_boundary && !S.periodic_) return cell_extent(S, own);
    const std::size_t other = at_boundary ? (left ? n - 1 : 0) : (left ? seg.begin - 1 : seg.end);
    return cell_extent(S, mesh.material[other] == seg.material ? other : own);
  }

  /// The extents of cells i-1, i, i+1 along a segment's sweep, ghosts at the ends.
  struct StencilExtents {
    Extent m, o, p;
    StencilExtents(const LagrangianScheme& S, const Segment& seg)
        : m(ghost_extent(S, seg, true)),
          o(cell_extent(S, seg.begin)),
          p(seg.begin + 1 < seg.end ? cell_extent(S, seg.begin + 1) : ghost_extent(S, seg, false)) {}
    /// Move to cell i + 1.
    void advance(const LagrangianScheme& S, const Segment& seg, std::size_t i) noexcept {
      m = o;
      o = p;
      p = i + 2 < seg.end ? cell_extent(S, i + 2) : ghost_extent(S, seg, false);
    }
    /// Every field on the cell widths (the characteristic fields: Q is per unit volume).
    [[nodiscard]] StencilGeometry by_width() const noexcept {
      return uniform_geometry(stencil_widths(m.width, o.width, p.width));
    }
    /// rho, p, s on the cell widths, u (a mass average: momentum / mass) on the cell masses.
    [[nodiscard]] StencilGeometry primitive() const noexcept {
      const StencilWidths x = stencil_widths(m.width, o.width, p.width);
      const StencilWidths w = stencil_widths(m.mass, o.mass, p.mass);
      StencilGeometry g;
      g.l << x.l, w.l, x.l, x.l;
      g.r << x.r, w.r, x.r, x.r;
      g.dp0 << x.dp0, w.dp0, x.dp0, x.dp0;
      g.dm0 << x.dm0, w.dm0, x.dm0, x.dm0;
      return g;
    }
  };

  template <LinearEos E, WenoWeights W, ReconVariables V, WenoMesh M>
  [[gnu::noinline]] EP1D_FLATTEN static void reconstruct(LagrangianScheme& S, const Medium<E>& m, const Segment& seg,
                                           WenoTag<W, V, M>) {
    // No stencil crosses an interface: the neighbours outside the segment are ghosts (4.17)-(4.18).
    constexpr bool uniform = M == WenoMesh::uniform;
    const State ghost_l = segment_ghost(S, m, seg, true);
    const State ghost_r = segment_ghost(S, m, seg, false);
    // Step 2 (CONVENTIONS.md, "WENO3 on the Lagrangian mesh"): the candidates and ideal weights of
    // the stencil's cell widths, unless the paper's uniform-mesh ones are asked for.
    StencilExtents ext(S, seg);
    StencilGeometry geo;
    if constexpr (V == ReconVariables::primitive) {
      // Component-wise WENO3 in (rho, u, p, s), on a sliding window (five cells for the four-point weights).
      const auto v_of = [](const State& w) {
        Arr4 v;
        v << w.rho, w.u, w.p, w.s;
        return v;
      };
      if constexpr (kFourPoint<W>) {
        const Arr4 g2l = v_of(segment_ghost(S, m, seg, true, 2)), g2r = v_of(segment_ghost(S, m, seg, false, 2));
        const auto at = [&](std::size_t k) {  // k = cell index + 2
          if (k + 1 < seg.begin + 2) return g2l;
          if (k < seg.begin + 2) return v_of(ghost_l);
          if (k == seg.end + 2) return v_of(ghost_r);
          if (k > seg.end + 2) return g2r;
          return v_of(cell(S, k - 2));
        };
        Arr4 vmm = g2l, vm = v_of(ghost_l), v0 = v_of(cell(S, seg.begin)), vp = at(seg.begin + 3);
        for (std::size_t i = seg.begin; i < seg.end; ++i) {
          const Arr4 vpp = at(i + 4);
          // the fields' natural scales (rho, c, rho c^2, rho c^2) for the noise floor
          const CharacteristicBasis b = characteristic_basis(m, cell(S, i));
          const double k = b.rho * b.c * b.c;
          Arr4 noise;
          noise << z4_noise_floor(b.rho), z4_noise_floor(b.c), z4_noise_floor(k), z4_noise_floor(k);
          if constexpr (!uniform) geo = ext.primitive();
          const FacePair d = face_increments<W, uniform>(vm - vmm, v0 - vm, vp - v0, vpp - vp, noise, geo);
          const Arr4 fm = v0 + d.minus, fp = v0 + d.plus;
          store_faces(S, m, i, State{fm[0], fm[1], fm[2], fm[3]}, State{fp[0], fp[1], fp[2], fp[3]});
          vmm = vm;
          vm = v0;
          v0 = vp;
          vp = vpp;
          if constexpr (!uniform) ext.advance(S, seg, i);
        }
      } else {
        Arr4 vm = v_of(ghost_l), v0 = v_of(cell(S, seg.begin));
        for (std::size_t i = seg.begin; i < seg.end; ++i) {
          const Arr4 vp = v_of(i + 1 == seg.end ? ghost_r : cell(S, i + 1));
          const Arr4 q0 = v0 - vm, q1 = vp - v0;
          if constexpr (!uniform) geo = ext.primitive();
          const FacePair d = face_increments<W, uniform>(q0, q0, q1, q1, Arr4::Zero(), geo);
          const Arr4 fm = v0 + d.minus, fp = v0 + d.plus;
          store_faces(S, m, i, State{fm[0], fm[1], fm[2], fm[3]}, State{fp[0], fp[1], fp[2], fp[3]});
          vm = v0;
          v0 = vp;
          if constexpr (!uniform) ext.advance(S, seg, i);
        }
      }
    } else {
      // Q = (rho, rho u, rho E, s) of a real cell from the stored totals (no EOS call); of a ghost
      // from its primitive state (own EOS).
      const auto q_real = [&](std::size_t k) {
        Arr4 q;
        q << S.rho_[k], S.rho_[k] * S.u_[k], S.rho_energy_[k], S.mesh_.s[k];
        return q;
      };
      const auto q_ghost = [&](const State& w) { return Arr4(conserved(m, w).array()); };
      // The four-point weights read two cells either side (a five-cell window); the others three.
      constexpr bool four = kFourPoint<W>;
      Arr4 qmm = Arr4::Zero(), qpp = Arr4::Zero();
      const auto at = [&](std::size_t k) {  // k = cell index + 2, within [begin, end + 4)
        if (k + 1 < seg.begin + 2) return qmm;
        if (k < seg.begin + 2) return q_ghost(ghost_l);
        if (k == seg.end + 2) return q_ghost(ghost_r);
        if (k > seg.end + 2) return qpp;
        return q_real(k - 2);
      };
      if constexpr (four) {
        qmm = q_ghost(segment_ghost(S, m, seg, true, 2));
        qpp = q_ghost(segment_ghost(S, m, seg, false, 2));
      }
      Arr4 qm2 = qmm, qm = q_ghost(ghost_l), q0 = q_real(seg.begin), qp = at(seg.begin + 3);
      for (std::size_t i = seg.begin; i < seg.end; ++i) {
        Arr4 qp2 = qp;
        if constexpr (four) qp2 = at(i + 4);
        // Step 2a (4.7): W = L_i Q for the stencil cells, L_i from the state of cell i. WENO3 is
        // invariant under adding a constant, so the fields are taken relative to cell i,
        // dW_k = L_i (Q_k - Q_i): the same reconstruction, without the cancellation of projecting
        // absolute values (uniform data then reproduce Q_i exactly).
        const CharacteristicBasis b = characteristic_basis(m, cell(S, i));
        const Arr4 cm = b.to_characteristic(qm - q0);
        const Arr4 cp = b.to_characteristic(qp - q0);
        if constexpr (!uniform) geo = ext.by_width();
        // Step 2b: WENO3 on each characteristic field (both faces of the cell at once); relative to
        // cell i the centre value is 0, so the increments are the face values.
        FacePair f;
        Arr4 noise = Arr4::Zero(), cmm = -cm, cpp = cp;
        if constexpr (four) {
          cmm = b.to_characteristic(qm2 - q0);
          cpp = b.to_characteristic(qp2 - q0);
          // the characteristic fields' natural scales (L_V rows: density, pressure, and the two
          // dimensionless acoustic amplitudes) for the noise floor
          noise << z4_noise_floor(b.rho), z4_noise_floor(b.rho * b.c * b.c), z4_noise_floor(1.0), z4_noise_floor(1.0);
        }
        f = face_increments<W, uniform>(cm - cmm, -cm, cp, cpp - cp, noise, geo);
        // Step 2c (4.8): back to Q with R_i, then to primitives with the own EOS.
        State minus = primitive(m, Arr4(q0 + b.from_characteristic(f.minus)));
        State plus = primitive(m, Arr4(q0 + b.from_characteristic(f.plus)));
        if constexpr (V == ReconVariables::characteristic_s) {
          // characteristic-s: s_xx component-wise. Recombined from the characteristic fields, a
          // stencil uniform at the yield surface gets faces on both sides of it; the radial return
          // clips only those beyond, biasing the faces towards elastic states (the piston's
          // precursor plateau deficit, verification/suites/scheme/convergence_test.cpp).
          const double ns = z4_noise_floor(b.rho * b.c * b.c);
          if constexpr (uniform && four) {
            minus.s = four_point<W>(qp[3], q0[3], qm[3], qm2[3], ns);
            plus.s = four_point<W>(qm[3], q0[3], qp[3], qp2[3], ns);
          } else if constexpr (uniform) {
            minus.s = weno3<W>(qp[3], q0[3], qm[3]);
            plus.s = weno3<W>(qm[3], q0[3], qp[3]);
          } else {
            // the raw differences of Q, of which lane 3 is s's
            const FacePair fs = face_increments<W, false>(qm - qm2, q0 - qm, qp - q0, qp2 - qp, Arr4::Constant(ns), geo);
            minus.s = q0[3] + fs.minus[3];
            plus.s = q0[3] + fs.plus[3];
          }
        }
        store_faces(S, m, i, minus, plus);
        if constexpr (four) qm2 = qm;
        qm = q0;
        q0 = qp;
        if constexpr (four) qp = qp2;
        else if (i + 2 < seg.end) qp = q_real(i + 2);
        else qp = q_ghost(ghost_r);
        if constexpr (!uniform) ext.advance(S, seg, i);
      }
    }
  }
  /// The operator's sweeps. Each sweep is a template over only what it depends on (the primitives
  /// over the EOS; the reconstruction over EOS and reconstruction; the nodes over solver and wave
  /// speeds), so the solver x speeds x reconstruction product is instantiated only in this thin
  /// driver, not in the kernels (each kernel is compiled once per type it actually depends on).
  template <class Solver, class Speeds, class Recon>
  static void evaluate(LagrangianScheme& S, const Solver& solver, Speeds ws, Recon recon) {
    const auto& segs = S.mesh_.segments;
    // Steps 1-2 per segment; one EOS dispatch per segment.
    for (const Segment& seg : segs)
      with_medium(S.materials_[seg.material], [&](const auto& m) { primitives(S, m, seg); });
    if constexpr (!std::is_same_v<Recon, FirstOrderTag>) {
      if (S.options_.variables == ReconVariables::primitive) {
        for (const Segment& seg : segs)
          with_medium(S.materials_[seg.material], [&](const auto& m) { average_pressures(S, m, seg); });
        apply_average_pressures(S);
      }
    }
    for (const Segment& seg : segs)
      with_medium(S.materials_[seg.material], [&](const auto& m) { reconstruct(S, m, seg, recon); });
    solve_nodes(S, solver, ws);
  }

  /// The cells as Steps 1b-3 read them.
  [[nodiscard]] static op::Cells cells(const LagrangianScheme& S) noexcept {
    return {S.rho_, S.u_, S.p_, S.rho_energy_, S.mesh_.s, S.mesh_.x, S.mesh_.mass, S.mesh_.material};
  }

  /// Step 3: every node's Riemann problem (nodes.hpp).
  template <class Solver, class Speeds>
  static void solve_nodes(LagrangianScheme& S, const Solver& solver, Speeds ws) {
    op::solve_nodes(solver, ws, S.mesh_.segments, S.materials_, S.left_, S.right_,
                    op::ConstFaces{S.face_left_, S.face_right_}, cells(S),
                    op::Nodes{S.u_star_, S.sigma_left_, S.sigma_right_});
  }

  // ---- Step 4: one Shu-Osher stage U = a U0 + b (U + dt L(U)) (4.19)-(4.21) ---------------------
  /// The cells of one segment. The physics is a template choice made once per segment: a fluid
  /// segment has no stress update at all; a solid one the rate form (4.15), with or without the
  /// covariance term of its volume average.
  enum class Deviator { none, rate, average_rate };

  /// The covariance term of the volume average of s over a moving cell (CONVENTIONS.md, "The
  /// deviator as a volume average"): d s_i / dt = ((4/3) mu du* + int (s - s_i) u_x dx) / dx_i, and
  /// int (s - s_i) u_x dx = s_x u_xx dx^3 / 12 + O(dx^5). s_x and u_xx from the three cell values
  /// about i (centres c), on the non-uniform mesh; sm, s0, sp, um, u0, up of cells i-1, i, i+1.
  [[nodiscard]] EP1D_INLINE static double covariance_rate(double cm, double c0, double cp, double sm, double sp,
                                                        double um, double u0, double up, double dx) noexcept {
    const double s_x = (sp - sm) / (cp - cm);
    const double u_xx = 2.0 * ((up - u0) / (cp - c0) - (u0 - um) / (c0 - cm)) / (cp - cm);
    return s_x * u_xx * dx * dx * (1.0 / 12.0);
  }

  template <Deviator D, bool Yield>
  static void update_segment(LagrangianScheme& S, const Segment& seg, double dt, ShuOsherStage st, double k43mu,
                             double y0) {
    Mesh& mesh = S.mesh_;
    const double a = st.a, b = st.b;
    // average-rate reads s and u of both neighbours (the stage's values: s before this loop writes
    // it); across a segment end only the periodic wrap of a one-material domain is a neighbour, and
    // an end cell without one takes (4.15) alone.
    const std::size_t n = mesh.cells();
    const double period = mesh.x[n] - mesh.x[0];
    const bool wrap = S.periodic_ && seg.begin == 0 && seg.end == n;  // the segment is its own neighbour
    const auto centre = [&](std::size_t k) { return 0.5 * (mesh.x[k] + mesh.x[k + 1]); };
    double s_left = wrap ? mesh.s[n - 1] : 0.0;   // s of cell i-1 before this stage's update
    const double s_first = mesh.s[seg.begin];        // for the wrap at the right end
    for (std::size_t i = seg.begin; i < seg.end; ++i) {
      // (4.4)-(4.5): d(m u)/dt = sigma*_{i+1/2} - sigma*_{i-1/2}, d(m E)/dt = (sigma* u*)_{i+1/2} - (sigma* u*)_{i-1/2};
      // each cell takes the stress on its own side of the contact.
      const double sr = S.sigma_left_[i + 1], sl = S.sigma_right_[i];
      const double ur = S.u_star_[i + 1], ul = S.u_star_[i];
      const double dmom = sr - sl;
      const double de = sr * ur - sl * ul;
      mesh.momentum[i] = a * S.momentum0_[i] + b * (mesh.momentum[i] + dt * dmom);
      mesh.energy[i] = a * S.energy0_[i] + b * (mesh.energy[i] + dt * de);
      if constexpr (D != Deviator::none) {
        // Step 4a (4.15): the rate form; average-rate adds the covariance term.
        const double dx = mesh.x[i + 1] - mesh.x[i];
        double ds = k43mu * dt * (ur - ul) / dx;
        const double s_own = mesh.s[i];
        if constexpr (D == Deviator::average_rate) {
          const bool has_l = i > seg.begin || wrap, has_r = i + 1 < seg.end || wrap;
          if (has_l && has_r) [[likely]] {
            const std::size_t l = i > seg.begin ? i - 1 : n - 1, r = i + 1 < seg.end ? i + 1 : 0;
            const double cl = i > seg.begin ? centre(l) : centre(l) - period;
            const double cr = i + 1 < seg.end ? centre(r) : centre(r) + period;
            const double s_right = i + 1 < seg.end ? mesh.s[r] : s_first;
            ds += dt * covariance_rate(cl, centre(i), cr, s_left, s_right, S.u_[l], S.u_[i], S.u_[r], dx);
          }
          s_left = s_own;
        }
        // The radial return (3.40) after every stage (a material with a yield surface only).
        const double s_trial = a * S.s0_[i] + b * (s_own + ds);
        mesh.s[i] = Yield ? radial_return(s_trial, y0) : s_trial;
      }
    }
  }

  static void update(LagrangianScheme& S, double dt, ShuOsherStage st) {
    Mesh& mesh = S.mesh_;
    const std::size_t n = mesh.cells();
    const double a = st.a, b = st.b;
    const bool average_update = S.options_.stress_update == StressUpdate::average_rate;
    for (const Segment& seg : mesh.segments) {
      const Material& mat = S.materials_[seg.material];
      const double k43mu = (4.0 / 3.0) * mat.shear_modulus();
      const double y0 = mat.yield_strength();
      const bool yield = mat.can_yield();
      if (!mat.has_strength())
        update_segment<Deviator::none, false>(S, seg, dt, st, k43mu, y0);
      else if (average_update)
        yield ? update_segment<Deviator::average_rate, true>(S, seg, dt, st, k43mu, y0)
              : update_segment<Deviator::average_rate, false>(S, seg, dt, st, k43mu, y0);
      else
        yield ? update_segment<Deviator::rate, true>(S, seg, dt, st, k43mu, y0)
              : update_segment<Deviator::rate, false>(S, seg, dt, st, k43mu, y0);
    }
    // The boundary ledger, with the same weights.
    const double bm = S.sigma_left_[n] - S.sigma_right_[0];
    const double be = S.sigma_left_[n] * S.u_star_[n] - S.sigma_right_[0] * S.u_star_[0];
    S.work_.momentum = a * S.work0_.momentum + b * (S.work_.momentum + dt * bm);
    S.work_.energy = a * S.work0_.energy + b * (S.work_.energy + dt * be);
    // (4.2): nodes move with u*, with the same weights.
    for (std::size_t j = 0; j <= n; ++j) mesh.x[j] = a * S.x0_[j] + b * (mesh.x[j] + dt * S.u_star_[j]);
  }
};

LagrangianScheme::LagrangianScheme(std::vector<Material> materials, Mesh mesh, Boundary left, Boundary right,
                                   const Options& options)
    : materials_(std::move(materials)), mesh_(std::move(mesh)), left_(left), right_(right), options_(options) {
  const std::size_t n = mesh_.cells();
  if (n == 0) throw InputError("layers", "the mesh has no cells");
  if (const OptionsConflict c = options_conflict(options); !c.option.empty())
    throw InputError(std::string(c.option), std::string(c.why));
  if ((left_.kind == BoundaryKind::periodic) != (right_.kind == BoundaryKind::periodic))
    throw InputError("boundaries", "periodic must be given on both sides or on neither");
  periodic_ = left_.kind == BoundaryKind::periodic;
  // The marker (4.16) names materials, not keys: two entries with identical parameters are one
  // material, so no interface (ghost cells, two-material Riemann problem) separates them.
  std::vector<std::uint32_t> canonical(materials_.size());
  for (std::size_t k = 0; k < materials_.size(); ++k) {
    canonical[k] = static_cast<std::uint32_t>(k);
    for (std::size_t j = 0; j < k; ++j)
      if (same_parameters(materials_[j], materials_[k])) {
        canonical[k] = static_cast<std::uint32_t>(j);
        break;
      }
  }
  for (auto& id : mesh_.material) id = canonical.at(id);
  rebuild_segments(mesh_);
  x0_.resize(n + 1);
  momentum0_.resize(n);
  energy0_.resize(n);
  s0_.resize(n);
  rho_.resize(n);
  u_.resize(n);
  p_.resize(n);
  rho_energy_.resize(n);
  dp_.assign(n, 0.0);
  face_left_.resize(n + 1);
  face_right_.resize(n + 1);
  u_star_.assign(n + 1, 0.0);
  sigma_left_.assign(n + 1, 0.0);
  sigma_right_.assign(n + 1, 0.0);
}

LagrangianScheme::LagrangianScheme(const Scene& scene, const Options& options)
    : LagrangianScheme(scene.materials, build_mesh(scene), scene.left, scene.right, options) {}

double LagrangianScheme::stable_dt(std::size_t step_index, double t) const {
  double dt = std::numeric_limits<double>::infinity();
  for (const Segment& seg : mesh_.segments) {
    const Material& mat = materials_[seg.material];
    with_medium(mat, [&](const auto& m) {
      const double rho_max = m.eos.rho_max();
      for (std::size_t i = seg.begin; i < seg.end; ++i) {
        const double dx = mesh_.x[i + 1] - mesh_.x[i];
        const double rho = mesh_.mass[i] / dx;
        const double u = mesh_.momentum[i] / mesh_.mass[i];
        const double e = mesh_.energy[i] / mesh_.mass[i] - 0.5 * u * u;
        // One EOS evaluation per cell: p and c^2 (3.5) from the same coefficients.
        const LinearInE l = m.eos.linear(rho);
        const State w{rho, u, l.A + l.B * e, mesh_.s[i]};
        const double c2 = plastic_sound_speed2(l, w, e) + (4.0 / 3.0) * m.mu / rho;
        // NaN fails every comparison, so one test catches it too.
        if (!(dx > 0.0) || !(rho < rho_max) || !(c2 > 0.0) || !std::isfinite(c2) || !std::isfinite(w.p) ||
            !std::isfinite(u) || !std::isfinite(w.s)) {
          throw PhysicsError("blow-up in cell " + std::to_string(i) + " (" + mat.name + ", x = " +
                             format_number(0.5 * (mesh_.x[i] + mesh_.x[i + 1])) + ") at step " + std::to_string(step_index) +
                             ", t = " + format_number(t) + ": dx = " + format_number(dx) + ", rho = " + format_number(rho) + ", u = " + format_number(u) +
                             ", p = " + format_number(w.p) + ", s_xx = " + format_number(w.s) + ", c^2 = " + format_number(c2));
        }
        dt = std::min(dt, dx / std::sqrt(c2));
      }
    });
  }
  return options_.cfl * dt;
}

void LagrangianScheme::evaluate_nodes() {
  with_riemann_solver(options_.riemann, [&](auto solver) {
    with_wave_speeds(options_.wave_speeds, [&](auto ws) {
      with_reconstruction(options_, [&](auto recon) { Impl::evaluate(*this, solver, ws, recon); });
    });
  });
}

void LagrangianScheme::step(double dt) {
  std::copy(mesh_.x.begin(), mesh_.x.end(), x0_.begin());
  std::copy(mesh_.momentum.begin(), mesh_.momentum.end(), momentum0_.begin());
  std::copy(mesh_.energy.begin(), mesh_.energy.end(), energy0_.begin());
  std::copy(mesh_.s.begin(), mesh_.s.end(), s0_.begin());
  work0_ = work_;
  const std::span<const ShuOsherStage> stages =
      options_.time == TimeIntegrator::euler ? std::span<const ShuOsherStage>(kEuler) : std::span<const ShuOsherStage>(kSsprk3);
  // Dispatch once per step: solver x wave speeds x reconstruction become types for the sweeps.
  with_riemann_solver(options_.riemann, [&](auto solver) {
    with_wave_speeds(options_.wave_speeds, [&](auto ws) {
      with_reconstruction(options_, [&](auto recon) {
        for (const ShuOsherStage& st : stages) {
          Impl::evaluate(*this, solver, ws, recon);
          Impl::update(*this, dt, st);
        }
      });
    });
  });
}

Totals LagrangianScheme::totals() const noexcept {
  Totals t;
  for (std::size_t i = 0; i < mesh_.cells(); ++i) {
    t.mass += mesh_.mass[i];
    t.momentum += mesh_.momentum[i];
    t.energy += mesh_.energy[i];
  }
  return t;
}

State LagrangianScheme::cell_state(std::size_t i) const {
  return with_medium(materials_[mesh_.material[i]], [&](const auto& m) {
    const double rho = mesh_.mass[i] / mesh_.dx(i);
    const double u = mesh_.momentum[i] / mesh_.mass[i];
    const double e = mesh_.energy[i] / mesh_.mass[i] - 0.5 * u * u;
    return State{rho, u, pressure(m.eos, rho, e), mesh_.s[i]};
  });
}

double LagrangianScheme::cell_internal_energy(std::size_t i) const noexcept {
  const double u = mesh_.momentum[i] / mesh_.mass[i];
  return mesh_.energy[i] / mesh_.mass[i] - 0.5 * u * u;
}

}  // namespace ep1d::scheme
