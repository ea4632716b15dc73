// ep1d/riemann/exact_shock.hpp — the `exact-shock` wave-speed strategy: a speed policy beside the
// paper's (mhllcep.hpp PaperSpeedPolicy), whose speeds are those of the exact solution's waves.
//
// References: the paper, (3.33)-(3.37) and (3.61)-(3.93) (where the speeds enter), its abstract's
// claim "if the non-linear waves are only shocks, MHLLCEP is theoretically accurate"; MODEL.md
// section 2 items 2 and 7. The speeds come from the exact solver (ep1d/exact/exact.hpp), called in
// src/riemann/exact_shock.cpp: this header does not include it, so riemann's headers stay light.
//
// Each call solves the exact Riemann problem (~2-3 us shock-only, ~8-13 us with fans, Release):
// meant for verification and references, not a hot-loop path.
#pragma once

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/riemann/wave_speeds.hpp"

namespace ep1d {

/// MHLLCEP's speed policy for exact-shock: the predictor's speeds are the outermost exact waves,
/// the corrector's the Rankine-Hugoniot speeds of the waves adjacent to the star region, and Step 2
/// takes the exact wave structure (PlasticClassification).
struct ExactShockPolicy {
  SpeedPair pred, corr;
  PlasticClassification cls;
  [[nodiscard]] SpeedPair predictor(const State&, const State&) const noexcept { return pred; }
  [[nodiscard]] SpeedPair corrector(const State&, const State&, bool, bool) const noexcept { return corr; }
  [[nodiscard]] PlasticClassification classification() const noexcept { return cls; }
};

/// The exact-shock policy of MHLLCEP for the problem (l | r). Throws PhysicsError where the exact
/// solver does (cavitation, EOS singularity).
[[nodiscard]] ExactShockPolicy exact_shock_policy(const State& l, const State& r, const Material& ml,
                                                  const Material& mr);

/// The exact-shock speeds of HLLCE (one wave per side: the jump from the initial state to the exact
/// star state) for the problem (l | r).
[[nodiscard]] SpeedPair exact_shock_speeds(const State& l, const State& r, const Material& ml, const Material& mr);

/// Calls solve(SpeedPair) with the two speeds of HLLCE, HLL and (before its symmetrisation) Rusanov
/// for `strategy`, either spelling (with_speed_policy): exact_shock_speeds for exact-shock, else the
/// estimate (3.37) of wave_speeds.hpp.
template <LinearEos EL, LinearEos ER, class Strategy, class Solve>
EP1D_INLINE decltype(auto) with_speed_pair(const State& l, const State& r, const Medium<EL>& ml, const Medium<ER>& mr,
                                           Strategy strategy, Solve&& solve) {
  return with_speed_policy(strategy, [&](auto tag) EP1D_LAMBDA_INLINE {
    if constexpr (decltype(tag)::value == WaveSpeeds::exact_shock) {
      return solve(exact_shock_speeds(l, r, to_material(ml), to_material(mr)));
    } else {
      return solve(estimate_wave_speeds(l, r, ml, mr, tag));
    }
  });
}

}  // namespace ep1d
