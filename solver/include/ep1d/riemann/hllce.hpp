// ep1d/riemann/hllce.hpp — HLLCE: Cheng's HLLC-type solver with elastic waves (the solver MHLLCEP
// improves on).
//
// References: J. Cheng (2016), Appl. Math. Mech. 37(11) 1517-1538 (paper ref. [12]); the algorithm
// as reconstructed in MODEL.md section 3. One HLLC wave per side (elastic speeds); the deviator is
// carried through the star region linearly and clamped with each side's own yield strength.
// Algebra gives p*_l = p*_r always (the pressure-continuity assumption the paper removes), so
// sigma* = s* - p* jumps at the contact whenever s*_l != s*_r (e.g. Cu/Al both at yield).
#pragma once

#include <cmath>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/core/strength.hpp"
#include "ep1d/riemann/exact_shock.hpp"
#include "ep1d/riemann/riemann.hpp"
#include "ep1d/riemann/wave_speeds.hpp"

namespace ep1d {

template <LinearEos EL, LinearEos ER>
[[nodiscard]] EP1D_INLINE RiemannResult hllce_solve(const State& l, const State& r, const Medium<EL>& ml, const Medium<ER>& mr,
                                        SpeedPair speeds) noexcept {
  RiemannResult out;
  // Step 1 (MODEL.md 3.1): wave speeds and mass fluxes A_K = rho_K (lambda_K - u_K).
  const double a_l = l.rho * (speeds.lambda_left - l.u);
  const double a_r = r.rho * (speeds.lambda_right - r.u);

  // Step 2 (MODEL.md 3.2): linear deviator in the star region, clamped with each side's own Y0.
  const double s_bar = (r.s - l.s) / (a_l - a_r);
  const double s_l = ml.strength ? radial_return(l.s + a_l * s_bar, ml.Y0) : 0.0;
  const double s_r = mr.strength ? radial_return(r.s + a_r * s_bar, mr.Y0) : 0.0;
  const double x_l = (s_l - l.s) / a_l;
  const double x_r = (s_r - r.s) / a_r;

  // Step 3 (MODEL.md 3.3): contact velocity and the (continuous) star pressure.
  const double u_star = (r.p - l.p + a_l * (l.u - x_l) - a_r * (r.u - x_r)) / (a_l - a_r);
  const double p_l = l.p + a_l * (u_star + x_l - l.u);
  const double p_r = r.p + a_r * (u_star + x_r - r.u);

  // Step 4 (MODEL.md 3.4): flux on side K is (0, p*_K - s*_K, (p*_K - s*_K) u*); densities from the
  // mass jump rho*_K (lambda_K - u*) = A_K.
  const double rho_l = a_l / (speeds.lambda_left - u_star);
  const double rho_r = a_r / (speeds.lambda_right - u_star);
  out.u_star = u_star;
  out.sigma_star = s_l - p_l;
  out.sigma_star_right = s_r - p_r;
  out.left_star = {rho_l, u_star, p_l, s_l, internal_energy(ml.eos, rho_l, p_l)};
  out.right_star = {rho_r, u_star, p_r, s_r, internal_energy(mr.eos, rho_r, p_r)};
  out.lambda_left = speeds.lambda_left;
  out.lambda_right = speeds.lambda_right;
  // HLLCE has no separate plastic wave: a side is reported plastic when its star deviator was
  // returned to the yield surface (its single wave is then a plastic one).
  out.plastic_left = ml.strength && std::abs(l.s + a_l * s_bar) > ml.s_yield();
  out.plastic_right = mr.strength && std::abs(r.s + a_r * s_bar) > mr.s_yield();
  out.yield_left = with_energy(ml, l);
  out.yield_right = with_energy(mr, r);
  return out;
}

/// HLLCE behind the one Riemann signature; the wave-speed strategy picks the speeds at compile time
/// (exact-shock: exact_shock_speeds, a full exact Riemann solve per call, for verification only). A
/// run-time `WaveSpeeds` is dispatched once here onto the same compile-time paths.
struct HllceSolver {
  static constexpr std::string_view name = "hllce";
  /// `Strategy`: WaveSpeeds, or WaveSpeedsTag<S> to fix it at compile time (wave_speeds.hpp).
  template <LinearEos EL, LinearEos ER, class Strategy = WaveSpeeds>
  [[nodiscard]] EP1D_INLINE RiemannResult operator()(const State& l, const State& r, const Medium<EL>& ml,
                                                     const Medium<ER>& mr, Strategy strategy) const {
    return with_speed_pair(l, r, ml, mr, strategy, [&](SpeedPair speeds) EP1D_LAMBDA_INLINE {
      return hllce_solve(l, r, ml, mr, speeds);
    });
  }
};

}  // namespace ep1d
