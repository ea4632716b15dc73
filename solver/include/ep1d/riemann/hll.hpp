// ep1d/riemann/hll.hpp — the HLL two-wave solver (no contact wave, no plastic wave): the first of
// the two classic baselines MHLLCEP and HLLCE are compared with.
//
// References: Harten, Lax & van Leer (1983), SIAM Rev. 25(1) 35-61; Toro (2009), section 10.3;
// MODEL.md 3.5 (the derivation in the Lagrangian setting, Eqs. B1-B8). Conventions: CONVENTIONS.md
// (sigma = s - p, tension positive; mass fluxes m_K = rho_K (lambda_K - u_K)).
//
// One intermediate state between the two waves: the integral average of the Riemann fan (B3), the
// same whether it is taken in x or in the mass coordinate. The scheme's node needs (u*, sigma*): u*
// is the velocity of that state (B4), the node being the particle path through it; sigma* is the
// momentum component of the HLL flux through that particle path, without the mass flux the HLL fan
// carries across it (B5). With the same two speeds, (u*, sigma*) are then MHLLCEP's predictor (3.33)
// and HLLCE's without its clamp (MODEL.md 3.5, B6): in a Lagrangian scheme, which reads only u* and
// sigma*, the missing contact wave does not show; the missing plastic wave does. The star states
// (left_star, right_star) are that one state (a mixture at a material interface), with each side's
// EOS and yield surface: they are diagnostics, not a jump solution of either side.
#pragma once

#include <cmath>
#include <string_view>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/core/strength.hpp"
#include "ep1d/riemann/exact_shock.hpp"
#include "ep1d/riemann/riemann.hpp"
#include "ep1d/riemann/wave_speeds.hpp"

