// The `exact-shock` wave-speed strategy for MHLLCEP and HLLCE (ep1d/riemann/exact_shock.hpp): the
// two-shock estimate taken at the exact star state.
//
// References: the paper, (3.33)-(3.37) and (3.61)-(3.93) (where the speeds enter), its abstract's claim
// "if the non-linear waves are only shocks, MHLLCEP is theoretically accurate"; MODEL.md section 2
// items 2 and 7; ep1d/exact/exact.hpp.
//
// For each side the speed of the HLLC wave adjacent to the star region is the Rankine-Hugoniot speed
// of the jump from the state ahead of that wave to the exact star state,
//   lambda = u_a + sign m / rho_a,  m^2 = (sigma_a - sigma*) / (1/rho_a - 1/rho*),
// which IS the exact shock speed when that wave is a shock (and a chord of the isentrope for a fan).
// "Ahead" is the state behind the elastic precursor for MHLLCEP's plastic sides (MHLLCEP computes that
// state by the same exact Rankine-Hugoniot relation (3.45)-(3.59)), the initial state otherwise; HLLCE
// has one wave per side, so its jump always starts at the initial state. A side without a wave
// falls back to the characteristic speed u -+ c (the acoustic limit of the same formula).
//
// MHLLCEP additionally receives the exact plastic classification (wave_speeds.hpp, PlasticClassification):
// the paper's Step 2 rule cannot express an overdriven shock or reverse yielding. With both, MHLLCEP's
// (u*, sigma*) equal the exact ones to round-off whenever all nonlinear waves are shocks.
#include "ep1d/riemann/exact_shock.hpp"

#include <array>
#include <cmath>

#include "ep1d/exact/exact.hpp"

namespace ep1d {
namespace {

using exact::ExactSolution;
using exact::Wave;
using exact::WaveKind;

/// Rankine-Hugoniot speed from a to b (see the file comment); c_a for a degenerate (no-wave) jump.
double rh_speed(const ThermoState& a, const ThermoState& b, double sign, double c_a) {
  const double tau = 1.0 / a.rho - 1.0 / b.rho;
  const double dsig = a.sigma() - b.sigma();
  const double m2 = tau != 0.0 ? dsig / tau : 0.0;
  if (!(m2 > 0.0)) return a.u + sign * c_a;
  return a.u + sign * std::sqrt(m2) / a.rho;
}

bool is_shock(WaveKind k) {
  return k == WaveKind::shock || k == WaveKind::elastic_shock || k == WaveKind::plastic_shock ||
         k == WaveKind::overdriven_shock;
}

/// Speed of the wave of `side` adjacent to the star region. `waves`: outermost first.
/// `single`: the solver has one wave per side (HLLCE): the jump from the initial state.
double inner_speed(const Wave* waves, std::size_t n, const ThermoState& initial, const ThermoState& star, double sign,
                   double c_initial, bool single) {
  if (n == 0) return initial.u + sign * c_initial;
  const Wave& inner = waves[n - 1];
  // A shock: the exact solver's Rankine-Hugoniot speed, its acoustic limit included for a vanishing
  // jump (wave_curve.hpp hugoniot; fuzz finding 9). For HLLCE only a single shock is its one wave.
  if (is_shock(inner.kind) && (!single || n == 1)) return inner.head;
  // Otherwise the chord from the state ahead (HLLCE: the initial state) to the star state. For a
  // vanishing jump (|rho* - rho_a| < Tolerances::weak_jump rho_a, the exact solver's own threshold
  // for its shocks) the chord's m^2 = dsig / tau is a quotient of
  // round-off; its acoustic limit is the head of the wave(s): a fan's head, or for HLLCE's two-wave
  // side the outer wave's (verification/fuzz/findings, findings 4 and 11).
  const ThermoState& from = single ? initial : inner.ahead;
  if (std::abs(star.rho - from.rho) < exact::Tolerances::weak_jump * from.rho) return single ? waves[0].head : inner.head;
  return rh_speed(from, star, sign, c_initial);
}

struct SideWaves {
  std::array<Wave, 2> w{};  ///< outermost first
  std::size_t n = 0;
};

SideWaves left_of(const ExactSolution& x) {
  SideWaves s;
  for (const Wave& w : x.left_waves()) s.w[s.n++] = w;
  return s;
}
SideWaves right_of(const ExactSolution& x) {
  SideWaves s;
  const auto rw = x.right_waves();  // x order: innermost first
  for (std::size_t i = rw.size(); i-- > 0;) s.w[s.n++] = rw[i];
  return s;
}

bool plastic_inner(const SideWaves& s) {
  if (s.n == 0) return false;
  const WaveKind k = s.w[s.n - 1].kind;
  return k == WaveKind::plastic_shock || k == WaveKind::plastic_rarefaction;
}

/// Solves (l | r) exactly and calls f(x, left waves, right waves, left medium, right medium, c_l, c_r)
/// with each side's waves outermost first and the elastic sound speeds of the initial states.
template <class F>
auto with_exact_sides(const State& l, const State& r, const Material& ml, const Material& mr, F&& f) {
  const ExactSolution x = exact::solve_exact(l, r, ml, mr);
  const SideWaves lw = left_of(x), rw = right_of(x);
  return with_media(ml, mr, [&](const auto& a, const auto& b) {
    return f(x, lw, rw, a, b, std::sqrt(elastic_sound_speed2(a, l)), std::sqrt(elastic_sound_speed2(b, r)));
  });
}

}  // namespace

ExactShockPolicy exact_shock_policy(const State& l, const State& r, const Material& ml, const Material& mr) {
  return with_exact_sides(l, r, ml, mr, [&](const ExactSolution& x, const SideWaves& lw, const SideWaves& rw,
                                            const auto& a, const auto& b, double cl, double cr) {
    ExactShockPolicy p;
    // Step 1: predictor speeds = the outermost exact waves (only the classification depends on them,
    // and the policy supplies that).
    p.pred = {lw.n ? lw.w[0].head : l.u - cl, rw.n ? rw.w[0].head : r.u + cr};
    // Step 2: the exact structure.
    p.cls.plastic_left = lw.n == 2;
    p.cls.plastic_right = rw.n == 2;
    p.cls.yielded_left = plastic_inner(lw);
    p.cls.yielded_right = plastic_inner(rw);
    p.cls.compression_left = x.left_star.rho > l.rho;
    p.cls.compression_right = x.right_star.rho > r.rho;
    // Step 3: corrector speeds = the exact speeds of the waves adjacent to the star region.
    p.corr = {inner_speed(lw.w.data(), lw.n, with_energy(a, l), x.left_star, -1.0, cl, false),
              inner_speed(rw.w.data(), rw.n, with_energy(b, r), x.right_star, +1.0, cr, false)};
    return p;
  });
}

SpeedPair exact_shock_speeds(const State& l, const State& r, const Material& ml, const Material& mr) {
  return with_exact_sides(l, r, ml, mr, [&](const ExactSolution& x, const SideWaves& lw, const SideWaves& rw,
                                            const auto& a, const auto& b, double cl, double cr) {
    return SpeedPair{inner_speed(lw.w.data(), lw.n, with_energy(a, l), x.left_star, -1.0, cl, true),
                     inner_speed(rw.w.data(), rw.n, with_energy(b, r), x.right_star, +1.0, cr, true)};
  });
}

}  // namespace ep1d
