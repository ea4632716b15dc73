// The Rusanov / local Lax-Friedrichs baseline (riemann/rusanov.hpp, MODEL.md 3.6): HLL with both
// waves at one speed S about the mean velocity. The properties it must have, and — measured, where
// informative — those it must not: neither side's own wave speed (not exact on an asymmetric
// shock-only problem even with exact-shock speeds), more diffusion than HLL. What it shares with HLL
// (the fixed point, the exact mirror image, continuity and both momentum relations):
// baseline_test.cpp. Round-off scales: baseline_support.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "baseline_support.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

RiemannResult rusanov(const State& l, const State& r, const Material& ml, const Material& mr, WaveSpeeds ws) {
  return test::solve_with<RusanovSolver>(l, r, ml, mr, ws);
}

TEST(Rusanov, OneSpeedAboutTheMeanAtLeastTheSignalSpeedsAndHlls) {
  // R1: lambda_l + lambda_r = 2 u_bar (to roundings of u_bar + S: 4 ulps), S >= |u_K - u_bar| + c_K
  // (the elastic signal speeds in the mean frame, paper strategy), and both waves outside HLL's (the
  // same strategy pair), so both mass fluxes at least HLL's.
  for (const auto& pb : test::random_problems(2203, test::kProblems)) {
    const State &l = pb.left, &r = pb.right;
    const Material &ml = *pb.left_material, &mr = *pb.right_material;
    const RiemannResult q = rusanov(l, r, ml, mr, WaveSpeeds::paper);
    const RiemannResult h = test::solve_with<HllSolver>(l, r, ml, mr, WaveSpeeds::paper);
    const double u_bar = 0.5 * (l.u + r.u), s = q.lambda_right - u_bar;
    EXPECT_NEAR(u_bar - q.lambda_left, s, 4 * test::kEps * (std::abs(u_bar) + s)) << pb.describe();
    const double cl = test::impedance(ml, l) / l.rho, cr = test::impedance(mr, r) / r.rho;
    EXPECT_GE(s * (1 + 4 * test::kEps), std::fmax(std::abs(l.u - u_bar) + cl, std::abs(r.u - u_bar) + cr)) << pb.describe();
    // u_bar -+ S with S = lambda_K - u_bar (or u_bar - lambda_K) for the farther K returns that
    // lambda_K to an ulp of |u_bar| + S, not always exactly.
    const double ulp = 2 * test::kEps * (std::abs(u_bar) + s);
    EXPECT_LE(q.lambda_left, h.lambda_left + ulp) << pb.describe();
    EXPECT_GE(q.lambda_right, h.lambda_right - ulp) << pb.describe();
  }
}

TEST(Rusanov, FluidLimitIsClassicalRusanovInTheMeanFrame) {
  // mu = Y0 = 0: Toro (2009) 10.5.1's Rusanov state and flux, U* = (U_l + U_r)/2 - (F_r - F_l)/(2S),
  // F = (F_l + F_r)/2 - S (U_r - U_l)/2, in Eulerian conserved variables in the frame moving with
  // u_bar (velocities u - u_bar), S = max_K(|u_K - u_bar| + c_K, |u_bar|) (R1), written here
  // independently of rusanov.hpp: rho*, u* = u_bar + (rho u)'*/rho*, e*, and sigma* = u'* F^rho -
  // F^(rho u) (B5, frame-invariant). 64 ulps of the scales (as Hll.FluidLimitIsClassicalHll).
  const Material fluids[] = {
      Material{"air", make_ideal_gas(1.4), Hydrodynamic{}},
      Material{"water", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}},
      Material{"copper-fluid", builtin_material("copper").eos, Hydrodynamic{}},
  };
  std::mt19937_64 rng(2204);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst[4] = {0, 0, 0, 0};
  for (const Material& ml : fluids) {
    for (const Material& mr : fluids) {
      for (int i = 0; i < 50; ++i) {
        const auto draw = [&](const Material& m) {
          const bool gas = std::holds_alternative<IdealGas>(m.eos);
          const double rho = gas ? 0.1 + 2 * unit(rng) : (m.name == "water" ? 1000.0 : 8930.0) * (0.99 + 0.02 * unit(rng));
          const double p = gas ? 1e4 + 1e6 * unit(rng) : 1e5 + 1e9 * unit(rng);
          const double umax = gas ? 300.0 : 100.0;
          return State{rho, umax * (2 * unit(rng) - 1), p, 0.0};
        };
        const State l = draw(ml), r = draw(mr);
        const RiemannResult q = rusanov(l, r, ml, mr, WaveSpeeds::paper);
        const double cl = with_medium(ml, [&](const auto& m) { return std::sqrt(bulk_sound_speed2(m.eos, l.rho, l.p)); });
        const double cr = with_medium(mr, [&](const auto& m) { return std::sqrt(bulk_sound_speed2(m.eos, r.rho, r.p)); });
        const double u_bar = 0.5 * (l.u + r.u);
        const double s = std::max({std::abs(l.u - u_bar) + cl, std::abs(r.u - u_bar) + cr, std::abs(u_bar)});
        const State lm{l.rho, l.u - u_bar, l.p, 0.0}, rm{r.rho, r.u - u_bar, r.p, 0.0};
        const test::Conserved ql = test::conserved(ml, lm), qr = test::conserved(mr, rm);
        const test::GasFlux fl = test::gas_flux(ml, lm), fr = test::gas_flux(mr, rm);
        const double rho = 0.5 * (ql.rho + qr.rho) - (fr.mass - fl.mass) / (2 * s);
        const double mom = 0.5 * (ql.mom + qr.mom) - (fr.mom - fl.mom) / (2 * s);
        const double ener = 0.5 * (ql.ener + qr.ener) - (fr.ener - fl.ener) / (2 * s);
        const double f_mass = 0.5 * (fl.mass + fr.mass) - 0.5 * s * (qr.rho - ql.rho);
        const double f_mom = 0.5 * (fl.mom + fr.mom) - 0.5 * s * (qr.mom - ql.mom);
        const double um = mom / rho, u = u_bar + um;
        const double e = ener / rho - 0.5 * um * um;
        const double rho_max = std::fmax(l.rho, r.rho), big = s + std::abs(u_bar);
        const double s_rho = rho_max, s_u = big, s_p = rho_max * big * big + l.p + r.p;
        const double s_e = (std::fmax(ql.ener, qr.ener) + l.p + r.p) / std::fmin(l.rho, r.rho) + big * big;
        const double err[4] = {std::abs(q.left_star.rho - rho) / s_rho, std::abs(q.u_star - u) / s_u,
                               std::abs(q.left_star.e - e) / s_e, std::abs(q.sigma_star - (um * f_mass - f_mom)) / s_p};
        for (int k = 0; k < 4; ++k) {
          worst[k] = std::fmax(worst[k], err[k] / test::kEps);
          EXPECT_LT(err[k], 64 * test::kEps) << "component " << k << " " << ml.name << "|" << mr.name;
        }
        EXPECT_EQ(q.left_star.s, 0.0);
      }
    }
  }
  std::printf("[rusanov fluid limit] worst error in ulps of the scale: rho %.1f, u %.1f, e %.1f, sigma %.1f\n", worst[0],
              worst[1], worst[2], worst[3]);
}

