// "MHLLCEP is exact when the nonlinear waves are shocks" (the paper's abstract), made precise: with the
// exact-shock wave speeds (src/exact/exact_shock.cpp) MHLLCEP reproduces the exact (u*, sigma*) to
// round-off on every shock-only problem: isolated elastic, elastic + plastic and overdriven shocks
// built from the Hugoniot, and two-shock collisions (piston, Wilkins, Cu/Al both orientations,
// random). HLLCE likewise where its pressure-continuity assumption and one-wave-per-side structure
// hold. With the paper's speeds the errors are measured, printed and bounded (regression guard).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "ep1d/core/material.hpp"
#include "ep1d/exact/exact.hpp"
#include "wave_curve.hpp"  // private to solver/src/exact: white-box checks of the curves
#include "ep1d/riemann/solvers.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

using exact::ExactSolution;
using exact::Side;
using exact::SideCurve;
using exact::WaveKind;

bool shock_only(const ExactSolution& x) {
  for (const auto& w : x.waves())
    if (exact::is_fan(w.kind)) return false;
  return true;
}

struct Errors {
  double u, sigma;
};
/// Relative errors of (u*, sigma*): u relative to the velocity jump of the problem (u* may be 0),
/// sigma relative to |sigma*|. For HLLCE sigma is the worse of its two sides.
Errors errors(const RiemannResult& r, const ExactSolution& x, double u_scale) {
  const double es = std::fmax(test::rel_diff(r.sigma_star, x.sigma_star), test::rel_diff(r.sigma_star_right, x.sigma_star));
  return {std::abs(r.u_star - x.u_star) / u_scale, es};
}

struct Case {
  std::string name;
  State l, r;
  const Material* ml;
  const Material* mr;
};

/// An isolated right-going shock structure: L = the state behind at density rho, R = K.
Case isolated(const std::string& name, const Material& m, const State& k, double rho) {
  return with_medium(m, [&](const auto& md) {
    const SideCurve c(md, with_energy(md, k), Side::right);
    const auto pt = c.at(rho);
    return Case{name, pt.w.primitive(), k, &m, &m};
  });
}

std::vector<Case> make_shock_cases() {
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const Material& ta = builtin_material("tantalum");
  std::vector<Case> v;
  const State cu0{8930.0, 0.0, 1e5, 0.0};
  const double rho_c = 8930.0 * std::exp(9e7 / (2.0 * 4.5e10));
  v.push_back(isolated("elastic shock (Cu)", cu, cu0, 0.5 * (8930.0 + rho_c)));
  v.push_back(isolated("elastic + plastic shock (Cu)", cu, cu0, 8975.0));
  v.push_back(isolated("overdriven plastic shock (Cu)", cu, cu0, 12000.0));
  v.push_back(isolated("plastic shock from yield (Ta)", ta, {16690.0, 10.0, 2e8, -2.0 * 7.7e8 / 3.0}, 17000.0));
  v.push_back(isolated("reverse yield from tension (Al)", al, {2785.0, 0.0, -1e8, 2e8}, 2900.0));
  v.push_back({"piston: Cu 40 m/s on Cu", {8930.0, 40.0, 1e5, 0.0}, cu0, &cu, &cu});
  v.push_back({"Wilkins: Al 800 m/s on Al", {2785.0, 800.0, 1e-6, 0.0}, {2785.0, 0.0, 1e-6, 0.0}, &al, &al});
  v.push_back({"MM2: Cu 60 m/s on Al", {8930.0, 60.0, 1e-12, 0.0}, {2785.0, 0.0, 1e-12, 0.0}, &cu, &al});
  v.push_back({"MM2 mirror: Al 60 m/s on Cu", {2785.0, 60.0, 1e-12, 0.0}, {8930.0, 0.0, 1e-12, 0.0}, &al, &cu});
  v.push_back({"MM2 (Al moving): Al -60 m/s into Cu", {8930.0, 0.0, 1e-12, 0.0}, {2785.0, -60.0, 1e-12, 0.0}, &cu, &al});
  v.push_back({"collision: Cu 3 km/s on Al (overdriven)", {8930.0, 3000.0, 0.0, 0.0}, {2785.0, 0.0, 0.0, 0.0}, &cu, &al});
  // random two-shock collisions: any regime, closing speed 50..1500 m/s
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const char* names[] = {"copper", "aluminium", "tantalum", "steel-304"};
  const test::Regime regimes[] = {test::Regime::elastic, test::Regime::at_yield_compression, test::Regime::at_yield_tension};
  for (int i = 0; i < 60; ++i) {
    const Material* ml = &builtin_material(names[i % 4]);
    const Material* mr = &builtin_material(names[(i / 4) % 4]);
    State l = test::random_state(rng, *ml, regimes[i % 3], 0.0);
    State r = test::random_state(rng, *mr, regimes[(i / 3) % 3], 0.0);
    l.u = 50.0 + 1450.0 * unit(rng);
    r.u = 0.0;
    v.push_back({"random collision: " + std::to_string(i), l, r, ml, mr});
  }
  return v;
}

