// ep1d/scheme/reconstruction.hpp — WENO3 variants and the characteristic projection.
//
// References: the paper, section 4.1.1 ((4.7)-(4.8): W = L Q, Q_face = R W_face, with L and R the
// left and right eigenvectors of the Jacobian J(Q) (3.3) of cell i), (3.4)-(3.5) (eigenvalues,
// c), ref. [13] (Liu, Shen, Chen & Zeng 2018, the indicators); MODEL.md section 4 (the three WENO3
// variants, their eps and powers), section 2 item 13 ((3.3) row 4 corrected; eigenvectors checked
// numerically, never trusted as printed: verification/suites/scheme/reconstruction_test.cpp). The `z4` weights
// (weno3_z4) are ep1d's own, after Borges, Carmona, Costa & Don (2008, WENO-Z) and Baeza, Buerger,
// Mulet & Zorio (2024, arXiv:2402.02300: an extra node used only in the weights); `z-squared` and
// `z-hybrid` (weno3_zsq, weno3_zhybrid) are built on them (MODEL.md section 4).
//
// Q = (rho, rho u, rho E, s) with E = e + u^2/2 (MODEL.md section 1). The eigenvectors are built in
// the primitive variables V = (rho, u, p, s), where the system is (MODEL.md 2.13)
//   rho_t + u rho_x + rho u_x = 0,   u_t + u u_x + (p_x - s_x)/rho = 0,
//   p_t + u p_x + rho S^2 u_x = 0,   s_t + u s_x - (4/3) mu u_x = 0,
// S^2 = a^2 - B s / rho^2 (plastic_sound_speed2), c^2 = S^2 + 4 mu / (3 rho), and mapped to Q with
// M = dQ/dV:  R_Q = M R_V,  L_Q = L_V M^{-1}.  Eigenvalue order (3.4): (u, u, u - c, u + c).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/state.hpp"

