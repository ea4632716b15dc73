// The HLL baseline (riemann/hll.hpp, MODEL.md 3.5): the properties it must have, and — measured,
// where informative — those it must not: no contact wave (one mixed star state at a material
// interface, not a jump solution of either side) and no plastic wave (not exact on a two-wave side,
// even with exact-shock speeds). What it shares with Rusanov (the fixed point, the exact mirror
// image, continuity and both momentum relations): baseline_test.cpp. Round-off scales:
// baseline_support.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "baseline_support.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

RiemannResult hll(const State& l, const State& r, const Material& ml, const Material& mr, WaveSpeeds ws) {
  return test::solve_with<HllSolver>(l, r, ml, mr, ws);
}

TEST(Hll, IsMhllcepsPredictorAndUnclampedHllce) {
  // MODEL.md 3.5 B6 item 1: with the same speeds, HLL's (u*, sigma*) are MHLLCEP's wherever MHLLCEP
  // finds no plastic wave, and HLLCE's wherever HLLCE clamps nothing (HLLCE's plastic flags). The
  // same formulas in other operation orders (HLLCE's through its x_K = s-bar): 64 ulps. Where
  // MHLLCEP does find a plastic wave they differ by a physical amount (counted, and required on at
  // least one problem in ten: the random set has a third of its sides at yield).
  for (const WaveSpeeds ws : test::kStrategies) {
    std::size_t elastic = 0, plastic_differ = 0, plastic = 0;
    for (const auto& pb : test::random_problems(2104, test::kProblems)) {
      const State &l = pb.left, &r = pb.right;
      const Material &ml = *pb.left_material, &mr = *pb.right_material;
      const RiemannResult h = hll(l, r, ml, mr, ws);
      const RiemannResult m = test::solve_with<MhllcepSolver>(l, r, ml, mr, ws);
      const RiemannResult c = test::solve_with<HllceSolver>(l, r, ml, mr, ws);
      const double us = test::u_scale(l, r, ml, mr), ss = test::sigma_scale(l, r, ml, mr);
      if (!m.plastic_left && !m.plastic_right) {
        ++elastic;
        EXPECT_NEAR(h.u_star, m.u_star, 64 * test::kEps * us) << pb.describe();
        EXPECT_NEAR(h.sigma_star, m.sigma_star, 64 * test::kEps * ss) << pb.describe();
      } else {
        ++plastic;
        if (std::abs(h.sigma_star - m.sigma_star) > 1e-6 * std::abs(m.sigma_star)) ++plastic_differ;
      }
      if (!c.plastic_left && !c.plastic_right) {
        EXPECT_NEAR(h.u_star, c.u_star, 64 * test::kEps * us) << pb.describe();
        EXPECT_NEAR(h.sigma_star, c.sigma_star, 64 * test::kEps * ss) << pb.describe();
      }
    }
    std::printf("[hll vs mhllcep, %s] %zu problems without a plastic wave (equal), %zu with one, of which %zu differ"
                " by > 1e-6 in sigma*\n",
                std::string(name_of(ws)).c_str(), elastic, plastic, plastic_differ);
    EXPECT_GT(elastic, test::kProblems / 10);
    EXPECT_GT(plastic_differ, test::kProblems / 10);
  }
}