const std::vector<Case>& shock_cases() {
  static const std::vector<Case> cases = make_shock_cases();
  return cases;
}

TEST(ExactShock, MhllcepWithExactShockSpeedsIsExactOnShockOnlyProblems) {
  // Bound 1e-10: measured <= ~1e-13 (round-off of the HLLC algebra with exact inputs, amplified by
  // the cancellation in sigma* = sigma~ - m (u* - u~) when the star state is far from L~).
  int n = 0, n_overdriven = 0, n_two_wave = 0;
  double worst_u = 0.0, worst_s = 0.0;
  for (const Case& c : shock_cases()) {
    SCOPED_TRACE(c.name);
    const ExactSolution x = exact::solve_exact(c.l, c.r, *c.ml, *c.mr);
    if (!shock_only(x)) continue;  // a random collision with a fan (tension-yield unloading) is skipped
    ++n;
    for (const auto& w : x.waves()) {
      n_overdriven += w.kind == WaveKind::overdriven_shock;
      n_two_wave += w.kind == WaveKind::plastic_shock;
    }
    const RiemannResult r = solve_riemann(RiemannSolverKind::mhllcep, WaveSpeeds::exact_shock, c.l, c.r, *c.ml, *c.mr);
    const Errors e = errors(r, x, std::abs(c.l.u - c.r.u) + 1.0);
    EXPECT_LE(e.u, 1e-10);
    EXPECT_LE(e.sigma, 1e-10);
    worst_u = std::fmax(worst_u, e.u);
    worst_s = std::fmax(worst_s, e.sigma);
  }
  std::printf("MHLLCEP exact-shock on %d shock-only problems (%d overdriven, %d plastic shocks): worst u* %.2e, sigma* %.2e\n",
              n, n_overdriven, n_two_wave, worst_u, worst_s);
  EXPECT_GE(n, 40);
  EXPECT_GE(n_overdriven, 2);
  EXPECT_GE(n_two_wave, 10);
}

TEST(ExactShock, IsolatedShocksAreReproducedByTheExactSolver) {
  // The exact solver itself returns the Hugoniot state it was built from (no left wave).
  for (const Case& c : shock_cases()) {
    if (c.name.find(':') != std::string::npos) continue;  // collisions
    SCOPED_TRACE(c.name);
    const ExactSolution x = exact::solve_exact(c.l, c.r, *c.ml, *c.mr);
    EXPECT_LE(std::abs(x.u_star - c.l.u) / (std::abs(c.l.u - c.r.u)), 1e-12);
    EXPECT_LE(test::rel_diff(x.sigma_star, c.l.sigma()), 1e-12);
    // no left wave, up to a round-off sliver (the inner root's 4 ulp in rho)
    EXPECT_LE(test::rel_diff(x.left_star.rho, c.l.rho), 1e-14);
  }
}

