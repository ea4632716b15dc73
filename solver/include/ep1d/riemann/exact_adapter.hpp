// ep1d/riemann/exact_adapter.hpp — the exact Riemann solver behind the one Riemann signature.
// The solver itself lives in ep1d/exact; this adapter only forwards (not a hot-loop path: the
// exact solver iterates and integrates).
#pragma once

#include "ep1d/core/material.hpp"
#include "ep1d/riemann/riemann.hpp"

namespace ep1d {

/// The exact solution's (u*, sigma*) and star states as a RiemannResult.
/// Throws PhysicsError when the problem has no solution in the model (cavitation, EOS singularity).
[[nodiscard]] RiemannResult exact_riemann_result(const State& l, const State& r, const Material& ml,
                                                 const Material& mr);

struct ExactSolver {
  static constexpr std::string_view name = "exact";
  template <LinearEos EL, LinearEos ER, class Strategy = WaveSpeeds>
  [[nodiscard]] RiemannResult operator()(const State& l, const State& r, const Medium<EL>& ml, const Medium<ER>& mr,
                                         Strategy /*ignored: the exact solver needs no estimate*/) const {
    return exact_riemann_result(l, r, to_material(ml), to_material(mr));
  }
};

}  // namespace ep1d
