// libFuzzer target: one Riemann solver (EP1D_FUZZ_SOLVER: mhllcep, hllce or exact) over physical
// state ranges. The input bytes pick the two materials (the four built-in metals, copper without
// strength, an ideal gas, a stiffened gas), the wave-speed strategy (paper, plastic-aware or
// exact-shock for the HLLC-type solvers) and the two states:
//   solids: rho in rho0 [0.9, 1.1], u in [-2000, 2000] m/s, p in [-2, 40] GPa, s_xx on or inside the
//           yield surface; ideal gas: rho in [1e-3, 1e3] kg/m^3, p in [1e-3, 1e9] Pa (log-uniform);
//           stiffened gas (water-like, p_inf = 6e8 Pa): rho in [900, 1100] kg/m^3, p in [1e5, 1e10] Pa.
// States that io::validate_state rejects (e.g. no real sound speed) are skipped: they are bad input.
// Contract checked: no crash, no UB; either a PhysicsError (the documented "no solution" outcome:
// cavitation, no bracket) or a result that is finite and satisfies the solver-family invariants:
//   lambda_left < lambda_right, lambda_left <= u* <= lambda_right (up to round-off);
//   star densities > 0; for MHLLCEP and the exact solver sigma* is continuous (sigma_star_right ==
//   sigma_star); mirror symmetry (swap the sides and negate u: u* -> -u*, sigma* kept) to 1e-9 of
//   the problem's scales or of the result for MHLLCEP/HLLCE with every strategy and for the exact
//   solver (not for exact-shock speeds on a gas fan: findings item 12);
//   MHLLCEP with exact-shock speeds equals the exact (u*, sigma*) whenever the exact solution has
//   no fan (the paper's "theoretically accurate if the nonlinear waves are only shocks"), for
//   solids and gases alike.
// Round-off neighbours (exact solver, exact-shock speeds): each state against itself with its
// density 3 ulps higher at the same specific energy has a solution, and the exact one is the common
// state up to round-off (check_roundoff_neighbour; findings item 13).
// Not asserted (findings/README.md, item 1): positivity and the fan bound lambda_left <= u* <=
// lambda_right for MHLLCEP/HLLCE with a gas on either side (Toro's test 2 gives p* = -1.1 where the
// exact p* is 0.0019): the linearised HLLC star state has no positivity guarantee there.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "ep1d/core/error.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/riemann/riemann.hpp"

#ifndef EP1D_FUZZ_SOLVER
#error "define EP1D_FUZZ_SOLVER (mhllcep, hllce or exact)"
#endif
#define EP1D_STR2(x) #x
#define EP1D_STR(x) EP1D_STR2(x)

namespace {

using namespace ep1d;

[[noreturn]] void fail(const char* what, const State& l, const State& r, const Material& ml, const Material& mr) {
  std::fprintf(stderr,
               "fuzz_riemann(%s): invariant violated: %s\n  left %s rho=%.17g u=%.17g p=%.17g s=%.17g\n"
               "  right %s rho=%.17g u=%.17g p=%.17g s=%.17g\n",
               EP1D_STR(EP1D_FUZZ_SOLVER), what, ml.name.c_str(), l.rho, l.u, l.p, l.s, mr.name.c_str(), r.rho, r.u,
               r.p, r.s);
  std::abort();
}

/// Reads the next 8 bytes as a fraction in [0, 1] (zero-padded at the end of the input).
struct Bytes {
  const std::uint8_t* data;
  std::size_t size, pos = 0;
  double unit() {
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v = (v << 8) | (pos < size ? data[pos++] : 0u);
    return double(v >> 11) * 0x1.0p-53;
  }
  std::size_t pick(std::size_t n) { return std::min(n - 1, static_cast<std::size_t>(unit() * double(n))); }
};

const Material& material(std::size_t k) {
  static const Material table[] = {
      builtin_material("copper"),
      builtin_material("aluminium"),
      builtin_material("tantalum"),
      builtin_material("steel-304"),
      Material{"copper-fluid", make_mie_gruneisen(8930, 3940, 2, 1.49), Hydrodynamic{}},
      Material{"ideal-gas", make_ideal_gas(1.4), Hydrodynamic{}},
      Material{"stiffened-gas", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}},
  };
  return table[k];
}
constexpr std::size_t kMaterials = 7;