TEST(ExactShock, HllceWithExactShockSpeeds) {
  // HLLCE has one wave per side and continuous p*: exact where the star state is reached by one shock
  // per side and the (clamped) deviators agree; otherwise its error is recorded here.
  std::printf("%-40s %12s %12s  %s\n", "HLLCE exact-shock", "u* rel", "sigma* rel", "");
  for (const Case& c : shock_cases()) {
    if (c.name.rfind("random", 0) == 0) continue;
    SCOPED_TRACE(c.name);
    const ExactSolution x = exact::solve_exact(c.l, c.r, *c.ml, *c.mr);
    const RiemannResult r = solve_riemann(RiemannSolverKind::hllce, WaveSpeeds::exact_shock, c.l, c.r, *c.ml, *c.mr);
    const Errors e = errors(r, x, std::abs(c.l.u - c.r.u) + 1.0);
    bool one_wave = x.left_waves().size() <= 1 && x.right_waves().size() <= 1;
    const bool same_s = std::abs(x.left_star.s - x.right_star.s) <= 1e-9 * (std::abs(x.left_star.s) + 1.0);
    const bool elastic = x.waves().size() <= 3 && std::all_of(x.waves().begin(), x.waves().end(), [](const auto& w) {
                           return w.kind == WaveKind::elastic_shock || w.kind == WaveKind::contact;
                         });
    const bool expected_exact = one_wave && (same_s || elastic);
    // predicted exact: one shock per side and equal star deviators (or all elastic). HLLCE can also be
    // exact outside that prediction: its own linear s* may coincide on both sides (e.g. s_L = s_R = 0).
    const bool measured_exact = e.u <= 1e-10 && e.sigma <= 1e-10;
    std::printf("%-40s %12.2e %12.2e  %s\n", c.name.c_str(), e.u, e.sigma,
                expected_exact ? "exact (predicted)" : (measured_exact ? "exact (HLLCE's own s* coincide)" : "inexact"));
    if (expected_exact) {
      EXPECT_LE(e.u, 1e-10) << c.name;
      EXPECT_LE(e.sigma, 1e-10) << c.name;
    }
  }
}

TEST(ExactShock, PaperSpeedsErrorTable) {
  // The paper's cases with the paper's speeds (3.37): the error of the approximate speeds.
  // Bounds: the measured values (printed; recorded in the comment of each row) plus ~20 %, and 1e-14
  // where the error is round-off (symmetric problems: u* = u_mid exactly). A regression guard: a change
  // in either solver or in the speeds (3.37) that moves these errors by more than ~20 % fails here.
  struct Row {
    Case c;
    double bound_mhllcep_u, bound_mhllcep_s, bound_hllce_u, bound_hllce_s;
  };
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const Material cu_el{"copper (Y0=3e12)", cu.eos, ElasticPerfectlyPlastic{4.5e10, 3e12}};
  const Material al_el{"aluminium (Y0=3e12)", al.eos, ElasticPerfectlyPlastic{2.76e10, 3e12}};
  const std::vector<Row> rows = {
      // measured: MHLLCEP 0 / 1.258e-1, HLLCE 0 / 1.270e-1
      {{"piston (Cu 40 m/s on Cu)", {8930.0, 40.0, 1e5, 0.0}, {8930.0, 0.0, 1e5, 0.0}, &cu, &cu}, 1e-14, 0.15, 1e-14, 0.15},
      // measured: MHLLCEP 7e-17 / 1.723e-1, HLLCE 0 / 1.784e-1
      {{"Wilkins (Al 800 m/s on Al)", {2785.0, 800.0, 1e-6, 0.0}, {2785.0, 0.0, 1e-6, 0.0}, &al, &al}, 1e-14, 0.21, 1e-14, 0.21},
      // measured: both 6.496e-2 / 7.346e-2 (elastic: the solvers coincide)
      {{"MM1 (Cu 100 m/s on Al, elastic)", {8930.0, 100.0, 1e-12, 0.0}, {2785.0, 0.0, 1e-12, 0.0}, &cu_el, &al_el}, 0.078, 0.088, 0.078, 0.088},
      // measured: MHLLCEP 6.891e-2 / 1.135e-1, HLLCE 8.650e-2 / 1.273e-1
      {{"MM2 (Cu 60 m/s on Al)", {8930.0, 60.0, 1e-12, 0.0}, {2785.0, 0.0, 1e-12, 0.0}, &cu, &al}, 0.083, 0.136, 0.104, 0.153},
      {{"MM2 mirror (Al 60 m/s on Cu)", {2785.0, 60.0, 1e-12, 0.0}, {8930.0, 0.0, 1e-12, 0.0}, &al, &cu}, 0.083, 0.136, 0.104, 0.153},
  };
  std::printf("%-34s %11s %11s %11s %11s\n", "paper speeds (3.37)", "MHLLCEP u*", "sigma*", "HLLCE u*", "sigma*");
  for (const Row& row : rows) {
    const Case& c = row.c;
    const ExactSolution x = exact::solve_exact(c.l, c.r, *c.ml, *c.mr);
    const double us = std::abs(c.l.u - c.r.u);
    const Errors em = errors(solve_riemann(RiemannSolverKind::mhllcep, WaveSpeeds::paper, c.l, c.r, *c.ml, *c.mr), x, us);
    const Errors eh = errors(solve_riemann(RiemannSolverKind::hllce, WaveSpeeds::paper, c.l, c.r, *c.ml, *c.mr), x, us);
    std::printf("%-34s %11.3e %11.3e %11.3e %11.3e\n", c.name.c_str(), em.u, em.sigma, eh.u, eh.sigma);
    EXPECT_LE(em.u, row.bound_mhllcep_u) << c.name;
    EXPECT_LE(em.sigma, row.bound_mhllcep_s) << c.name;
    EXPECT_LE(eh.u, row.bound_hllce_u) << c.name;
    EXPECT_LE(eh.sigma, row.bound_hllce_s) << c.name;
  }
}

