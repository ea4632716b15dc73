// libFuzzer target: one Riemann solver (EP1D_FUZZ_SOLVER: mhllcep, hllce or exact) over physical
// state ranges. The input bytes pick the two materials (the four built-in metals, copper without
// strength, an ideal gas, a stiffened gas), the wave-speed strategy and the two states:
//   solids: rho in rho0 [0.9, 1.1], u in [-2000, 2000] m/s, p in [-2, 40] GPa, s_xx on or inside the
//           yield surface; ideal gas: rho in [1e-3, 1e3] kg/m^3, p in [1e-3, 1e9] Pa (log-uniform);
//           stiffened gas (water-like, p_inf = 6e8 Pa): rho in [900, 1100] kg/m^3, p in [1e5, 1e10] Pa.
// States that io::validate_state rejects (e.g. no real sound speed) are skipped: they are bad input.
// Contract checked: no crash, no UB; either a PhysicsError (the documented "no solution" outcome:
// cavitation, no bracket) or a result that is finite and satisfies the solver-family invariants:
//   lambda_left < lambda_right, lambda_left <= u* <= lambda_right (up to round-off);
//   star densities > 0; for MHLLCEP and the exact solver sigma* is continuous (sigma_star_right ==
//   sigma_star); mirror symmetry (swap the sides and negate u: u* -> -u*, sigma* kept) to 1e-9 of
//   the problem's scales for MHLLCEP/HLLCE with the paper and plastic-aware speeds (see below).
// Not asserted (findings/README.md): the physical invariants of MHLLCEP/HLLCE with a gas on either
// side (Toro's test 2 gives p* = -1.1 where the exact p* is 0.0019), and mirror symmetry of the
// exact-shock strategy and of the exact solver.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "ep1d/core/error.hpp"
#include "ep1d/core/material.hpp"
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b{data, size};
  const Material& ml = material(b.pick(kMaterials));
  const Material& mr = material(b.pick(kMaterials));
  const RiemannSolverKind solver = parse_choice<RiemannSolverKind>(EP1D_STR(EP1D_FUZZ_SOLVER), "solver");
  // The exact-shock strategy is left out: it returns NaN without an error for some near-trivial
  // problems (two ideal-gas states 4e-14 apart; and Sod's tube blows up with it), and is not
  // mirror-symmetric (findings/README.md). Fuzzing it would fail at once; it is for its owner to fix.
  const WaveSpeeds strategies[] = {WaveSpeeds::paper, WaveSpeeds::plastic_aware};
  const WaveSpeeds ws = strategies[b.pick(solver == RiemannSolverKind::exact ? 1 : 2)];
  const State l = draw(b, ml), r = draw(b, mr);
  try {
    io::validate_state(l, ml, "left");
    io::validate_state(r, mr, "right");
  } catch (const InputError&) {
    return 0;  // not a physical state: bad input, rejected before any solver
  }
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
  // The physical invariants are asserted for the solids (Mie-Grueneisen, with or without strength)
  // and for the exact solver. With a gas on either side MHLLCEP and HLLCE can return, without an
  // error, rho* <= 0, p* < 0 or u* outside [lambda_left, lambda_right] (strong rarefactions, large
  // pressure or impedance ratios: the linearised star state is not positivity-preserving, and the
  // paper's speed estimates do not bound the fan). Found by this target, reproducers in
  // verification/fuzz/findings/README.md; the scheme then blows up as on Toro's test 2. For those
  // problems only finiteness (above) is checked.
  const bool solids = std::holds_alternative<MieGruneisen>(ml.eos) && std::holds_alternative<MieGruneisen>(mr.eos);
  if (!solids && solver != RiemannSolverKind::exact) return 0;
  if (!(a.left_star.rho > 0.0) || !(a.right_star.rho > 0.0)) fail("a star density <= 0", l, r, ml, mr);

  const double zl = impedance(ml, l), zr = impedance(mr, r);
  const double us = std::fmax(std::abs(l.u), std::abs(r.u)) + (std::abs(l.sigma()) + std::abs(r.sigma())) / std::fmin(zl, zr);
  const double ss = std::fmax(std::abs(l.sigma()), std::abs(r.sigma())) + std::fmax(std::abs(l.s), std::abs(r.s)) +
                    std::fmax(zl, zr) * us;
  // 1e-9 of the scales: the suites measure ~1e-12 on narrower ranges.
  const double tol = 1e-9;
  if (!(a.lambda_left < a.lambda_right)) fail("lambda_left >= lambda_right", l, r, ml, mr);
  if (a.u_star < a.lambda_left - tol * us || a.u_star > a.lambda_right + tol * us)
    fail("u* outside [lambda_left, lambda_right]", l, r, ml, mr);
  if (solver != RiemannSolverKind::hllce && std::abs(a.sigma_star - a.sigma_star_right) > tol * ss)
    fail("sigma* is not continuous at the contact", l, r, ml, mr);
  // Mirror symmetry is asserted where it holds: MHLLCEP and HLLCE with the paper and plastic-aware
  // speeds. It does NOT hold (found by this target; reproducers in findings/README.md) for the
  // exact solver (u* 3 % and sigma* 15 % apart for Ta in tension against a strengthless copper at
  // p = -2 GPa): a bug for the exact solver's owner; for it this target checks finiteness and the
  // ordering invariants only.
  if (solver != RiemannSolverKind::exact) {
    if (std::abs(a.u_star + m.u_star) > tol * us) fail("mirror symmetry: u* is not negated", l, r, ml, mr);
    if (std::abs(a.sigma_star - m.sigma_star) > tol * ss && std::abs(a.sigma_star - m.sigma_star_right) > tol * ss)
      fail("mirror symmetry: sigma* changed", l, r, ml, mr);
  }
  return 0;
}