namespace ep1d::scheme {

// ---- WENO3 (MODEL.md section 4) ------------------------------------------------------------------

/// u_{i+1/2}^- from (u_{i-1}, u_i, u_{i+1}); the mirror (u_{i+1}, u_i, u_{i-1}) gives u_{i-1/2}^+.
/// Candidates p0 = (3u_i - u_{i-1})/2, p1 = (u_i + u_{i+1})/2, ideal weights d0 = 1/3, d1 = 2/3.
/// The four-point weights (z4, z-squared, z-hybrid) by tag: they read u_{i+2} (and u_{i-2}) too.
template <WenoWeights W>
inline constexpr bool kFourPoint = W == WenoWeights::z4 || W == WenoWeights::z_squared || W == WenoWeights::z_hybrid;

template <WenoWeights W>
[[nodiscard]] inline double weno3(double um, double u0, double up) noexcept {
  static_assert(!kFourPoint<W>, "four-point weights: four_point<W>");
  constexpr double d0 = 1.0 / 3.0, d1 = 2.0 / 3.0;
  const double p0 = 0.5 * (3.0 * u0 - um);
  const double p1 = 0.5 * (u0 + up);
  const double q0 = u0 - um, q1 = up - u0;
  double a0, a1;
  if constexpr (W == WenoWeights::js) {
    // Jiang-Shu: alpha_k = d_k / (eps + beta_k)^2, beta0 = q0^2, beta1 = q1^2, eps = 1e-6.
    constexpr double eps = 1e-6;
    const double b0 = eps + q0 * q0, b1 = eps + q1 * q1;
    a0 = d0 / (b0 * b0);
    a1 = d1 / (b1 * b1);
  } else if constexpr (W == WenoWeights::z) {
    // Don-Borges 2013 WENO-Z: tau = |beta0 - beta1|, alpha_k = d_k (1 + tau / (beta_k + eps)), eps = 1e-40.
    constexpr double eps = 1e-40;
    const double b0 = q0 * q0, b1 = q1 * q1;
    const double tau = std::abs(b0 - b1);
    a0 = d0 * (1.0 + tau / (b0 + eps));
    a1 = d1 * (1.0 + tau / (b1 + eps));
  } else {
    // Liu-Shen-Chen-Zeng 2018 indicators (the authors' group code): power 1.
    //   liu:          beta_k = t_k^2 + eps, eps = 1e-6 absolute (in the units of u squared).
    //   liu-relative: beta_k = t_k^2 + eps (q0^2 + q1^2) + tiny, eps = 1e-6, tiny = 1e-200: eps
    //                 relative to the stencil's own differences, so the weights depend on the
    //                 shape of the data only, not on its units or amplitude (tiny only keeps
    //                 uniform data, q0 = q1 = 0, at the ideal weights).
    // In monotone smooth data (q0 q1 > 0, 1/3 < q1/q0 < 3) t0 = 2 (q1 - q0) = -t1 exactly, so both
    // give the ideal weights there; they differ near extrema and at jumps.
    constexpr double eps = 1e-6;
    const double sum = std::abs(q0 + q1);
    const double t0 = sum - std::abs(3.0 * q0 - q1);
    const double t1 = sum - std::abs(3.0 * q1 - q0);
    const double floor = W == WenoWeights::liu_relative ? eps * (q0 * q0 + q1 * q1) + 1e-200 : eps;
    a0 = d0 / (t0 * t0 + floor);
    a1 = d1 / (t1 * t1 + floor);
  }
  return (a0 * p0 + a1 * p1) / (a0 + a1);
}

/// WENO3 with four-point Z weights (`z4`): u_{i+1/2}^- from (u_{i-1}, u_i, u_{i+1}, u_{i+2}). The
/// candidates and ideal weights are WENO3's (p0 = u_i + q0/2, p1 = u_i + q1/2, d = 1/3, 2/3); the
/// fourth node enters the weights only. The idea is Baeza, Buerger, Mulet & Zorio (2024,
/// arXiv:2402.02300): from three points alone a WENO3 weight cannot tell a smooth extremum from a
/// jump unless eps carries the data's scale. The weights here are ep1d's own, of the WENO-Z form
/// (Borges, Carmona, Costa & Don 2008) with power 2:
///   alpha_k = d_k (1 + (tau / (beta_k + kappa S))^2),   beta_0 = q0^2, beta_1 = q1^2,
///   tau = (q2 - 2 q1 + q0)^2  (the squared undivided third difference of the four cells),
///   S = q0^2 + q1^2 + q2^2,   kappa = 1e-2,
/// with q0 = u_i - u_{i-1}, q1 = u_{i+1} - u_i, q2 = u_{i+2} - u_{i+1}. Properties:
///  - every term is a ratio of squared differences: the weights depend on the data's shape, not on
///    its units or amplitude (a 1e-3 acoustic front is limited like a 1e3 one; liu's absolute
///    eps = 1e-6 leaves it almost linear);
///  - smooth data: tau = O(h^6), beta_k + kappa S = O(h^2), or O(h^4) at a critical point, so
///    omega_k = d_k (1 + O(h^4)) and the face keeps third order, also at an extremum that falls on
///    a face (q1 = 0 by symmetry: there beta_1 = 0 and only the kappa S floor keeps the ratio
///    bounded; without it the weight jumps to the one-sided candidate and Table 5.1 loses its order,
///    as liu-relative does);
///  - a jump: tau and S are of the order of the jump squared while the beta of the candidate that
///    does not cross it is not, so (tau / (beta + kappa S))^2 ~ (4 / kappa)^2 = 1.6e5 against O(10)
///    for the crossing one: the crossing candidate keeps a weight of about 1e-4 (power 1 would leave
///    2.5 %, enough to unload a plastic region behind a strong shock: Wilkins' s_xx).
/// kappa and the power were chosen by measurement (verification/suites/scheme/convergence_test.cpp):
/// kappa = 1e-3 loses Table 5.1's order at the coarse levels, 1e-1 limits weak fronts too little.
/// One absolute term: `noise` = (1e-10 x the field's natural scale)^2 is added to the floor, so
/// that differences at the round-off level of the data (1e-16 of the scale) see the ideal weights.
/// Without it the scale-free weights follow the shape of round-off, and a symmetric collision
/// came out asymmetric by 1e-4 of its velocity (liu-relative likewise); with it, to 1e-10
/// (symmetry_test.cpp). Fronts of amplitude 1e-9 of the scale and above are limited as before.
/// The mirror (u_{i+1}, u_i, u_{i-1}, u_{i-2}) gives u_{i-1/2}^+.
struct Z4 {
  static constexpr double kappa = 1e-2;
  static constexpr double noise = 1e-10;  ///< relative to the field's scale (see z4_noise_floor)
  static constexpr double eps = 1e-300;   ///< only uniform data (all q = 0): ideal weights
};

/// `noise` for a field of natural scale `scale` (density: rho; pressure and stress: rho c^2;
/// velocity: c; the acoustic characteristic amplitudes: 1).
[[nodiscard]] constexpr double z4_noise_floor(double scale) noexcept { return Z4::noise * Z4::noise * scale * scale; }

[[nodiscard]] inline double weno3_z4(double um, double u0, double up, double upp, double noise = 0.0) noexcept {
  const double q0 = u0 - um, q1 = up - u0, q2 = upp - up;
  const double t = q2 - 2.0 * q1 + q0;
  const double tau = t * t;
  const double floor = Z4::kappa * (q0 * q0 + q1 * q1 + q2 * q2) + noise + Z4::eps;
  const double r0 = tau / (q0 * q0 + floor), r1 = tau / (q1 * q1 + floor);
  const double g0 = 1.0 + r0 * r0, g1 = 1.0 + r1 * r1;
  return u0 + 0.5 * (g0 * q0 + 2.0 * g1 * q1) / (g0 + 2.0 * g1);
}

/// WENO3 with the WENO3-Z indicator squared (`z-squared`): u_{i+1/2}^- from (u_{i-1}, u_i, u_{i+1},
/// u_{i+2}). The candidates, ideal weights, floor and noise are z4's; the global indicator is
/// Don & Borges' (2013) three-point tau = |beta_0 - beta_1| instead of z4's four-point third
/// difference:
///   alpha_k = d_k (1 + (tau / (beta_k + kappa S + noise))^2),   tau = |q0^2 - q1^2|.
/// Properties, against z4:
///  - a smeared shock (three or four cells) has tau of the order of its squared jump in every cell of
///    the transition, where z4's third difference can be small: the weights stay one-sided through
///    the whole shock, and the post-shock ringing that unloads a plastic zone inside its yield
///    surface (paper (2.9), radial return (3.40)) is not excited. Measured on tungsten onto
///    beryllium at 1000 m/s (N = 1600): yield deficit behind the plastic shock 2e-3 (z4: 0.45), star
///    stress error 1.5e-5 (z4: 1.5e-3);
///  - at a smooth extremum tau / beta is O(1), so the weights leave the ideal ones there and the
///    smooth accuracy test is second order (L1 orders 1.8-2.5 to N = 800, errors 100-200x z4's): the
///    price of the first property. `ep1d list` says so.
/// The mirror (u_{i+1}, u_i, u_{i-1}, u_{i-2}) gives u_{i-1/2}^+.
[[nodiscard]] inline double weno3_zsq(double um, double u0, double up, double upp, double noise = 0.0) noexcept {
  const double q0 = u0 - um, q1 = up - u0, q2 = upp - up;
  const double tau = std::abs(q0 * q0 - q1 * q1);
  const double floor = Z4::kappa * (q0 * q0 + q1 * q1 + q2 * q2) + noise + Z4::eps;
  const double r0 = tau / (q0 * q0 + floor), r1 = tau / (q1 * q1 + floor);
  const double g0 = 1.0 + r0 * r0, g1 = 1.0 + r1 * r1;
  return u0 + 0.5 * (g0 * q0 + 2.0 * g1 * q1) / (g0 + 2.0 * g1);
}

/// WENO3 with hybrid four-point weights (`z-hybrid`): z4's weights in smooth data, half z4's and half
/// z-squared's in a material that carries a strong jump, blended by a shock sensor read off the cells
/// (not off the reconstructed field):
///   g_k = (1 - b) g_k(z4) + b g_k(z-squared),   alpha_k = d_k g_k,
///   b = min(smoothstep((J - lo) / (hi - lo)), b_max),   J = max over the neighbouring cells j, j+1 of the
///   material of |u_{j+1} - u_j| / range(u) and |sigma_{j+1} - sigma_j| / range(sigma),
/// the ranges taken over the cells of the material (the segment): one blend for the material's
/// stencils in each stage. Why this separates the two cases z4 and z-squared cannot tell apart from
/// four cells:
///  - smooth data resolved by N cells per feature have neighbour jumps of O(1/N) of the field's
///    range (a sine over the domain: pi/N, 0.06 at N = 50): below lo from N ~ 100 on, so the smooth
///    accuracy scene gets z4 and its third order (L1 rho 1.3e-7 at N = 400 against z-squared's 9.5e-6);
///  - a captured shock that dominates its material's field has jumps of a third of the range or more
///    in the cells of its transition: z-squared's factors in the whole material. Not only near the
///    shock: z4's weights alone anywhere behind a plastic shock feed a ringing of the captured shock
///    that grows over the cells the shock travels and then imprints ~1e-4 of the yield stress on
///    each cell it passes, so a sensor over a finite window of cells about the stencil only delays
///    its onset to a finer N (the family's deep tier, verification/families/impacts.json, runs past
///    N = 3200 to hold this);
///  - z-squared also in the release fans of a shocked material, whose edges z4 rings at too;
///  - at most half of z-squared's factors (b_max): half damp that ringing, and z4's other half keeps
///    the shocks sharper and the smooth parts of a shocked material (fans, the states between a
///    precursor and its plastic shock) nearer z4's accuracy, where z-squared alone is second order.
///    Half is the better choice on most of the family's members and on the shock scenes' L1 errors
///    (those of the authors' own code are the bound there: verification/scenes/cards); all of
///    z-squared's factors leave less only behind the strongest shocks and on a few 300 m/s
///    members (reports/families.md).
/// The per-member figures, with z-squared's beside them, are in reports/families.md. The thresholds
/// were chosen on the family and the accuracy scene: a lower lo loses third order on smooth data at
/// moderate N, a higher one gains nothing on the family. The sensor is not scale-free in the sense of z4
/// (it compares a jump with its material), but it is invariant under the fields' units and offsets.
struct ZHybrid {
  static constexpr double lo = 0.03;    ///< J from which z-squared's factors enter
  static constexpr double hi = 0.1;     ///< J at which the smoothstep reaches 1
  static constexpr double b_max = 0.5;  ///< z-squared's largest share of the factors
};

/// Strong-shock flattening (`scheme.flattening=strong-shocks`, MODEL.md 4.1): in a material that can
/// yield, the WENO3 face increments of cell i are scaled by 1 - f, with f from the largest
/// compression jump J = |sigma_{j+1} - sigma_{j-1}| (u_{j+1} < u_{j-1}) over the cells j within
/// `reach` of i, relative to rho_i c_i^2 (a strain: the jump of a captured shock is its strain
/// jump times ~rho c^2). f rises linearly from 0 at `onset` to 1 at `full`.
///  - onset 1e-2 lies above every metal's yield strain Y0 / (2 mu) (at most 6.9e-3, tungsten), so an
///    elastic precursor, whose strain jump is at most twice that from a state on the opposite yield
///    surface, is flattened at most partly, and the paper's scenes (copper and aluminium at 20-100
///    m/s, strain jumps below 7e-3) not at all: their runs are the same bit for bit. A smooth
///    compression is flattened where its strain changes by more than 0.01 over two cells: the
///    accuracy scene (Table 5.1) at N = 50, not from N = 100 on;
///  - reach 2: the cells whose four-point stencils see the jump;
///  - only in a material that can yield: plasticity is what makes the state behind a shock depend
///    on the path through it (MODEL.md 1.8); a fluid's shock keeps the full reconstruction.
/// Chosen on the scene families (verification/families, reports/families.md): onset 3e-2 leaves
/// the 1000 m/s members' deficits as without it; reach 1 leaves ~30 % more behind the overdriven
/// ones for ~5 % less L1 at the wilkins impact.
struct ShockFlattening {
  static constexpr double onset = 1e-2;
  static constexpr double full = 2e-2;
  static constexpr std::size_t reach = 2;
};

/// The flattening fraction f of a cell from the largest compression jump about it and its rho c^2.
[[nodiscard]] constexpr double flattening_fraction(double jump, double rho_c2) noexcept {
  return std::clamp((jump / rho_c2 - ShockFlattening::onset) / (ShockFlattening::full - ShockFlattening::onset), 0.0, 1.0);
}

/// z-hybrid's blend b from the material's largest relative jump J (ZHybrid).
[[nodiscard]] constexpr double z_hybrid_blend(double jump) noexcept {
  const double t = std::clamp((jump - ZHybrid::lo) / (ZHybrid::hi - ZHybrid::lo), 0.0, 1.0);
  return std::min(t * t * (3.0 - 2.0 * t), ZHybrid::b_max);
}

[[nodiscard]] inline double weno3_zhybrid(double um, double u0, double up, double upp, double noise,
                                          double blend) noexcept {
  const double q0 = u0 - um, q1 = up - u0, q2 = upp - up;
  const double t = q2 - 2.0 * q1 + q0;
  const double floor = Z4::kappa * (q0 * q0 + q1 * q1 + q2 * q2) + noise + Z4::eps;
  const auto g = [&](double tau, double beta) {
    const double r = tau / (beta + floor);
    return 1.0 + r * r;
  };
  const double tz = t * t, ts = std::abs(q0 * q0 - q1 * q1);
  const double g0 = (1.0 - blend) * g(tz, q0 * q0) + blend * g(ts, q0 * q0);
  const double g1 = (1.0 - blend) * g(tz, q1 * q1) + blend * g(ts, q1 * q1);
  return u0 + 0.5 * (g0 * q0 + 2.0 * g1 * q1) / (g0 + 2.0 * g1);
}

/// Four fields at once (the characteristic or primitive components of one cell), for the sweeps.
using Arr4 = Eigen::Array<double, 4, 1>;

/// The two face values of cell i, x_{i-1/2}^+ (`minus`) and x_{i+1/2}^- (`plus`).
struct FacePair {
  Arr4 minus, plus;
};

/// The stencil geometry of cell i for WENO3 on a non-uniform mesh, per field: with the widths
/// h_{i-1}, h_i, h_{i+1} of the three cells (solver/CONVENTIONS.md, "WENO3 on the Lagrangian mesh"),
///   x_{i+1/2}^-: candidates u_i + l q0 and u_i + r q1, ideal weights (dp0, 1 - dp0),
///   x_{i-1/2}^+: candidates u_i - r q1 and u_i - l q0, ideal weights (dm0, 1 - dm0),
///   l = h_i / (h_{i-1} + h_i),  r = h_i / (h_i + h_{i+1}),
///   dp0 = h_{i+1} / (h_{i-1} + h_i + h_{i+1}),  dm0 = h_{i-1} / (h_{i-1} + h_i + h_{i+1}).
/// Each candidate is the linear function with the two cells' averages; the ideal weights make their
/// combination the face value of the quadratic with all three averages (exact for quadratics on any
/// mesh; reconstruction_test). A uniform mesh gives l = r = 1/2, dp0 = dm0 = 1/3: the paper's.
struct StencilGeometry {
  Arr4 l, r, dp0, dm0;
};

/// The geometry of one field from its three cell widths (or masses).
struct StencilWidths {
  double l, r, dp0, dm0;
};

/// The largest neighbour-to-cell width ratio the geometry takes; wider ratios are clipped to it. A
/// smooth mesh has ratios 1 + O(h) (1.013 on the accuracy scene at N = 50); ratios beyond 1.2 are
/// a discontinuity (a contact or a shock compresses the cells by its density ratio), where the
/// widths say nothing about the profile's shape and the extreme coefficients (l, r -> 0 or 1) only
/// extrapolate the one-sided candidate further. The value was chosen by the density overshoot of
/// Toro's tests 3-5 at N = 400 (hard scenes; reports/stability.md): clipping at 1.2 roughly halves
/// the unclipped overshoot on tests 3 and 4 and keeps test 5 at the uniform mesh's level.
inline constexpr double kMaxWidthRatio = 1.2;

[[nodiscard]] EP1D_INLINE StencilWidths stencil_widths(double hm, double h0, double hp) noexcept {
  hm = std::clamp(hm, h0 / kMaxWidthRatio, h0 * kMaxWidthRatio);
  hp = std::clamp(hp, h0 / kMaxWidthRatio, h0 * kMaxWidthRatio);
  const double inv_h = 1.0 / (hm + h0 + hp);
  return {h0 / (hm + h0), h0 / (h0 + hp), hp * inv_h, hm * inv_h};
}
[[nodiscard]] EP1D_INLINE StencilGeometry uniform_geometry(const StencilWidths& w) noexcept {
  return {Arr4::Constant(w.l), Arr4::Constant(w.r), Arr4::Constant(w.dp0), Arr4::Constant(w.dm0)};
}

/// The nonlinear parts of the weights of both faces, before the ideal weights: alpha = d_k x factor.
///   x_{i+1/2}^-: p0 (the candidate with q0) and p1 (with q1);
///   x_{i-1/2}^+: m0 (the candidate with q1, the mirror's q0) and m1 (with q0).
/// For js and liu alpha_k = d_k / B_k, cross-multiplied: p0 = B1, p1 = B0, m0 = B0, m1 = B1 (one
/// division a face). The mirror maps (q0, q1) to (-q1, -q0), so the faces share the indicators, swapped.
struct WeightFactors {
  Arr4 p0, p1, m0, m1;
};

/// The three-point weights' factors from q0 = u_i - u_{i-1}, q1 = u_{i+1} - u_i: the same weights as
/// weno3<W> (which stays the scalar reference: reconstruction_test compares the two).
template <WenoWeights W>
[[nodiscard]] EP1D_INLINE WeightFactors weno3_factors(const Arr4& q0, const Arr4& q1) noexcept {
  static_assert(!kFourPoint<W>, "four-point weights: four_point_factors<W>");
  if constexpr (W == WenoWeights::z) {
    // Don-Borges 2013 WENO-Z, eps = 1e-40: alpha_k = d_k (1 + tau / (beta_k + eps)).
    constexpr double eps = 1e-40;
    const Arr4 b0 = q0 * q0, b1 = q1 * q1;
    const Arr4 tau = (b0 - b1).abs();
    const Arr4 g0 = 1.0 + tau / (b0 + eps), g1 = 1.0 + tau / (b1 + eps);
    return {g0, g1, g1, g0};
  } else {
    Arr4 B0, B1;
    if constexpr (W == WenoWeights::js) {
      // Jiang-Shu, eps = 1e-6: B_k = (eps + beta_k)^2, beta_0 = q0^2, beta_1 = q1^2.
      constexpr double eps = 1e-6;
      B0 = (eps + q0 * q0).square();
      B1 = (eps + q1 * q1).square();
    } else {
      // Liu-Shen-Chen-Zeng 2018, power 1, eps = 1e-6: B_k = t_k^2 + eps (liu), or + eps (q0^2 + q1^2)
      // + 1e-200 (liu-relative); both floors are symmetric in the mirror, so the faces share them.
      constexpr double eps = 1e-6;
      const Arr4 sum = (q0 + q1).abs();
      const Arr4 t0 = sum - (3.0 * q0 - q1).abs();
      const Arr4 t1 = sum - (3.0 * q1 - q0).abs();
      Arr4 floor = Arr4::Constant(eps);
      if constexpr (W == WenoWeights::liu_relative) floor = eps * (q0 * q0 + q1 * q1) + 1e-200;
      B0 = t0 * t0 + floor;
      B1 = t1 * t1 + floor;
    }
    return {B1, B0, B0, B1};
  }
}

/// The four-point weights' factors (weno3_z4 and weno3_zsq are the scalar references), from the
/// differences qm = u_{i-1} - u_{i-2}, q0, q1 and qp = u_{i+2} - u_{i+1}, and each field's noise
/// floor (z4_noise_floor). z4: each face has its own tau (the four cells about it); z-squared: both
/// faces share tau = |q0^2 - q1^2|; z-hybrid: the two factors blended by `blend` (weno3_zhybrid; the
/// others ignore it). The betas are shared, swapped.
template <WenoWeights W>
[[nodiscard]] EP1D_INLINE WeightFactors four_point_factors(const Arr4& qm, const Arr4& q0, const Arr4& q1,
                                                           const Arr4& qp, const Arr4& noise,
                                                           double blend = 0.0) noexcept {
  static_assert(kFourPoint<W>);
  const Arr4 b0 = q0 * q0, b1 = q1 * q1;
  const Arr4 fm = Z4::kappa * (qm * qm + b0 + b1) + noise + Z4::eps, fp = Z4::kappa * (b0 + b1 + qp * qp) + noise + Z4::eps;
  // x_{i+1/2}^-: candidates with q0 (beta = q0^2) and q1 (beta = q1^2); x_{i-1/2}^+: the mirror,
  // candidates with q1 (beta = q1^2) and q0 (beta = q0^2).
  const auto factors = [&](const Arr4& tm, const Arr4& tp) EP1D_LAMBDA_INLINE -> WeightFactors {
    return {1.0 + (tp / (b0 + fp)).square(), 1.0 + (tp / (b1 + fp)).square(), 1.0 + (tm / (b1 + fm)).square(),
            1.0 + (tm / (b0 + fm)).square()};
  };
  const auto z4 = [&]() EP1D_LAMBDA_INLINE {
    return factors((q1 - 2.0 * q0 + qm).square(), (qp - 2.0 * q1 + q0).square());
  };
  const auto z_squared = [&]() EP1D_LAMBDA_INLINE {
    const Arr4 t = (b0 - b1).abs();
    return factors(t, t);
  };
  if constexpr (W == WenoWeights::z4) {
    return z4();
  } else if constexpr (W == WenoWeights::z_squared) {
    return z_squared();
  } else {
    const WeightFactors z = z4();
    if (blend <= 0.0) return z;
    const WeightFactors q = z_squared();
    const double a = 1.0 - blend;
    return {a * z.p0 + blend * q.p0, a * z.p1 + blend * q.p1, a * z.m0 + blend * q.m0, a * z.m1 + blend * q.m1};
  }
}

/// Both faces of cell i as increments over u_i on a uniform mesh (l = r = 1/2, d0 = 1/3, d1 = 2/3),
/// cross-multiplied: (p0 q0 + 2 p1 q1) / (2 (p0 + 2 p1)).
[[nodiscard]] EP1D_INLINE FacePair combine_uniform(const WeightFactors& f, const Arr4& q0, const Arr4& q1) noexcept {
  return {-0.5 * (f.m0 * q1 + 2.0 * f.m1 * q0) / (f.m0 + 2.0 * f.m1), 0.5 * (f.p0 * q0 + 2.0 * f.p1 * q1) / (f.p0 + 2.0 * f.p1)};
}

/// Both faces of cell i as increments over u_i with the stencil's own geometry (StencilGeometry).
[[nodiscard]] EP1D_INLINE FacePair combine(const WeightFactors& f, const Arr4& q0, const Arr4& q1,
                                           const StencilGeometry& g) noexcept {
  const Arr4 ap0 = g.dp0 * f.p0, ap1 = (1.0 - g.dp0) * f.p1;
  const Arr4 am0 = g.dm0 * f.m0, am1 = (1.0 - g.dm0) * f.m1;
  const Arr4 lq0 = g.l * q0, rq1 = g.r * q1;
  return {-(am0 * rq1 + am1 * lq0) / (am0 + am1), (ap0 * lq0 + ap1 * rq1) / (ap0 + ap1)};
}

/// Both faces of cell i as increments over u_i, four fields at a time, from the one-sided differences
/// q0 = u_i - u_{i-1}, q1 = u_{i+1} - u_i, on a uniform mesh.
template <WenoWeights W>
[[nodiscard]] EP1D_INLINE FacePair weno3_increments(const Arr4& q0, const Arr4& q1) noexcept {
  return combine_uniform(weno3_factors<W>(q0, q1), q0, q1);
}

/// As weno3_increments, with four-point weights (qm, qp: the outer differences; see four_point_factors).
template <WenoWeights W>
[[nodiscard]] EP1D_INLINE FacePair four_point_increments(const Arr4& qm, const Arr4& q0, const Arr4& q1, const Arr4& qp,
                                                         const Arr4& noise, double blend = 0.0) noexcept {
  return combine_uniform(four_point_factors<W>(qm, q0, q1, qp, noise, blend), q0, q1);
}

/// Both faces of cell i, any weights, with or without the stencil's geometry: the sweeps' entry point.
/// qm and qp are read by the four-point weights only, `blend` by z-hybrid only.
template <WenoWeights W, bool Uniform>
[[nodiscard]] EP1D_INLINE FacePair face_increments(const Arr4& qm, const Arr4& q0, const Arr4& q1, const Arr4& qp,
                                                   const Arr4& noise, const StencilGeometry& g,
                                                   double blend = 0.0) noexcept {
  WeightFactors f;
  if constexpr (kFourPoint<W>) f = four_point_factors<W>(qm, q0, q1, qp, noise, blend);
  else f = weno3_factors<W>(q0, q1);
  if constexpr (Uniform) return combine_uniform(f, q0, q1);
  else return combine(f, q0, q1, g);
}

template <WenoWeights W>
[[nodiscard]] inline double four_point(double um, double u0, double up, double upp, double noise,
                                       double blend = 0.0) noexcept {
  static_assert(kFourPoint<W>);
  if constexpr (W == WenoWeights::z4) return weno3_z4(um, u0, up, upp, noise);
  else if constexpr (W == WenoWeights::z_squared) return weno3_zsq(um, u0, up, upp, noise);
  else return weno3_zhybrid(um, u0, up, upp, noise, blend);
}

/// Both face values of cell i from (u_{i-1}, u_i, u_{i+1}), four fields at a time.
template <WenoWeights W>
[[nodiscard]] EP1D_INLINE FacePair weno3_faces(const Arr4& um, const Arr4& u0, const Arr4& up) noexcept {
  const FacePair d = weno3_increments<W>(u0 - um, up - u0);
  return {u0 + d.minus, u0 + d.plus};
}

// ---- The eigensystem of J (3.3)-(3.8), corrected per MODEL.md 2.13 ----------------------------

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

/// Conserved-per-volume variables Q = (rho, rho u, rho E, s) of a primitive state (own EOS).
template <LinearEos E>
[[nodiscard]] inline Vec4 conserved(const Medium<E>& m, const State& w) noexcept {
  const double e = internal_energy(m.eos, w.rho, w.p);
  return Vec4(w.rho, w.rho * w.u, w.rho * (e + 0.5 * w.u * w.u), w.s);
}

/// The primitive state of Q (own EOS): u = Q1/Q0, e = Q2/Q0 - u^2/2, p = A + B e.
template <LinearEos E, class Q4>
[[nodiscard]] EP1D_INLINE State primitive(const Medium<E>& m, const Q4& q) noexcept {
  const double rho = q[0];
  const double u = q[1] / rho;
  const double e = q[2] / rho - 0.5 * u * u;
  return {rho, u, pressure(m.eos, rho, e), q[3]};
}

/// J(Q) of (3.3) with row 4 as in MODEL.md 2.13: (4 mu u / (3 rho), -4 mu / (3 rho), 0, u).
/// Gamma = B / rho; "dp/drho" of (3.3) is the derivative at constant e, A' + B' e; h = E + (p - s)/rho.
template <LinearEos E>
[[nodiscard]] inline Mat4 jacobian(const Medium<E>& m, const State& w) noexcept {
  const LinearInE l = m.eos.linear(w.rho);
  const double e = (w.p - l.A) / l.B;
  const double u = w.u, rho = w.rho;
  const double gam = l.B / rho;
  const double dp_drho_e = l.dA_drho + l.dB_drho * e;
  const double p_rho = dp_drho_e + gam * (0.5 * u * u - e);  // dp/drho at constant (rho u, rho E)
  const double h = e + 0.5 * u * u + (w.p - w.s) / rho;
  const double k = 4.0 * m.mu / (3.0 * rho);
  Mat4 j;
  j << 0.0, 1.0, 0.0, 0.0,
      -u * u + p_rho, u * (2.0 - gam), gam, -1.0,
      u * (p_rho - h), h - gam * u * u, (1.0 + gam) * u, -u,
      k * u, -k, 0.0, u;
  return j;
}

/// The characteristic projection of a cell in closed form: L_Q = L_V M^{-1} and R_Q = M R_V (see the
/// file comment) applied factor by factor, each factor sparse, instead of as dense 4x4 products
/// (about 30 flops per projection instead of 2 x 64 to form the matrices plus 16 per product).
/// eigensystem() builds its matrices from the same coefficients; reconstruction_test checks both
/// against each other and J R = R Lambda.
struct CharacteristicBasis {
  double rho, u, c, S2;
  double shear;         ///< 4 mu / 3
  double inv_rho;
  double rho_over_B;    ///< rho / (dp/de): M row 3's p entry
  double p_rho, gam;    ///< M^{-1} row 3: dp/drho at constant (rho u, rho E), and Gamma = B / rho
  double e_rho;         ///< M row 3: d(rho E)/drho at constant (u, p)
  double ic2, half_ic, half_irc2;

