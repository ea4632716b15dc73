// Support shared by the baseline solvers' tests (baseline_test.cpp, hll_test.cpp, rusanov_test.cpp):
// the strategies and problem count they run, the round-off scales of (u*, sigma*), the shock-only
// check of an exact solution, and an independent classical gas state for the fluid limits.
//
// Round-off scales. u* = (a_r u_r - a_l u_l + sigma_r - sigma_l) / (a_r - a_l) (MODEL.md 3.5, B4) with
// mass fluxes |a| ~ rho c ~ 4e7 kg/m^2/s: its numerator's terms reach |sigma| + |a u| ~ 1e10, so one
// ulp of it is ~ eps (|sigma| + |a u|) / |a| = eps u_scale. sigma* (B5) is a sum of terms ~ |sigma|
// and |a| |u| ~ |a| u_scale: one ulp of it is ~ eps sigma_scale. (The same scales as
// riemann_family_test.cpp; no yield state is involved in HLL or Rusanov, so no 1e3 amplification.)
#pragma once

#include <cmath>

#include "ep1d/core/material.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/riemann/solvers.hpp"

namespace ep1d::test {

/// The strategies and the problem count of the random-problem tests.
inline constexpr WaveSpeeds kStrategies[] = {WaveSpeeds::paper, WaveSpeeds::plastic_aware};
inline constexpr std::size_t kProblems = 600;  // 12 material/regime classes x 50

/// One problem through a solver type (not the run-time dispatch: the type itself is under test).
template <class Solver>
RiemannResult solve_with(const State& l, const State& r, const Material& ml, const Material& mr, WaveSpeeds ws) {
  return with_media(ml, mr, [&](const auto& a, const auto& b) { return Solver{}(l, r, a, b, ws); });
}

inline double impedance(const Material& m, const State& w) {
  return with_medium(m, [&](const auto& md) { return w.rho * std::sqrt(elastic_sound_speed2(md, w)); });
}

/// max |u| plus the stress scale over the smaller impedance (see the file comment).
inline double u_scale(const State& l, const State& r, const Material& ml, const Material& mr) {
  return std::fmax(std::abs(l.u), std::abs(r.u)) +
         (std::abs(l.sigma()) + std::abs(r.sigma())) / std::fmin(impedance(ml, l), impedance(mr, r));
}

/// max |sigma| + max |s| + max impedance times u_scale (see the file comment).
inline double sigma_scale(const State& l, const State& r, const Material& ml, const Material& mr) {
  return std::fmax(std::abs(l.sigma()), std::abs(r.sigma())) + std::fmax(std::abs(l.s), std::abs(r.s)) +
         std::fmax(impedance(ml, l), impedance(mr, r)) * u_scale(l, r, ml, mr);
}

/// Every wave of the exact solution is a jump (no fan), and each side has at most `per_side` waves.
inline bool shocks_only(const exact::ExactSolution& x, std::size_t per_side) {
  for (const auto& w : x.waves())
    if (exact::is_fan(w.kind)) return false;
  return x.left_waves().size() <= per_side && x.right_waves().size() <= per_side;
}

/// A gas state in conserved Eulerian form, for the fluid limits computed independently of hll.hpp.
struct Conserved {
  double rho, mom, ener;  // rho, rho u, rho E
};
struct GasFlux {
  double mass, mom, ener;  // rho u, rho u^2 + p, (rho E + p) u
};
inline Conserved conserved(const Material& m, const State& w) {
  const double e = internal_energy(m.eos, w.rho, w.p);
  return {w.rho, w.rho * w.u, w.rho * (e + 0.5 * w.u * w.u)};
}
inline GasFlux gas_flux(const Material& m, const State& w) {
  const Conserved q = conserved(m, w);
  return {q.mom, q.mom * w.u + w.p, (q.ener + w.p) * w.u};
}

}  // namespace ep1d::test
