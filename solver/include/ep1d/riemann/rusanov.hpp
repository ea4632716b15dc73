// ep1d/riemann/rusanov.hpp — the Rusanov (local Lax-Friedrichs) solver: the second classic
// baseline, HLL with one signal speed for both waves.
//
// References: Rusanov (1961), USSR Comput. Math. Math. Phys. 1(2) 304-320; Toro (2009), section
// 10.5.1; MODEL.md 3.6 (Eqs. R1-R3). Structure and star states: hll.hpp (MODEL.md 3.5).
//
// Local Lax-Friedrichs puts both waves at one speed S on either side of the face. In the Lagrangian
// setting the face moves with the material, so the frame that matters is the material's: ep1d puts
// the waves at lambda = u_bar -+ S about the mean velocity u_bar = (u_l + u_r)/2 (R1), with S the
// farther of the strategy's pair from u_bar (the same pair HLL takes):
//   S = max(u_bar - lambda_l, lambda_r - u_bar);
// under `paper` that is max_K(|u_K - u_bar| + c_K) (the elastic signal speed of each side in the mean
// frame, the Eulerian Rusanov speed |u| + c without the frame's |u|), or |u_bar| when a side is
// supersonic (the strategy's 0). Of the strategy it ignores only which side each speed bounds: the
// pair is widened to be symmetric, so Rusanov is never less diffusive than HLL with the same
// strategy. Both waves have one SPEED, not one mass flux: a common mass flux max(rho c) would move
// the wave into the lighter side at rho_heavy c / rho_light, beyond the scheme's time step (sod's
// 8:1 contact blows up within 4 steps).
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/riemann/exact_shock.hpp"
#include "ep1d/riemann/hll.hpp"
#include "ep1d/riemann/riemann.hpp"
#include "ep1d/riemann/wave_speeds.hpp"

namespace ep1d {

/// The symmetric pair (MODEL.md 3.6, Eq. R1): u_bar -+ S, S the farther of the strategy's speeds.
[[nodiscard]] inline SpeedPair rusanov_speeds(const State& l, const State& r, SpeedPair speeds) noexcept {
  const double u_bar = 0.5 * (l.u + r.u);
  const double s = std::max(u_bar - speeds.lambda_left, speeds.lambda_right - u_bar);
  return {u_bar - s, u_bar + s};
}

/// Rusanov behind the one Riemann signature: HLL (MODEL.md 3.5, Steps 0-5 of hll.hpp) with the
/// symmetric pair (R1) built from the strategy's (exact-shock: a full exact Riemann solve per call, for
/// verification only). R2-R3 are then B4-B5 with these speeds. A run-time `WaveSpeeds` is dispatched
/// once here onto the compile-time paths.
struct RusanovSolver {
  static constexpr std::string_view name = "rusanov";
  /// `Strategy`: WaveSpeeds, or WaveSpeedsTag<S> to fix it at compile time (wave_speeds.hpp).
  template <LinearEos EL, LinearEos ER, class Strategy = WaveSpeeds>
  [[nodiscard]] EP1D_INLINE RiemannResult operator()(const State& l, const State& r, const Medium<EL>& ml,
                                                     const Medium<ER>& mr, Strategy strategy) const {
    return with_speed_pair(l, r, ml, mr, strategy, [&](SpeedPair speeds) EP1D_LAMBDA_INLINE {
      return hll_solve(l, r, ml, mr, rusanov_speeds(l, r, speeds));
    });
  }
};

}  // namespace ep1d