TEST(Rusanov, MoreDiffusiveThanHllOnAVelocityJump) {
  // A pure velocity jump under one stress (Cu/Al at p = 1e5 Pa, 50 m/s compression): sigma* - sigma
  // = -Z_eff (u_l - u_r) with Z_eff = -a_l a_r / (a_r - a_l) (B5, the series impedance), increasing in
  // both |a_K|, and Rusanov's |a_K| are at least HLL's. Printed beside the exact values.
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const State l{8930.0, 50.0, 1e5, 0.0}, r{2785.0, 0.0, 1e5, 0.0};
  const RiemannResult q = rusanov(l, r, cu, al, WaveSpeeds::paper);
  const RiemannResult h = test::solve_with<HllSolver>(l, r, cu, al, WaveSpeeds::paper);
  const RiemannResult x = solve_riemann(RiemannSolverKind::exact, WaveSpeeds::paper, l, r, cu, al);
  std::printf("[Cu 50 m/s onto Al] sigma*: rusanov %.6g, hll %.6g, exact %.6g Pa; u*: %.4f, %.4f, %.4f m/s\n",
              q.sigma_star, h.sigma_star, x.sigma_star, q.u_star, h.u_star, x.u_star);
  EXPECT_LT(q.sigma_star, h.sigma_star);  // more compression: the larger effective impedance
}

TEST(Rusanov, ExactOnlyWhenBothShocksHaveOneMassSpeed) {
  // R1's symmetric pair: with exact-shock speeds a symmetric impact (Cu at +-3 m/s, elastic shocks
  // symmetric about u_bar = 0) has the exact (u*, sigma*) (1e-10, as in Hll.ExactOnlyWithExactShockSpeedsAndOneShockPerSide),
  // an asymmetric one (Cu onto Al) does not: measured, printed, required beyond 1e-3 relative.
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  {
    const State l{8930, 3, 1e5, 0}, r{8930, -3, 1e5, 0};
    const exact::ExactSolution x = exact::solve_exact(l, r, cu, cu);
    ASSERT_TRUE(test::shocks_only(x, 1));
    const RiemannResult q = rusanov(l, r, cu, cu, WaveSpeeds::exact_shock);
    EXPECT_NEAR(q.u_star, x.u_star, 1e-10 * 6.0);
    EXPECT_NEAR(q.sigma_star, x.sigma_star, 1e-10 * std::abs(x.sigma_star));
  }
  const State l{8930, 6, 1e5, 0}, r{2785, 0, 1e5, 0};
  const exact::ExactSolution x = exact::solve_exact(l, r, cu, al);
  ASSERT_TRUE(test::shocks_only(x, 1));
  const RiemannResult q = rusanov(l, r, cu, al, WaveSpeeds::exact_shock);
  const double es = std::abs(q.sigma_star - x.sigma_star) / std::abs(x.sigma_star);
  const double eu = std::abs(q.u_star - x.u_star) / 6.0;
  std::printf("[Cu 6 m/s onto Al, exact-shock speeds] rusanov relative errors: sigma* %.3g, u* %.3g\n", es, eu);
  EXPECT_GT(es, 1e-3);
}

}  // namespace
}  // namespace ep1d
