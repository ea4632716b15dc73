// ep1d/riemann/mhllcep.hpp — MHLLCEP: the multi-material HLLC-type Riemann solver with elastic and
// plastic waves.
//
// References: Liu, Cheng & Li (2019), sections 3.5-3.6 ("the paper"): (3.33)-(3.37) predictor,
// (3.45)-(3.60) yield state behind an elastic precursor, (3.61)-(3.93) corrector, summary 3.6.
// Resolutions of the paper's typos (MODEL.md section 2): item 1 (sign of u-tilde: the summary's),
// item 2 (case-4 ordering: precursors outermost), item 7 (the Hugoniot also on the tension branch),
// item 10 (a state within round-off of the yield surface counts as yielded).
//
// Structure (Fig. 1-4): up to two elastic precursors L -> L~, R -> R~ (exact Rankine-Hugoniot to
// the yield density), then HLLC waves lambda_l, lambda_r from L~, R~ to the star states, and the
// contact u*. sigma*_l = sigma*_r by construction (3.18); p* and s* may jump at the contact.
//
// The wave speeds are a policy: `PaperSpeedPolicy` implements the `paper` and `plastic-aware`
// strategies, `ExactShockPolicy` (exact_shock.hpp) the `exact-shock` one. A policy has
//   SpeedPair predictor(const State& l, const State& r) const;                 // step 1 speeds
//   SpeedPair corrector(const State& l~, const State& r~, bool plastic_l, bool plastic_r) const;
// and optionally (the exact-shock policy only)
//   PlasticClassification classification() const;   // overrides Step 2's classification
#pragma once

#include <cmath>
#include <concepts>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/core/strength.hpp"
#include "ep1d/riemann/exact_shock.hpp"
#include "ep1d/riemann/riemann.hpp"
#include "ep1d/riemann/wave_speeds.hpp"

namespace ep1d {

template <class P>
concept ClassifyingSpeedPolicy = requires(const P& p) {
  { p.classification() } -> std::same_as<PlasticClassification>;
};

/// A policy whose corrector, given L~ = L and R~ = R (no plastic wave), returns exactly its predictor's
/// speeds declares `repeats_predictor = true`; MHLLCEP then reuses Step 1 for Step 3 (bit-identical).
template <class P>
concept RepeatingSpeedPolicy = P::repeats_predictor;

/// The `paper` and `plastic-aware` wave-speed strategies as an MHLLCEP speed policy. `Strategy` is
/// WaveSpeeds (chosen at run time) or WaveSpeedsTag<S> (fixed at compile time: the scheme's sweeps).
template <LinearEos EL, LinearEos ER, class Strategy = WaveSpeeds>
struct PaperSpeedPolicy {
  static constexpr bool repeats_predictor = true;
  const Medium<EL>& ml;
  const Medium<ER>& mr;
  Strategy strategy;