State draw(Bytes& b, const Material& m) {
  State w;
  w.u = -2000.0 + 4000.0 * b.unit();
  if (const auto* mg = std::get_if<MieGruneisen>(&m.eos)) {
    w.rho = mg->rho0 * (0.9 + 0.2 * b.unit());
    w.p = -2e9 + 42e9 * b.unit();
    const double y = 2.0 * m.yield_strength() / 3.0;
    const double f = b.unit();
    w.s = m.shear_modulus() > 0 ? (f < 0.25 ? -y : f < 0.5 ? y : y * (4.0 * f - 3.0)) : 0.0;  // on or inside
  } else if (std::holds_alternative<StiffenedGas>(m.eos)) {
    w.rho = 1000.0 * (0.9 + 0.2 * b.unit());  // water-like: rho0 ~ 1000 kg/m^3
    w.p = std::pow(10.0, 5.0 + 5.0 * b.unit());
    w.s = 0.0;
  } else {
    w.rho = std::pow(10.0, -3.0 + 6.0 * b.unit());
    w.p = std::pow(10.0, -3.0 + 12.0 * b.unit());
    w.s = 0.0;
  }
  return w;
}

double impedance(const Material& m, const State& w) {
  return with_medium(m, [&](const auto& md) { return w.rho * std::sqrt(elastic_sound_speed2(md, w)); });
}