namespace ep1d {

namespace hll_detail {

/// A deviator beyond the yield surface by more than at_yield's round-off band (MODEL.md section 2
/// item 10): the same band, on the other side of the surface, so that equal states at yield (whose
/// HLL density is theirs to an ulp) are not reported plastic.
template <LinearEos E>
[[nodiscard]] inline bool beyond_yield(const Medium<E>& m, double s) noexcept {
  constexpr double tol = 1e-12;
  return m.plastic() && std::abs(s) > m.s_yield() + tol * (m.s_yield() + m.mu);
}

}  // namespace hll_detail

/// The two-wave solution from the mass fluxes a_l = rho_l (lambda_l - u_l) < 0 < a_r = rho_r
/// (lambda_r - u_r) and the two wave speeds (reported as lambda_left / lambda_right). EP1D_INLINE: the
/// scheme reads u* and sigma* only, which need none of Steps 3-5.
template <LinearEos EL, LinearEos ER>
[[nodiscard]] EP1D_INLINE RiemannResult hll_mass_solve(const State& l, const State& r, const Medium<EL>& ml,
                                                       const Medium<ER>& mr, double a_l, double a_r,
                                                       double lambda_l, double lambda_r) noexcept {
  RiemannResult out;
  const double sig_l = l.sigma(), sig_r = r.sigma();
  const double width = a_r - a_l;  // > 0: the fan's width in the mass coordinate per unit time

  // Step 1 (MODEL.md 3.5, Eq. B4): u*, the velocity of the HLL state (the two-impedance acoustic
  // formula).
  const double u_star = (a_r * r.u - a_l * l.u + (sig_r - sig_l)) / width;
  // Step 2 (MODEL.md 3.5, Eq. B5): sigma*, minus the momentum component of the HLL flux through the
  // particle path, written symmetrically (the mirror image a_l <-> -a_r, u -> -u maps it term by term).
  const double sigma_star = (a_r * sig_l - a_l * sig_r - a_l * a_r * (r.u - l.u)) / width;

  // Step 3 (MODEL.md 3.5, Eq. B3): the HLL state's specific volume and total energy (the fan
  // averages; the x- and m-averages agree, B3'), and its internal energy.
  const double tau_star = (a_r / r.rho - a_l / l.rho + (r.u - l.u)) / width;
  const double rho_star = 1.0 / tau_star;
  const double e_tot_l = internal_energy(ml.eos, l.rho, l.p) + 0.5 * l.u * l.u;
  const double e_tot_r = internal_energy(mr.eos, r.rho, r.p) + 0.5 * r.u * r.u;
  const double e_tot_star = (a_r * e_tot_r - a_l * e_tot_l + (sig_r * r.u - sig_l * l.u)) / width;
  const double e_star = e_tot_star - 0.5 * u_star * u_star;

  // Step 4 (MODEL.md 3.5, Eq. B7): the deviator, the fan average of q = s + (4/3) mu ln rho (constant
  // along particle paths: the elastic law (3.26) in conservation form): each side's elastic path to
  // rho*, mass-weighted; then the radial return (3.40) with each side's own Y0 (a fluid carries s = 0).
  const double sh_l = ml.strength ? elastic_deviator(l.s, l.rho, rho_star, ml.mu) : 0.0;
  const double sh_r = mr.strength ? elastic_deviator(r.s, r.rho, rho_star, mr.mu) : 0.0;
  const double s_star = (a_r * sh_r - a_l * sh_l) / width;
  const double s_l = ml.strength ? radial_return(s_star, ml.Y0) : 0.0;
  const double s_r = mr.strength ? radial_return(s_star, mr.Y0) : 0.0;

  // Step 5 (MODEL.md 3.5, Eq. B8): one state on both sides of the (absent) contact; p from each side's
  // EOS.
  out.u_star = u_star;
  out.sigma_star = sigma_star;
  out.sigma_star_right = sigma_star;
  out.left_star = {rho_star, u_star, pressure(ml.eos, rho_star, e_star), s_l, e_star};
  out.right_star = {rho_star, u_star, pressure(mr.eos, rho_star, e_star), s_r, e_star};
  out.lambda_left = lambda_l;
  out.lambda_right = lambda_r;
  // No plastic wave: a side is reported plastic when the radial return acted on its star deviator
  // (as HLLCE reports it); there is no precursor (lambda_precursor_* stay NaN).
  out.plastic_left = ml.strength && hll_detail::beyond_yield(ml, s_star);
  out.plastic_right = mr.strength && hll_detail::beyond_yield(mr, s_star);
  out.yield_left = with_energy(ml, l);
  out.yield_right = with_energy(mr, r);
  return out;
}

/// HLL from a pair of wave speeds (MODEL.md 3.5, Eqs. B1-B2): the strategy's, or Rusanov's symmetric
/// pair (rusanov.hpp).
template <LinearEos EL, LinearEos ER>
[[nodiscard]] EP1D_INLINE RiemannResult hll_solve(const State& l, const State& r, const Medium<EL>& ml,
                                                  const Medium<ER>& mr, SpeedPair speeds) noexcept {
  // Step 0 (MODEL.md 3.5, Eq. B2): mass fluxes through the two waves (a_l < 0 < a_r for the
  // strategies' speeds).
  const double a_l = l.rho * (speeds.lambda_left - l.u);
  const double a_r = r.rho * (speeds.lambda_right - r.u);
  return hll_mass_solve(l, r, ml, mr, a_l, a_r, speeds.lambda_left, speeds.lambda_right);
}

/// HLL behind the one Riemann signature; the wave-speed strategy supplies both speeds exactly as it
/// does for HLLCE (paper, plastic-aware: estimate_wave_speeds; exact-shock: exact_shock_speeds, a full
/// exact Riemann solve per call, for verification only). A run-time `WaveSpeeds` is dispatched once
/// here onto the same compile-time paths.
struct HllSolver {
  static constexpr std::string_view name = "hll";
  /// `Strategy`: WaveSpeeds, or WaveSpeedsTag<S> to fix it at compile time (wave_speeds.hpp).
  template <LinearEos EL, LinearEos ER, class Strategy = WaveSpeeds>
  [[nodiscard]] EP1D_INLINE RiemannResult operator()(const State& l, const State& r, const Medium<EL>& ml,
                                                     const Medium<ER>& mr, Strategy strategy) const {
    return with_speed_pair(l, r, ml, mr, strategy, [&](SpeedPair speeds) EP1D_LAMBDA_INLINE {
      return hll_solve(l, r, ml, mr, speeds);
    });
  }
};

}  // namespace ep1d