TEST(Hll, FluidLimitIsClassicalHll) {
  // mu = Y0 = 0: the HLL state and flux of Toro (2009) eqs. 10.21 and 10.20, in Eulerian conserved
  // variables with the same (Davis) speeds, written here independently of hll.hpp: rho*, u* =
  // (rho u)*/rho*, e* = (rho E)*/rho* - u*^2/2 (B3'), and sigma* = u* F^rho - F^(rho u) (B5).
  // Tolerances: 64 ulps of each quantity's scale (L = the largest |lambda|, W = lambda_r - lambda_l):
  // the Eulerian sums carry terms ~ rho L, rho L^2 + p, (rho E + p) L, divided by W.
  const Material fluids[] = {
      Material{"air", make_ideal_gas(1.4), Hydrodynamic{}},
      Material{"water", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}},
      Material{"copper-fluid", builtin_material("copper").eos, Hydrodynamic{}},
  };
  std::mt19937_64 rng(2105);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst[4] = {0, 0, 0, 0};
  for (const WaveSpeeds ws : test::kStrategies) {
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
          const RiemannResult h = hll(l, r, ml, mr, ws);
          const double cl = with_medium(ml, [&](const auto& m) { return std::sqrt(bulk_sound_speed2(m.eos, l.rho, l.p)); });
          const double cr = with_medium(mr, [&](const auto& m) { return std::sqrt(bulk_sound_speed2(m.eos, r.rho, r.p)); });
          const double sl = std::min({l.u - cl, r.u - cr, 0.0}), sr = std::max({l.u + cl, r.u + cr, 0.0});
          const test::Conserved ql = test::conserved(ml, l), qr = test::conserved(mr, r);
          const test::GasFlux fl = test::gas_flux(ml, l), fr = test::gas_flux(mr, r);
          const double w = sr - sl;
          const double rho = (sr * qr.rho - sl * ql.rho - (fr.mass - fl.mass)) / w;
          const double mom = (sr * qr.mom - sl * ql.mom - (fr.mom - fl.mom)) / w;
          const double ener = (sr * qr.ener - sl * ql.ener - (fr.ener - fl.ener)) / w;
          const double f_mass = (sr * fl.mass - sl * fr.mass + sl * sr * (qr.rho - ql.rho)) / w;
          const double f_mom = (sr * fl.mom - sl * fr.mom + sl * sr * (qr.mom - ql.mom)) / w;
          const double u = mom / rho, e = ener / rho - 0.5 * u * u;
          const double big_l = std::fmax(-sl, sr), rho_max = std::fmax(l.rho, r.rho);
          const double amp = big_l / w;  // the divisions' amplification
          const double s_rho = rho_max * amp, s_u = big_l * amp;
          const double s_p = (rho_max * big_l * big_l + l.p + r.p) * amp;
          const double s_e = (std::fmax(ql.ener, qr.ener) + l.p + r.p) / std::fmin(l.rho, r.rho) * amp + big_l * big_l;
          const double err[4] = {std::abs(h.left_star.rho - rho) / s_rho, std::abs(h.u_star - u) / s_u,
                                 std::abs(h.left_star.e - e) / s_e, std::abs(h.sigma_star - (u * f_mass - f_mom)) / s_p};
          for (int k = 0; k < 4; ++k) {
            worst[k] = std::fmax(worst[k], err[k] / test::kEps);
            EXPECT_LT(err[k], 64 * test::kEps) << "component " << k << " " << ml.name << "|" << mr.name;
          }
          EXPECT_EQ(h.left_star.s, 0.0);
          EXPECT_EQ(h.right_star.s, 0.0);
        }
      }
    }
  }
  std::printf("[hll fluid limit] worst error in ulps of the scale: rho %.1f, u %.1f, e %.1f, sigma %.1f\n", worst[0],
              worst[1], worst[2], worst[3]);
}