TEST(ExactShock, AVanishingJumpMovesAtTheSoundSpeedAndStaysFinite) {
  // The fuzzer's finding (verification/fuzz/findings): two gas states 4e-14 apart. The exact
  // solver's vanishing shocks move with the material (its mass flux dsig/tau is round-off there), so
  // MHLLCEP / HLLCE with exact-shock speeds had lambda_left = lambda_right = u and divided by
  // m_l - m_r = 0 (NaN). A jump below 1e-8 relative now takes the characteristic speed
  // (exact_shock.cpp): both solvers return the trivial star state, u* = u to round-off of u and
  // sigma* = sigma to 1e-12 of p. (The exact solver's own speeds for such a wave are the acoustic
  // limit since finding 9.)
  const Material gas{"gas", make_ideal_gas(1.4), Hydrodynamic{}};
  const State l{999.99999999995907, 1999.9999999999995, 999999999.99999595, 0.0};
  const State r{999.99999999999795, 1999.9999999999995, 999999999.99999595, 0.0};
  for (const auto kind : {RiemannSolverKind::mhllcep, RiemannSolverKind::hllce}) {
    const RiemannResult res = solve_riemann(kind, WaveSpeeds::exact_shock, l, r, gas, gas);
    EXPECT_NEAR(res.u_star, l.u, 8 * test::kEps * l.u) << name_of(kind);
    EXPECT_NEAR(res.sigma_star, l.sigma(), 1e-12 * l.p) << name_of(kind);
    EXPECT_NEAR(res.sigma_star_right, l.sigma(), 1e-12 * l.p) << name_of(kind);
  }
}

TEST(ExactShock, AVanishingPlasticShockKeepsMhllcepExact) {
  // Fuzzer finding 11: copper states at yield in compression (s = -2 Y0 / 3) and p = -2 GPa, with
  // jumps of 5e-9 and 8e-9 in density: two vanishing plastic shocks. exact-shock took the elastic
  // sound speed for any vanishing jump, so MHLLCEP's corrector speeds were the elastic
  // characteristics (-6891, 2441 m/s) where the exact waves are plastic (-6204, 1500 m/s), and
  // sigma* missed the exact one by 177 Pa (9e-8 relative; the fuzzer's bound is 1e-9). A shock now
  // always takes the exact solver's speed (whose weak-jump limit is the right branch's c). Bound:
  // 1e-12 of sigma* and of the velocity scale c (measured 1.2e-14 / 1.1e-16 after the fix).
  const Material& cu = builtin_material("copper");
  const State l{9610.8795165427091, -1999.9999522115859, -2e9, -6e7};
  const State r{8037.0, -2000.0, -2e9, -6e7};
  const exact::ExactSolution x = exact::solve_exact(l, r, cu, cu);
  for (const auto& w : x.waves()) ASSERT_FALSE(exact::is_fan(w.kind)) << "the case must be shock-only";
  const RiemannResult res = solve_riemann(RiemannSolverKind::mhllcep, WaveSpeeds::exact_shock, l, r, cu, cu);
  EXPECT_NEAR(res.sigma_star, x.sigma_star, 1e-12 * std::abs(x.sigma_star));
  EXPECT_NEAR(res.u_star, x.u_star, 1e-12 * 4000.0);
}

}  // namespace
}  // namespace ep1d