  [[nodiscard]] SpeedPair predictor(const State& l, const State& r) const noexcept {
    return estimate_wave_speeds(l, r, ml, mr, strategy);  // (3.37)
  }
  [[nodiscard]] SpeedPair corrector(const State& l, const State& r, bool plastic_l, bool plastic_r) const noexcept {
    // (3.63)/(3.77)/(3.85). A yield state L~ sits on the yield surface, so plastic-aware uses c_pl there.
    const bool pa = WaveSpeeds(strategy) == WaveSpeeds::plastic_aware;
    const double c_l = std::sqrt(pa && (plastic_l || at_yield(ml, l.s)) ? plastic_sound_speed2(ml, l)
                                                                        : elastic_sound_speed2(ml, l));
    const double c_r = std::sqrt(pa && (plastic_r || at_yield(mr, r.s)) ? plastic_sound_speed2(mr, r)
                                                                        : elastic_sound_speed2(mr, r));
    return davis_bounds(l.u, c_l, r.u, c_r);
  }
};

namespace mhllcep_detail {

/// HLLC contact speed from the two linear momentum relations sigma* = sigma_K - m_K (u* - u_K),
/// m_K = rho_K (lambda_K - u_K): (3.33) / (3.61) / (3.75) / (3.86).
[[nodiscard]] inline double contact_speed(const State& l, const State& r, double lambda_l, double lambda_r) noexcept {
  const double m_l = l.rho * (lambda_l - l.u);
  const double m_r = r.rho * (lambda_r - r.u);
  return (l.sigma() - r.sigma() + m_l * l.u - m_r * r.u) / (m_l - m_r);
}

/// Density behind an HLLC wave of speed lambda from state K (mass jump condition): (3.34) / (3.62).
[[nodiscard]] inline double star_density(const State& k, double lambda, double u_star) noexcept {
  return k.rho * (k.u - lambda) / (u_star - lambda);
}

/// The state behind an elastic precursor that takes K to the yield surface (3.45)-(3.60), with the
/// summary's signs (MODEL.md section 2 item 1). `side` = -1 for a left (1-)wave, +1 for a right (3-)wave.
/// Returns the yield state and the precursor speed (3.50).
struct YieldState {
  State w;
  double lambda;  ///< precursor speed (3.50)
};

template <LinearEos E>
[[nodiscard]] inline YieldState yield_state(const Medium<E>& m, const State& k, double e_k, bool compression,
                                               double side) noexcept {
  // Step 2a (3.48)-(3.49): s~ on the yield surface; rho~ from the elastic path (3.26).
  const double s_y = compression ? -m.s_yield() : m.s_yield();
  const double rho_y = elastic_density_at(s_y, k.s, k.rho, m.mu);
  // (3.56)-(3.58) for any p = A + B e: e~ - e_K = -(sigma_K + sigma~) tau / 2, tau = 1/rho_K - 1/rho~
  // (tau = 1/t of (3.54)); sigma~ = -(A + B e~) + s~ is linear in e~, so e~ in closed form.
  const double tau = 1.0 / k.rho - 1.0 / rho_y;
  const LinearInE lin = m.eos.linear(rho_y);
  const double e_y = (e_k - 0.5 * tau * (k.sigma() + s_y - lin.A)) / (1.0 - 0.5 * tau * lin.B);
  const double p_y = lin.A + lin.B * e_y;
  const double sigma_y = -p_y + s_y;
  // (3.59)-(3.60), summary signs: a left wave slows the material on compression, a right wave speeds it.
  const double du = std::sqrt(std::fmax(0.0, (k.sigma() - sigma_y) * tau));
  const double u_y = compression ? k.u + side * du : k.u - side * du;
  // (3.50) precursor speed from the mass jump.
  const double lambda = (rho_y * u_y - k.rho * k.u) / (rho_y - k.rho);
  return {{rho_y, u_y, p_y, s_y}, lambda};
}

}  // namespace mhllcep_detail

/// MHLLCEP with an explicit speed policy (see the file comment). EP1D_INLINE: the scheme's face loop
/// reads only u* and sigma*, and inlining lets the compiler drop the diagnostic star states it does
/// not read (their EOS calls) and fold the speed strategy.
template <LinearEos EL, LinearEos ER, class SpeedPolicy>
[[nodiscard]] EP1D_INLINE RiemannResult mhllcep_solve(const State& l, const State& r, const Medium<EL>& ml,
                                                      const Medium<ER>& mr, const SpeedPolicy& speeds) noexcept {
  using namespace mhllcep_detail;
  RiemannResult out;

  // Step 1 (3.33)-(3.37): predict the star state assuming no plastic wave (Assumption 1).
  const SpeedPair pred = speeds.predictor(l, r);
  const double u_hat = contact_speed(l, r, pred.lambda_left, pred.lambda_right);
  const double rho_hat_l = star_density(l, pred.lambda_left, u_hat);
  const double rho_hat_r = star_density(r, pred.lambda_right, u_hat);

  // Step 1c (3.36): deviators along the elastic path; Step 2 (3.6, item 2): a side carries a plastic
  // wave when its state is inside the yield surface and the predicted star deviator is not.
  bool yielded_hat_l = false, yielded_hat_r = false;
  bool compression_l = rho_hat_l > l.rho, compression_r = rho_hat_r > r.rho;
  double s_hat_l = 0.0, s_hat_r = 0.0;
  if (ml.strength) {
    s_hat_l = elastic_deviator(l.s, l.rho, rho_hat_l, ml.mu);
    yielded_hat_l = std::abs(s_hat_l) >= ml.s_yield();
    out.plastic_left = yielded_hat_l && !at_yield(ml, l.s);
  }
  if (mr.strength) {
    s_hat_r = elastic_deviator(r.s, r.rho, rho_hat_r, mr.mu);
    yielded_hat_r = std::abs(s_hat_r) >= mr.s_yield();
    out.plastic_right = yielded_hat_r && !at_yield(mr, r.s);
  }
  if constexpr (ClassifyingSpeedPolicy<SpeedPolicy>) {
    // exact-shock: the policy knows the exact wave structure (see PlasticClassification).
    const PlasticClassification c = speeds.classification();
    out.plastic_left = ml.strength && c.plastic_left;
    out.plastic_right = mr.strength && c.plastic_right;
    yielded_hat_l = c.yielded_left;
    yielded_hat_r = c.yielded_right;
    compression_l = c.compression_left;
    compression_r = c.compression_right;
  }

  // Step 3d-3e (3.92)-(3.93), shared by both paths below: sigma* from the left momentum relation
  // (equal to the right one by (3.86)); p = s - sigma on each side; e from each side's EOS. The
  // energies are diagnostics: a caller that reads only u* and sigma* (the scheme) never computes them,
  // provided this lambda is inlined too (EP1D_LAMBDA_INLINE, and with_energy forced inline: out of
  // line, GCC computes both energies at every face of the scheme's loop).
  const auto finish = [&](const State& lt, const State& rt, SpeedPair corr, double u_star, double rho_l,
                          double rho_r, double s_l, double s_r) EP1D_LAMBDA_INLINE {
    const double sigma_star = lt.sigma() - lt.rho * (corr.lambda_left - lt.u) * (u_star - lt.u);
    const double p_l = s_l - sigma_star;
    const double p_r = s_r - sigma_star;
    out.yield_left = with_energy(ml, lt);
    out.yield_right = with_energy(mr, rt);
    out.u_star = u_star;
    out.sigma_star = sigma_star;
    out.sigma_star_right = sigma_star;
    out.left_star = {rho_l, u_star, p_l, s_l, internal_energy(ml.eos, rho_l, p_l)};
    out.right_star = {rho_r, u_star, p_r, s_r, internal_energy(mr.eos, rho_r, p_r)};
    out.lambda_left = corr.lambda_left;
    out.lambda_right = corr.lambda_right;
  };

  if constexpr (RepeatingSpeedPolicy<SpeedPolicy>) {
    if (!out.plastic_left && !out.plastic_right) {
      // Step 3 without a plastic wave: L~ = L and R~ = R, so the corrector (3.85)-(3.87) repeats the
      // predictor (3.33)-(3.36) operation for operation; Step 3c's elastic deviators are Step 1c's.
      // Reusing them is bit-identical and halves the work on the elastic path (the common case).
      const double s_l = ml.strength ? radial_return(yielded_hat_l ? l.s : s_hat_l, ml.Y0) : 0.0;
      const double s_r = mr.strength ? radial_return(yielded_hat_r ? r.s : s_hat_r, mr.Y0) : 0.0;
      finish(l, r, pred, u_hat, rho_hat_l, rho_hat_r, s_l, s_r);
      return out;
    }
  }

  State lt = l, rt = r;  // L~, R~ (= L, R without a plastic wave)
  if (out.plastic_left) {
    // Step 2a (3.45)-(3.60): the state behind the left elastic precursor.
    const auto y = yield_state(ml, l, internal_energy(ml.eos, l.rho, l.p), compression_l, -1.0);
    lt = y.w;
    out.lambda_precursor_left = y.lambda;
  }
  if (out.plastic_right) {
    // Step 2b (3.71)-(3.74): the state behind the right elastic precursor.
    const auto y = yield_state(mr, r, internal_energy(mr.eos, r.rho, r.p), compression_r, +1.0);
    rt = y.w;
    out.lambda_precursor_right = y.lambda;
  }

  // Step 3a (3.85)-(3.86): corrector speeds from L~, R~, and the contact.
  const SpeedPair corr = speeds.corrector(lt, rt, out.plastic_left, out.plastic_right);
  const double u_star = contact_speed(lt, rt, corr.lambda_left, corr.lambda_right);
  // Step 3b (3.87): densities behind the inner waves.
  const double rho_l = star_density(lt, corr.lambda_left, u_star);
  const double rho_r = star_density(rt, corr.lambda_right, u_star);

  // Step 3c (summary 3.6, (3.64)/(3.78)/(3.88)-(3.91)): a side whose predicted deviator reached the
  // yield surface keeps s~ (the yield value, or the input's own yield-surface value); otherwise the
  // elastic path from L~; then the radial return (3.40).
  double s_l = 0.0, s_r = 0.0;
  if (ml.strength)
    s_l = radial_return(yielded_hat_l ? lt.s : elastic_deviator(lt.s, lt.rho, rho_l, ml.mu), ml.Y0);
  if (mr.strength)
    s_r = radial_return(yielded_hat_r ? rt.s : elastic_deviator(rt.s, rt.rho, rho_r, mr.mu), mr.Y0);
  finish(lt, rt, corr, u_star, rho_l, rho_r, s_l, s_r);
  return out;
}

/// MHLLCEP behind the one Riemann signature. The wave-speed strategy picks the speed policy at
/// compile time: `PaperSpeedPolicy` for paper and plastic-aware, `ExactShockPolicy` for exact-shock
/// (a full exact Riemann solve per call, ~2-13 us: meant for verification and references, not a
/// hot-loop path). A run-time `WaveSpeeds` is dispatched once here onto the same compile-time paths.
struct MhllcepSolver {
  static constexpr std::string_view name = "mhllcep";
  /// `Strategy`: WaveSpeeds, or WaveSpeedsTag<S> to fix it at compile time (wave_speeds.hpp).
  template <LinearEos EL, LinearEos ER, class Strategy = WaveSpeeds>
  [[nodiscard]] EP1D_INLINE RiemannResult operator()(const State& l, const State& r, const Medium<EL>& ml,
                                                     const Medium<ER>& mr, Strategy strategy) const {
    return with_speed_policy(strategy, [&](auto tag) EP1D_LAMBDA_INLINE {
      if constexpr (decltype(tag)::value == WaveSpeeds::exact_shock) {
        return mhllcep_solve(l, r, ml, mr, exact_shock_policy(l, r, to_material(ml), to_material(mr)));
      } else {
        return mhllcep_solve(l, r, ml, mr, PaperSpeedPolicy<EL, ER, decltype(tag)>{ml, mr, tag});
      }
    });
  }
};

}  // namespace ep1d