TEST(Hll, ContactAtRestUnderOneStressIsAMixture) {
  // Copper against aluminium, both at rest at p = 1 GPa, s = 0: an equilibrium; the exact solution
  // has no waves and keeps rho_Cu | rho_Al. HLL keeps what the scheme reads: u* = 0 exactly (B4's
  // numerator is 0) and sigma* = sigma to two roundings. What it does not have (MODEL.md 3.5 B6
  // item 2, B8): its star state is one mixed density, strictly between the two, with each side's
  // EOS at that density far from sigma (measured: printed); and the HLL flux's own volume component
  // u_tau (B6) would move the node at ~3e3 m/s — which is why the node moves with B4 instead.
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const State l{8930.0 * (1 + 1e9 / (8930.0 * 3940.0 * 3940.0)), 0.0, 1e9, 0.0};
  const State r{2785.0 * (1 + 1e9 / (2785.0 * 5328.0 * 5328.0)), 0.0, 1e9, 0.0};
  const RiemannResult h = hll(l, r, cu, al, WaveSpeeds::paper);
  const RiemannResult x = solve_riemann(RiemannSolverKind::exact, WaveSpeeds::paper, l, r, cu, al);
  EXPECT_EQ(h.u_star, 0.0);
  EXPECT_NEAR(h.sigma_star, -1e9, 2 * test::kEps * 1e9);
  EXPECT_NEAR(x.left_star.rho, l.rho, 1e-12 * l.rho);  // the oracle: no wave, the two densities
  EXPECT_NEAR(x.right_star.rho, r.rho, 1e-12 * r.rho);
  EXPECT_EQ(h.left_star.rho, h.right_star.rho);
  EXPECT_GT(h.left_star.rho, r.rho * 1.1);
  EXPECT_LT(h.left_star.rho, l.rho / 1.1);
  const double a_l = l.rho * (h.lambda_left - l.u), a_r = r.rho * (h.lambda_right - r.u);
  const double u_tau = -a_l * a_r * (1 / r.rho - 1 / l.rho) / (a_r - a_l);
  std::printf("[hll Cu|Al contact at rest, p = 1 GPa] rho* = %.1f (Cu %.1f, Al %.1f); sigma(left_star) = %.4g,"
              " sigma(right_star) = %.4g, sigma* = %.4g Pa; HLL volume-flux velocity u_tau = %.1f m/s\n",
              h.left_star.rho, l.rho, r.rho, h.left_star.sigma(), h.right_star.sigma(), h.sigma_star, u_tau);
  EXPECT_GT(std::abs(h.left_star.sigma() - h.sigma_star), 1.0 * std::abs(h.sigma_star));
  EXPECT_GT(std::abs(h.right_star.sigma() - h.sigma_star), 1.0 * std::abs(h.sigma_star));
  EXPECT_GT(u_tau, 1e3);
}

TEST(Hll, StarStateIsNotAJumpSolutionAtAnInterface) {
  // Copper at 50 m/s onto aluminium at rest (elastic-plastic impact): an HLLC-type star state obeys
  // each side's mass jump rho*_K (lambda_K - u*) = a_K; the HLL state does not (B6 item 3: the mass
  // flux j of B5 is the difference). Measured: printed; required beyond 1 % on both sides.
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const State l{8930.0, 50.0, 1e5, 0.0}, r{2785.0, 0.0, 1e5, 0.0};
  const RiemannResult h = hll(l, r, cu, al, WaveSpeeds::paper);
  const double a_l = l.rho * (h.lambda_left - l.u), a_r = r.rho * (h.lambda_right - r.u);
  const double jl = h.left_star.rho * (h.lambda_left - h.u_star) / a_l - 1;
  const double jr = h.right_star.rho * (h.lambda_right - h.u_star) / a_r - 1;
  std::printf("[hll Cu 50 m/s onto Al] relative mass-jump residuals: left %.3g, right %.3g\n", jl, jr);
  EXPECT_GT(std::abs(jl), 1e-2);
  EXPECT_GT(std::abs(jr), 1e-2);
}