/// A state against itself with its density 3 ulps higher at the same specific energy (neighbouring
/// cells of undisturbed material in a scheme differ so) has a solution, whatever the stress level:
/// no PhysicsError, and for the exact solver u*, sigma* the common state within 16 of its round-off
/// scales: eps (c + |u|) in u, eps (rho c^2 + |sigma| + |s| + Z |u|) in sigma (one ulp of rho moves
/// sigma by eps rho c^2; exact_roundoff_test.cpp measures <= 3). Only where a solve runs the exact
/// solver (the exact solver itself, or exact-shock speeds); findings item 13.
void check_roundoff_neighbour(RiemannSolverKind solver, WaveSpeeds ws, const State& w, const Material& m) {
  if (solver != RiemannSolverKind::exact && ws != WaveSpeeds::exact_shock) return;
  State n = w;
  for (int k = 0; k < 3; ++k) n.rho = std::nextafter(n.rho, HUGE_VAL);
  n.p = pressure(m.eos, n.rho, internal_energy(m.eos, w.rho, w.p));
  try {
    io::validate_state(n, m, "neighbour");
  } catch (const InputError&) {
    return;
  }
  RiemannResult x;
  try {
    x = solve_riemann(solver, ws, w, n, m, m);
  } catch (const PhysicsError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fail("a PhysicsError for states within round-off of each other", w, n, m, m);
  }
  if (solver != RiemannSolverKind::exact) return;
  const double eps = std::numeric_limits<double>::epsilon();
  const double c = std::sqrt(with_medium(m, [&](const auto& md) { return elastic_sound_speed2(md, w); }));
  const double z = w.rho * c;
  if (!(std::abs(x.u_star - w.u) <= 16.0 * eps * (c + std::abs(w.u))))
    fail("round-off neighbours: u* is not the common u", w, n, m, m);
  if (!(std::abs(x.sigma_star - w.sigma()) <=
        16.0 * eps * (z * c + std::abs(w.sigma()) + std::abs(w.s) + z * std::abs(w.u))))
    fail("round-off neighbours: sigma* is not the common sigma", w, n, m, m);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b{data, size};
  const Material& ml = material(b.pick(kMaterials));
  const Material& mr = material(b.pick(kMaterials));
  const RiemannSolverKind solver = parse_choice<RiemannSolverKind>(EP1D_STR(EP1D_FUZZ_SOLVER), "solver");
  const WaveSpeeds strategies[] = {WaveSpeeds::paper, WaveSpeeds::plastic_aware, WaveSpeeds::exact_shock};
  const WaveSpeeds ws = strategies[b.pick(solver == RiemannSolverKind::exact ? 1 : 3)];
  const State l = draw(b, ml), r = draw(b, mr);
  try {
    io::validate_state(l, ml, "left");
    io::validate_state(r, mr, "right");
  } catch (const InputError&) {
    return 0;  // not a physical state: bad input, rejected before any solver
  }
  check_roundoff_neighbour(solver, ws, l, ml);
  check_roundoff_neighbour(solver, ws, r, mr);
  RiemannResult a, m;
  try {
    a = solve_riemann(solver, ws, l, r, ml, mr);
    const State ml_state{r.rho, -r.u, r.p, r.s}, mr_state{l.rho, -l.u, l.p, l.s};
    m = solve_riemann(solver, ws, ml_state, mr_state, mr, ml);
  } catch (const PhysicsError&) {
    return 0;  // the documented "no solution" outcome
  }
  const double vals[] = {a.u_star, a.sigma_star, a.sigma_star_right, a.left_star.rho, a.left_star.p, a.left_star.e,
                         a.right_star.rho, a.right_star.p, a.right_star.e, a.lambda_left, a.lambda_right};
  for (double v : vals)
    if (!std::isfinite(v)) fail("a non-finite result without a PhysicsError", l, r, ml, mr);
  const double zl = impedance(ml, l), zr = impedance(mr, r);
  const double us = std::fmax(std::abs(l.u), std::abs(r.u)) + (std::abs(l.sigma()) + std::abs(r.sigma())) / std::fmin(zl, zr);
  const double ss = std::fmax(std::abs(l.sigma()), std::abs(r.sigma())) + std::fmax(std::abs(l.s), std::abs(r.s)) +
                    std::fmax(zl, zr) * us;
  // 1e-9 of the scales: the suites measure ~1e-12 on narrower ranges.
  const double tol = 1e-9;

  // Mirror symmetry, every solver, strategy and material (the exact solver's tension-end asymmetry
  // was fixed: findings item 5), to 1e-9 of the problem's scales or of the result, whichever is
  // larger: a gas result can be ill-conditioned and far outside the problem's scales (findings
  // item 10: exact-shock chords of a near-vacuum fan give HLLC u* = -2.1e6 m/s for states at
  // |u| < 1400 m/s; the mirror image agrees to 2.4e-12 of u*, round-off of that result).
  // Not asserted for exact-shock speeds on a gas fan (findings item 12): lambda is then the chord
  // from the state ahead to the exact star state, so the result inherits the exact solver's own
  // conditioning, and near a vacuum limit (a stiffened gas at p* -> -p_inf, where sigma(u) is flat)
  // that fixes u* only to ~1e-9 of the velocity scale; HLLC's star formula, with the vanishing chord
  // mass fluxes in its denominator, amplifies it without bound as rho* -> 0 (measured 3.8e-9, 2.9e-8,
  // 4.3e-6 of u* between orientations at p* + p_inf = 135, 4.3, 0.27 Pa). Everything else: 1e-9.
  const bool solids = std::holds_alternative<MieGruneisen>(ml.eos) && std::holds_alternative<MieGruneisen>(mr.eos);
  bool gas_chord = false;
  if (ws == WaveSpeeds::exact_shock && !solids) {
    try {
      const exact::ExactSolution x = exact::solve_exact(l, r, ml, mr);  // named: waves() views into it
      for (const auto& w : x.waves()) gas_chord = gas_chord || exact::is_fan(w.kind);
    } catch (const PhysicsError&) {
    }
  }
  const double us_m = std::fmax(us, std::abs(a.u_star)), ss_m = std::fmax(ss, std::abs(a.sigma_star));
  // The exact solver (and so exact-shock) fixes sigma* to ~1e-14 of the stress scale; in u* that is
  // 1e-14 sigma / Z*, Z* = rho* c* of the star states, which vanishes at a vacuum limit (findings
  // item 12: a stiffened gas at p* + p_inf = 0.27 Pa, Z* ~ 3 kg/(m^2 s), orientations 1.5e-6 m/s
  // apart against 1e-9 of the velocity scale = 1.3e-6). Bound: 1e-13 sigma / Z* on top (10x).
  const double z_sound = std::fmin(impedance(ml, a.left_star.primitive()), impedance(mr, a.right_star.primitive()));
  const bool uses_root = solver == RiemannSolverKind::exact || ws == WaveSpeeds::exact_shock;
  const double u_root = uses_root && z_sound > 0.0 ? 1e-13 * ss_m / z_sound : 0.0;
  if (!gas_chord && std::abs(a.u_star + m.u_star) > tol * us_m + u_root) fail("mirror symmetry: u* is not negated", l, r, ml, mr);
  if (!gas_chord && std::abs(a.sigma_star - m.sigma_star) > tol * ss_m && std::abs(a.sigma_star - m.sigma_star_right) > tol * ss_m)
    fail("mirror symmetry: sigma* changed", l, r, ml, mr);

  // Shock-only problems: MHLLCEP with the exact-shock speeds is exact, for any EOS. The exact
  // solution is computed here only for this case; a PhysicsError of the oracle skips the check.
  if (solver == RiemannSolverKind::mhllcep && ws == WaveSpeeds::exact_shock) {
    try {
      const exact::ExactSolution x = exact::solve_exact(l, r, ml, mr);
      bool shocks_only = true;
      for (const auto& w : x.waves()) shocks_only = shocks_only && !exact::is_fan(w.kind);
      // 1e-9 of the scales (exact_shock_test.cpp measures <= 1e-10 relative on its shock-only set),
      // plus the oracle's own residual: its star states are points of the wave curves at a density,
      // so on a steep Hugoniot (a gas shock of pressure ratio ~1e9, near the density asymptote
      // (gamma + 1)/(gamma - 1)) one ulp of rho* moves sigma by more than 1e-9 of sigma*, and the
      // two star states' sigma differ by that much (findings item 6). The shock speeds MHLLCEP
      // receives carry that error; it moves u* by about d_sigma / Z, Z = rho* |lambda - u*|.
      const double d_sigma = std::fmax(std::abs(x.left_star.sigma() - x.right_star.sigma()),
                                       std::fmax(std::abs(x.sigma_star - x.left_star.sigma()), std::abs(x.sigma_star - x.right_star.sigma())));
      const double z_star = std::fmin(a.left_star.rho * (a.u_star - a.lambda_left), a.right_star.rho * (a.lambda_right - a.u_star));
      const double u_tol = tol * us + (z_star > 0.0 ? 4.0 * d_sigma / z_star : 0.0);
      if (shocks_only && std::abs(a.u_star - x.u_star) > u_tol)
        fail("exact-shock MHLLCEP: u* differs from exact on a shock-only problem", l, r, ml, mr);
      // sigma relative to the star stress too: colliding near-vacuum gases reach |sigma*| >> the
      // initial impedance scale (found: rho = 1e-3, p = 1e-3 Pa at +-2000 m/s gives sigma* = -3807 Pa).
      if (shocks_only && std::abs(a.sigma_star - x.sigma_star) > tol * (ss + std::abs(x.sigma_star)) + 4.0 * d_sigma)
        fail("exact-shock MHLLCEP: sigma* differs from exact on a shock-only problem", l, r, ml, mr);
    } catch (const PhysicsError&) {
    }
  }

  // Positivity and the fan bound are asserted for the solids (Mie-Grueneisen, with or without
  // strength) and for the exact solver. With a gas on either side MHLLCEP and HLLCE can return,
  // without an error, rho* <= 0, p* < 0 or u* outside [lambda_left, lambda_right] (strong
  // rarefactions, large pressure or impedance ratios: the linearised star state is not
  // positivity-preserving, and the speed estimates do not bound the fan; findings item 1). The
  // scheme needs only (u*, sigma*) and retries such a node from the cell averages.
  if (!solids && solver != RiemannSolverKind::exact) return 0;
  if (!(a.left_star.rho > 0.0) || !(a.right_star.rho > 0.0)) fail("a star density <= 0", l, r, ml, mr);
  if (!(a.lambda_left < a.lambda_right)) fail("lambda_left >= lambda_right", l, r, ml, mr);
  if (a.u_star < a.lambda_left - tol * us || a.u_star > a.lambda_right + tol * us)
    fail("u* outside [lambda_left, lambda_right]", l, r, ml, mr);
  if (solver != RiemannSolverKind::hllce && std::abs(a.sigma_star - a.sigma_star_right) > tol * ss)
    fail("sigma* is not continuous at the contact", l, r, ml, mr);
  return 0;
}
