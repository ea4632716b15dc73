// ep1d/riemann/wave_speeds.hpp — the wave-speed estimate, a named strategy shared by the
// HLLC-type solvers (in the manner of Trixi.jl's FluxHLL(min_max_speed)).
//
// References: the paper, (3.37), (3.63), (3.77), (3.85): lambda_l = min(u_l - c_l, u_r - c_r, 0),
// lambda_r = max(u_l + c_l, u_r + c_r, 0), with the elastic c of (3.5) evaluated at the states
// that bound the star region. MODEL.md section 2 item 8.
//
//   paper          elastic c at both states, 0 inside min/max                   (default)
//   plastic-aware  as paper, but c_pl (no shear term) for a state on the yield surface
//   exact-shock    from the exact wave curves at the exact star state (the two-shock estimate;
//                  exact_shock.hpp, through the exact solver); not computed here.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/state.hpp"

namespace ep1d {

struct SpeedPair {
  double lambda_left;
  double lambda_right;
};

/// Step 2's decisions for both sides, supplied by a speed policy that knows the exact wave
/// structure (exact-shock). The paper's rule (summary 3.6 item 2: "inside the yield surface and the
/// predicted deviator is not") cannot express an overdriven plastic shock (yield predicted, but no
/// precursor: the single shock from L must be used) nor reverse yielding from a state on the opposite
/// yield surface (at_yield(s_L), yet a precursor exists). A policy without `classification()` leaves
/// Step 2 exactly as the paper has it (the same operations: the paper and plastic-aware paths are
/// bit-identical).
struct PlasticClassification {
  bool plastic_left = false, plastic_right = false;      ///< an elastic precursor L -> L~ (R -> R~)
  bool yielded_left = false, yielded_right = false;      ///< Step 3c keeps s~ (the paper's |s^_*| >= 2Y0/3)
  bool compression_left = false, compression_right = false;  ///< direction of the precursor (3.48)
};

/// Characteristic speed of one state for the chosen strategy: the elastic c, or for
/// plastic-aware the plastic c when the state is on the yield surface.
/// A strategy fixed at compile time, for the scheme's sweeps (dispatched once by with_wave_speeds);
/// it converts to WaveSpeeds, so every function taking a `Strategy` accepts either.
template <WaveSpeeds S>
using WaveSpeedsTag = std::integral_constant<WaveSpeeds, S>;

/// Calls f(WaveSpeedsTag<S>{}) for the run-time choice `ws`.
template <class F>
decltype(auto) with_wave_speeds(WaveSpeeds ws, F&& f) {
  switch (ws) {
    case WaveSpeeds::plastic_aware: return f(WaveSpeedsTag<WaveSpeeds::plastic_aware>{});
    case WaveSpeeds::exact_shock: return f(WaveSpeedsTag<WaveSpeeds::exact_shock>{});
    case WaveSpeeds::paper: break;
  }
  return f(WaveSpeedsTag<WaveSpeeds::paper>{});
}

/// A Riemann solver's entry for either spelling of its strategy: calls solve(WaveSpeedsTag<S>{}),
/// the speed policy fixed at compile time. A run-time `WaveSpeeds` is dispatched once here
/// (with_wave_speeds); a tag (the scheme's sweeps) goes straight through, so a sweep's call is
/// solve(tag) alone.
template <class Strategy, class Solve>
EP1D_INLINE decltype(auto) with_speed_policy(Strategy strategy, Solve&& solve) {
  if constexpr (std::is_same_v<Strategy, WaveSpeeds>) {
    return with_wave_speeds(strategy, solve);
  } else {
    return solve(strategy);
  }
}

template <LinearEos E, class Strategy = WaveSpeeds>
[[nodiscard]] EP1D_INLINE double signal_speed(const Medium<E>& m, const State& w, Strategy strategy) noexcept {
  const bool plastic = WaveSpeeds(strategy) == WaveSpeeds::plastic_aware && at_yield(m, w.s);
  return std::sqrt(plastic ? plastic_sound_speed2(m, w) : elastic_sound_speed2(m, w));
}

/// (3.37)/(3.63)/(3.77)/(3.85) with signal speeds c_l, c_r already evaluated.
[[nodiscard]] inline SpeedPair davis_bounds(double u_l, double c_l, double u_r, double c_r) noexcept {
  return {std::min({u_l - c_l, u_r - c_r, 0.0}), std::max({u_l + c_l, u_r + c_r, 0.0})};
}

template <LinearEos EL, LinearEos ER, class Strategy = WaveSpeeds>
[[nodiscard]] EP1D_INLINE SpeedPair estimate_wave_speeds(const State& l, const State& r, const Medium<EL>& ml,
                                                         const Medium<ER>& mr, Strategy strategy) noexcept {
  return davis_bounds(l.u, signal_speed(ml, l, strategy), r.u, signal_speed(mr, r, strategy));
}

}  // namespace ep1d