TEST(Hll, ExactOnlyWithExactShockSpeedsAndOneShockPerSide) {
  // B6 item 3. With exact-shock speeds, a problem whose every wave is a single shock per side has
  // the exact (u*, sigma*) (the two jump conditions are B4-B5): 1e-10 relative (exact_shock_test.cpp
  // measures <= 1e-10 for MHLLCEP on such problems; the speeds carry the oracle's round-off). Where a
  // side has a precursor and a plastic shock the chord is not a jump solution: measured, printed,
  // and required beyond 1e-4 relative in sigma*, while MHLLCEP with the same speeds stays exact.
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const Material air{"air", make_ideal_gas(1.4), Hydrodynamic{}};
  struct Case {
    const char* name;
    State l, r;
    const Material *ml, *mr;
  };
  const Case single[] = {
      {"Cu 6 m/s onto Cu (elastic shocks)", {8930, 6, 1e5, 0}, {8930, 0, 1e5, 0}, &cu, &cu},
      {"Cu 6 m/s onto Al (elastic shocks)", {8930, 6, 1e5, 0}, {2785, 0, 1e5, 0}, &cu, &al},
      {"air collision (gas shocks)", {1.0, 100, 1e5, 0}, {0.5, -100, 2e5, 0}, &air, &air},
  };
  for (const Case& c : single) {
    const exact::ExactSolution x = exact::solve_exact(c.l, c.r, *c.ml, *c.mr);
    ASSERT_TRUE(test::shocks_only(x, 1)) << c.name;
    const RiemannResult h = hll(c.l, c.r, *c.ml, *c.mr, WaveSpeeds::exact_shock);
    EXPECT_NEAR(h.u_star, x.u_star, 1e-10 * std::abs(c.l.u - c.r.u)) << c.name;
    EXPECT_NEAR(h.sigma_star, x.sigma_star, 1e-10 * std::abs(x.sigma_star)) << c.name;
  }
  const State l{8930, 60, 1e5, 0}, r{8930, 0, 1e5, 0};
  const exact::ExactSolution x = exact::solve_exact(l, r, cu, cu);
  ASSERT_TRUE(test::shocks_only(x, 2));
  ASSERT_EQ(x.left_waves().size(), 2u);
  const RiemannResult h = hll(l, r, cu, cu, WaveSpeeds::exact_shock);
  const RiemannResult m = test::solve_with<MhllcepSolver>(l, r, cu, cu, WaveSpeeds::exact_shock);
  const double eh = std::abs(h.sigma_star - x.sigma_star) / std::abs(x.sigma_star);
  const double em = std::abs(m.sigma_star - x.sigma_star) / std::abs(x.sigma_star);
  std::printf("[Cu 60 m/s onto Cu, exact-shock speeds] relative sigma* error: hll %.3g, mhllcep %.3g\n", eh, em);
  EXPECT_GT(eh, 1e-4);
  EXPECT_LT(em, 1e-10);
}

TEST(Hll, PlasticImpactClampsTheStarDeviatorWithoutAPrecursor) {
  // Copper at 60 m/s onto copper (precursor + plastic shock on each side in the exact solution): the
  // HLL star deviator is driven past -2Y0/3 and returned to it; both sides are flagged plastic, but
  // there is no precursor (lambda_precursor_* NaN). With the paper's (elastic) speeds its sigma* is
  // further from the exact one than MHLLCEP's, but barely (measured: 0.163 against 0.162): the
  // elastic speeds, not the missing precursor, dominate both errors here.
  const Material& cu = builtin_material("copper");
  const State l{8930, 60, 1e5, 0}, r{8930, 0, 1e5, 0};
  const RiemannResult h = hll(l, r, cu, cu, WaveSpeeds::paper);
  const RiemannResult m = test::solve_with<MhllcepSolver>(l, r, cu, cu, WaveSpeeds::paper);
  const RiemannResult x = solve_riemann(RiemannSolverKind::exact, WaveSpeeds::paper, l, r, cu, cu);
  EXPECT_TRUE(h.plastic_left);
  EXPECT_TRUE(h.plastic_right);
  EXPECT_EQ(h.left_star.s, -2.0 * cu.yield_strength() / 3.0);
  EXPECT_TRUE(std::isnan(h.lambda_precursor_left));
  EXPECT_TRUE(std::isnan(h.lambda_precursor_right));
  const double eh = std::abs(h.sigma_star - x.sigma_star) / std::abs(x.sigma_star);
  const double em = std::abs(m.sigma_star - x.sigma_star) / std::abs(x.sigma_star);
  std::printf("[Cu 60 m/s onto Cu, paper speeds] relative sigma* error: hll %.3g, mhllcep %.3g\n", eh, em);
  EXPECT_GT(eh, em);
}

}  // namespace
}  // namespace ep1d