  /// W = L_Q dQ.
  [[nodiscard]] EP1D_INLINE Arr4 to_characteristic(const Arr4& dq) const noexcept {
    // Step 1: dV = M^{-1} dQ (only the u and p rows are not the identity).
    const double dv1 = (dq[1] - u * dq[0]) * inv_rho;
    const double dv2 = p_rho * dq[0] + gam * (dq[2] - u * dq[1]);
    // Step 2: W = L_V dV.
    const double dps = half_irc2 * (dv2 - dq[3]);
    Arr4 w;
    w << dq[0] - ic2 * (dv2 - dq[3]), dv2 - S2 * ic2 * (dv2 - dq[3]), dps - half_ic * dv1, dps + half_ic * dv1;
    return w;
  }
  /// dQ = R_Q W.
  [[nodiscard]] EP1D_INLINE Arr4 from_characteristic(const Arr4& w) const noexcept {
    // Step 1: dV = R_V W.
    const double acoustic = w[2] + w[3];
    const double dv0 = w[0] + rho * acoustic;
    const double dv1 = c * (w[3] - w[2]);
    const double dv2 = w[1] + rho * S2 * acoustic;
    // Step 2: dQ = M dV.
    Arr4 dq;
    dq << dv0, u * dv0 + rho * dv1, e_rho * dv0 + rho * u * dv1 + rho_over_B * dv2, w[1] - shear * acoustic;
    return dq;
  }
};

/// The basis at the state w of cell i (own EOS).
template <LinearEos E>
[[nodiscard]] EP1D_INLINE CharacteristicBasis characteristic_basis(const Medium<E>& m, const State& w) noexcept {
  const LinearInE l = m.eos.linear(w.rho);
  const double rho = w.rho, u = w.u;
  const double e = (w.p - l.A) / l.B;
  const double dp_drho_e = l.dA_drho + l.dB_drho * e;
  const double gam = l.B / rho;
  const double S2 = dp_drho_e + (w.p - w.s) * l.B / (rho * rho);
  const double shear = 4.0 * m.mu / 3.0;
  const double c2 = S2 + shear / rho;
  const double c = std::sqrt(c2);
  return {rho,
          u,
          c,
          S2,
          shear,
          1.0 / rho,
          rho / l.B,
          dp_drho_e + gam * (0.5 * u * u - e),
          gam,
          e + 0.5 * u * u - rho * dp_drho_e / l.B,
          1.0 / c2,
          0.5 / c,
          0.5 / (rho * c2)};
}

struct EigenSystem {
  Mat4 right;   ///< columns r_1..r_4 (R of (4.8))
  Mat4 left;    ///< rows l_1..l_4, left * right = I (L of (4.7))
  Vec4 lambda;  ///< (u, u, u - c, u + c) (3.4)
};

/// Right and left eigenvectors of J at the state w of cell i (analytic; see the file comment), as
/// dense matrices built from characteristic_basis's coefficients (tests and diagnostics; the
/// sweeps use the basis directly).
template <LinearEos E>
[[nodiscard]] inline EigenSystem eigensystem(const Medium<E>& m, const State& w) noexcept {
  const CharacteristicBasis b = characteristic_basis(m, w);
  const double rho = b.rho, u = b.u, c = b.c, S2 = b.S2, shear = b.shear;
  // Step 1: R_V, columns for lambda = u (density jump), u (p and s jump together: sigma and u
  // continuous, (3.10)), u - c, u + c.
  Mat4 rv;
  rv << 1.0, 0.0, rho, rho,
      0.0, 0.0, -c, c,
      0.0, 1.0, rho * S2, rho * S2,
      0.0, 1.0, -shear, -shear;
  // Step 2: L_V = R_V^{-1} in closed form.
  Mat4 lv;
  lv << 1.0, 0.0, -b.ic2, b.ic2,
      0.0, 0.0, 1.0 - S2 * b.ic2, S2 * b.ic2,
      0.0, -b.half_ic, b.half_irc2, -b.half_irc2,
      0.0, b.half_ic, b.half_irc2, -b.half_irc2;
  // Step 3: M = dQ/dV and M^{-1} = dV/dQ.
  Mat4 mq;
  mq << 1.0, 0.0, 0.0, 0.0,
      u, rho, 0.0, 0.0,
      b.e_rho, rho * u, b.rho_over_B, 0.0,
      0.0, 0.0, 0.0, 1.0;
  Mat4 mv;
  mv << 1.0, 0.0, 0.0, 0.0,
      -u * b.inv_rho, b.inv_rho, 0.0, 0.0,
      b.p_rho, -b.gam * u, b.gam, 0.0,
      0.0, 0.0, 0.0, 1.0;
  return {mq * rv, lv * mv, Vec4(u, u, u - c, u + c)};
}

}  // namespace ep1d::scheme
