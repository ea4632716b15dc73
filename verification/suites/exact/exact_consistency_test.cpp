// Internal consistency of the exact solver on seeded random problems over several metals:
// Rankine-Hugoniot residuals across every shock, continuity of u and sigma at the contact, mirror
// symmetry, Galilean invariance, the fan relations against an independent adaptive Runge-Kutta
// integration (boost::numeric::odeint, Dormand-Prince 5(4)), and sample() against the wave list.
#include <gtest/gtest.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <random>
#include <string>

#include "ep1d/core/error.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/exact/exact.hpp"
#include "wave_curve.hpp"  // private to solver/src/exact: white-box checks of the curves
#include "ep1d/riemann/exact_adapter.hpp"
#include "ep1d/riemann/riemann.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

using exact::ExactSolution;
using exact::Wave;
using exact::WaveKind;

/// Seeded random problems over copper, aluminium, tantalum and steel-304, all yield regimes.
std::vector<test::Problem> problems(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  static const char* names[] = {"copper", "aluminium", "tantalum", "steel-304"};
  const test::Regime regimes[] = {test::Regime::elastic, test::Regime::at_yield_compression,
                                  test::Regime::at_yield_tension};
  std::vector<test::Problem> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Material* ml = &builtin_material(names[i % 4]);
    const Material* mr = &builtin_material(names[(i / 4) % 4]);
    const State l = test::random_state(rng, *ml, regimes[(i / 16) % 3], 300.0);
    const State r = test::random_state(rng, *mr, regimes[(i / 48) % 3], 300.0);
    out.push_back({l, r, ml, mr});
  }
  return out;
}

double energy_density(const ThermoState& w) { return w.rho * (w.e + 0.5 * w.u * w.u); }

/// Rankine-Hugoniot residuals (mass, momentum, energy) of a jump, each relative to the size of its flux.
std::array<double, 3> rh_residuals(const Wave& w) {
  const ThermoState& a = w.ahead;
  const ThermoState& b = w.behind;
  const double lam = w.speed();
  const double ma = a.rho * (a.u - lam), mb = b.rho * (b.u - lam);
  const double mom_a = ma * a.u - a.sigma(), mom_b = mb * b.u - b.sigma();
  const double en_a = energy_density(a) * (a.u - lam) - a.sigma() * a.u;
  const double en_b = energy_density(b) * (b.u - lam) - b.sigma() * b.u;
  const double sm = std::abs(ma) + std::abs(mb);
  const double smom = std::abs(ma * a.u) + std::abs(a.sigma()) + std::abs(mb * b.u) + std::abs(b.sigma());
  const double sen = std::abs(energy_density(a) * (a.u - lam)) + std::abs(a.sigma() * a.u) +
                     std::abs(energy_density(b) * (b.u - lam)) + std::abs(b.sigma() * b.u);
  return {std::abs(ma - mb) / sm, std::abs(mom_a - mom_b) / smom, std::abs(en_a - en_b) / sen};
}

bool is_jump(WaveKind k) { return !exact::is_fan(k) && k != WaveKind::contact && k != WaveKind::boundary; }

State mirror(const State& w) { return {w.rho, -w.u, w.p, w.s}; }

TEST(ExactConsistency, RandomProblems) {
  // 432 problems (16 material pairings x 9 regime pairs x 3, +-300 m/s, p in -0.5..1.5 GPa), each
  // solved three times (as is, mirrored, shifted).
  // Bounds: RH residuals 1e-12 relative (the closed-form Hugoniot is exact up to ~10 roundings of
  // flux-sized terms; measured <= ~1e-15); contact: u_L - u_R after the root 1e-11 of the velocity scale
  // (measured up to 1.8e-12: the outer root stops at ~9 ulp of sigma*, the inner ones at 4 ulp of rho,
  // and each fan velocity carries the quadrature's ~1e-13); sigma on each side vs sigma* 1e-12 of the
  // stress scale (the inner root leaves |delta rho| <= 4 ulp, i.e. |delta sigma| ~ rho c^2 4 eps ~ 1e-4 Pa;
  // measured <= 3e-14); symmetry / invariance 1e-11 (two independent solves with those tolerances).
  const auto ps = problems(20260101, 432);
  int n_shocks = 0, n_fans = 0, n_plastic = 0, n_overdriven = 0;
  for (const auto& pb : ps) {
    SCOPED_TRACE(pb.describe());
    const ExactSolution x = exact::solve_exact(pb.left, pb.right, *pb.left_material, *pb.right_material);
    const double u_scale = std::abs(pb.left.u - pb.right.u) + 1.0;
    const double s_scale = std::fmax(std::abs(pb.left.sigma()), std::abs(pb.right.sigma())) + std::abs(x.sigma_star);
    // contact: u and sigma continuous
    EXPECT_LE(x.contact_residual / u_scale, 1e-11);
    EXPECT_LE(std::abs(x.left_star.sigma() - x.sigma_star) / s_scale, 1e-12);
    EXPECT_LE(std::abs(x.right_star.sigma() - x.sigma_star) / s_scale, 1e-12);
    std::size_t iw = 0;
    for (const Wave& w : x.waves()) {
      const bool left = iw++ < x.left_waves().size();
      if (is_jump(w.kind)) {
        ++n_shocks;
        const auto res = rh_residuals(w);
        EXPECT_LE(res[0], 1e-12) << "mass, " << name_of(w.kind);
        EXPECT_LE(res[1], 1e-12) << "momentum, " << name_of(w.kind);
        EXPECT_LE(res[2], 1e-12) << "energy, " << name_of(w.kind);
      }
      if (exact::is_fan(w.kind)) {
        ++n_fans;
        // the head leads: further from the contact than the tail
        if (left) EXPECT_LE(w.head, w.tail + 1e-9 * std::abs(w.head)) << "fan ordering";
        else EXPECT_GE(w.head, w.tail - 1e-9 * std::abs(w.head)) << "fan ordering";
      }
      n_plastic += w.kind == WaveKind::plastic_shock || w.kind == WaveKind::plastic_rarefaction;
      n_overdriven += w.kind == WaveKind::overdriven_shock;
    }
    // mirror symmetry: (L | R) -> (mirror R | mirror L)
    const ExactSolution m = exact::solve_exact(mirror(pb.right), mirror(pb.left), *pb.right_material, *pb.left_material);
    EXPECT_LE(std::abs(m.u_star + x.u_star) / u_scale, 1e-11);
    EXPECT_LE(std::abs(m.sigma_star - x.sigma_star) / s_scale, 1e-11);
    // Galilean invariance: shift every velocity by U
    const double U = 137.0;
    State l2 = pb.left, r2 = pb.right;
    l2.u += U;
    r2.u += U;
    const ExactSolution g = exact::solve_exact(l2, r2, *pb.left_material, *pb.right_material);
    EXPECT_LE(std::abs(g.u_star - x.u_star - U) / (u_scale + U), 1e-11);
    EXPECT_LE(std::abs(g.sigma_star - x.sigma_star) / s_scale, 1e-11);
    ASSERT_EQ(g.waves().size(), x.waves().size());
    for (std::size_t i = 0; i < x.waves().size(); ++i) {
      EXPECT_EQ(g.waves()[i].kind, x.waves()[i].kind);
      EXPECT_NEAR(g.waves()[i].head - U, x.waves()[i].head, 1e-9 * (std::abs(x.waves()[i].head) + U));
    }
  }
  std::printf("random problems: %d jumps, %d fans, %d plastic waves, %d overdriven\n", n_shocks, n_fans, n_plastic,
              n_overdriven);
  EXPECT_GT(n_shocks, 300);
  EXPECT_GT(n_fans, 300);
  EXPECT_GT(n_plastic, 200);
}

/// Independent integration of a fan: d(e, u)/drho = ((p - s)/rho^2, sign c/rho) with s by (3.26) (elastic)
/// or constant (plastic), adaptive Dormand-Prince from the head state to the tail density.
std::array<double, 2> integrate_fan(const Material& mat, const Wave& w, double sign) {
  return with_medium(mat, [&](const auto& m) {
    const bool plastic = w.kind == WaveKind::plastic_rarefaction;
    const ThermoState a = w.ahead;
    using Vec = std::array<double, 2>;
    auto rhs = [&](const Vec& y, Vec& dy, double rho) {
      const double s = plastic ? (a.s > 0 ? m.s_yield() : -m.s_yield()) : a.s - (4.0 / 3.0) * m.mu * std::log(rho / a.rho);
      const double p = pressure(m.eos, rho, y[0]);
      const State st{rho, y[1], p, s};
      const double c2 = plastic ? plastic_sound_speed2(m, st) : elastic_sound_speed2(m, st);
      dy[0] = (p - s) / (rho * rho);
      dy[1] = sign * std::sqrt(c2) / rho;
    };
    Vec y{a.e, a.u};
    using namespace boost::numeric::odeint;
    integrate_adaptive(make_controlled(1e-14, 1e-14, runge_kutta_dopri5<Vec>()), rhs, y, a.rho, w.behind.rho,
                       (w.behind.rho - a.rho) / 50.0);
    return y;
  });
}

TEST(ExactConsistency, FansAgreeWithIndependentIntegrationAndSampling) {
  // The fan end states (e, u) against odeint (tolerance 1e-14 per step; the comparison bound 1e-10 of
  // the velocity scale / of e-scale allows for the ODE integrator's accumulated error over ~50-500 steps).
  // sample(xi): inside a fan the state satisfies u -+ c = xi; at jumps it returns the wave-list states.
  const auto ps = problems(777, 144);
  int checked = 0;
  for (const auto& pb : ps) {
    SCOPED_TRACE(pb.describe());
    const ExactSolution x = exact::solve_exact(pb.left, pb.right, *pb.left_material, *pb.right_material);
    const std::size_t nl = x.left_waves().size();
    std::size_t i = 0;
    for (const Wave& w : x.waves()) {
      const bool left = i++ < nl;
      const Material& mat = left ? *pb.left_material : *pb.right_material;
      const double sign = left ? -1.0 : 1.0;
      if (exact::is_fan(w.kind)) {
        const auto y = integrate_fan(mat, w, sign);
        const double e_scale = std::abs(w.ahead.e) + std::abs(w.behind.e) + std::abs(w.ahead.p / w.ahead.rho) + 1.0;
        EXPECT_LE(std::abs(y[0] - w.behind.e) / e_scale, 1e-10) << "fan energy";
        EXPECT_LE(std::abs(y[1] - w.behind.u) / (std::abs(w.ahead.u - w.behind.u) + 1.0), 1e-10) << "fan velocity";
        // inside the fan
        const double xi = 0.5 * (w.head + w.tail);
        const ThermoState s = x.sample(xi);
        with_medium(mat, [&](const auto& m) {
          const bool plastic = w.kind == WaveKind::plastic_rarefaction;
          const double c = std::sqrt(exact::sound_speed2(m, s.rho, s.e, s.s, plastic));
          EXPECT_LE(std::abs(s.u + sign * c - xi) / (std::abs(xi) + 1.0), 1e-10) << "characteristic in the fan";
        });
        EXPECT_LT(std::fmin(w.behind.rho, w.ahead.rho), s.rho);
        EXPECT_LT(s.rho, std::fmax(w.behind.rho, w.ahead.rho));
        ++checked;
      } else if (is_jump(w.kind)) {
        const double eps = 1e-9 * (std::abs(w.head) + 1.0);
        const ThermoState outside = x.sample(left ? w.head - eps : w.head + eps);
        const ThermoState inside = x.sample(left ? w.head + eps : w.head - eps);
        EXPECT_EQ(outside.rho, w.ahead.rho);
        EXPECT_EQ(inside.rho, w.behind.rho);
      }
    }
    EXPECT_EQ(x.sample(-1e5).rho, pb.left.rho);
    EXPECT_EQ(x.sample(1e5).rho, pb.right.rho);
    EXPECT_EQ(x.sample(x.u_star - 1e-9).rho, x.left_star.rho);
    EXPECT_EQ(x.sample(x.u_star + 1e-9).rho, x.right_star.rho);
  }
  EXPECT_GT(checked, 100);
}

TEST(ExactConsistency, AdapterMatchesSolution) {
  const auto ps = problems(99, 16);
  for (const auto& pb : ps) {
    const ExactSolution x = exact::solve_exact(pb.left, pb.right, *pb.left_material, *pb.right_material);
    const RiemannResult r = solve_riemann(RiemannSolverKind::exact, WaveSpeeds::paper, pb.left, pb.right,
                                          *pb.left_material, *pb.right_material);
    EXPECT_EQ(r.u_star, x.u_star);
    EXPECT_EQ(r.sigma_star, x.sigma_star);
    EXPECT_EQ(r.sigma_star_right, x.sigma_star);
  }
}

/// The outcome of one exact solve: the star (u*, sigma*), or the error message.
struct Outcome {
  bool solved = false;
  double u_star = 0.0, sigma_star = 0.0;
  std::string error;
};
Outcome outcome(const State& l, const State& r, const Material& ml, const Material& mr) {
  try {
    const auto x = exact::solve_exact(l, r, ml, mr);
    return {true, x.u_star, x.sigma_star, ""};
  } catch (const PhysicsError& e) {
    return {false, 0.0, 0.0, e.what()};
  }
}

TEST(ExactConsistency, HypoElasticSolidsGiveTheElasticSolution) {
  // The paper's 5.4 impact (Cu at 100 m/s onto Al) with hypo-elastic materials (no yield surface)
  // and with Y0 = 3e12 (which no state of the problem approaches): one elastic shock each way, the
  // same star state (the two models' curves coincide until |s| = 2 Y0 / 3 = 2e12 Pa). Agreement to
  // 1e-12 relative: the same arithmetic but for the yield densities (exp(33) and exp(-33) of rho
  // against none), which only bound the curves' pieces.
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const Material cu_he{"copper-elastic", cu.eos, make_hypo_elastic(4.5e10)};
  const Material al_he{"aluminium-elastic", al.eos, make_hypo_elastic(2.76e10)};
  const Material cu_y{"copper-3e12", cu.eos, ElasticPerfectlyPlastic{4.5e10, 3e12}};
  const Material al_y{"aluminium-3e12", al.eos, ElasticPerfectlyPlastic{2.76e10, 3e12}};
  const State l{8930.0, 100.0, 1e-12, 0.0}, r{2785.0, 0.0, 1e-12, 0.0};
  for (const bool tension : {false, true}) {
    const State lt{l.rho, tension ? -100.0 : 100.0, l.p, l.s};
    const exact::ExactSolution a = exact::solve_exact(lt, r, cu_he, al_he);
    const exact::ExactSolution b = exact::solve_exact(lt, r, cu_y, al_y);
    EXPECT_NEAR(a.u_star, b.u_star, 1e-12 * 100.0);
    EXPECT_NEAR(a.sigma_star, b.sigma_star, 1e-12 * std::abs(b.sigma_star));
    ASSERT_EQ(a.waves().size(), 3u);
    EXPECT_EQ(a.waves().front().kind, tension ? exact::WaveKind::elastic_rarefaction : exact::WaveKind::elastic_shock);
    EXPECT_EQ(a.waves().back().kind, tension ? exact::WaveKind::elastic_rarefaction : exact::WaveKind::elastic_shock);
  }
}

TEST(ExactConsistency, AVanishingJumpMovesAtTheSoundSpeed) {
  // Fuzzer finding 9: two identical stiffened-gas states. The root lands an ulp away from rho_K, and
  // the shock speed u + sign m / rho took m^2 = (sigma_K - sigma) / tau, a quotient of round-off
  // (m = 0): both "shocks" moved at the material speed, lambda_left = lambda_right = u. The acoustic
  // limit is the characteristic u -+ c (elastic c for a solid, whose weak wave is elastic). Checked
  // for identical states and for states 1e-12 apart in p (a jump below Tolerances::weak_jump), every
  // EOS; the wave speeds to 1e-7 of c (the weak-jump form's O(|tau| rho) error is far below that).
  const Material& cu = builtin_material("copper");
  const Material cu_fluid{"copper-eos", make_mie_gruneisen(8930, 3940, 2, 1.49), Hydrodynamic{}};
  const Material water{"stiffened-gas", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}};
  const Material gas{"ideal-gas", make_ideal_gas(1.4), Hydrodynamic{}};
  struct Case {
    State w;
    const Material* m;
  };
  const Case cases[] = {
      {{903.92156862745094, -1921.5686274509808, 125325.43355087795, 0.0}, &water},  // the fuzzer's input
      {{1.0, 0.0, 1.0, 0.0}, &gas},
      {{8930.0, 20.0, 1e9, 0.0}, &cu_fluid},
      {{8930.0, 20.0, 1e9, -3e7}, &cu},
  };
  for (const Case& c : cases) {
    const double c0 = std::sqrt(with_medium(*c.m, [&](const auto& md) { return elastic_sound_speed2(md, c.w); }));
    for (const double dp : {0.0, 1e-12}) {
      const State r{c.w.rho, c.w.u, c.w.p * (1.0 + dp), c.w.s};
      const RiemannResult x = exact_riemann_result(c.w, r, *c.m, *c.m);
      EXPECT_NEAR(x.lambda_left, c.w.u - c0, 1e-7 * c0) << c.m->name << " dp " << dp;
      EXPECT_NEAR(x.lambda_right, c.w.u + c0, 1e-7 * c0) << c.m->name << " dp " << dp;
      EXPECT_NEAR(x.u_star, c.w.u, 1e-9 * c0) << c.m->name;
    }
  }
}

TEST(ExactConsistency, ATensionTargetFindsItsPieceBeforeAndAfterTheYieldStateIsBuilt) {
  // SideCurve::at_sigma solves a tension target on the elastic fan piece [rho_t, rho_K] on trial,
  // before the tension yield state Y_t (the fan's end at rho_t) is built, and restarts on the plastic
  // piece when the target lies beyond sigma(Y_t). A curve that has built Y_t first decides the piece
  // up front. Both must return the same density on the same piece, for targets from a few Pa of
  // tension to far beyond Y_t, and within a few ulp of sigma(Y_t) on either side of it. They differ
  // only in the fan's panel layout (a panel's length follows the first density asked of it), so
  // the densities agree to the Newton stop (Tolerances::rho_step, 4 ulp of rho, on each curve) plus
  // the panels' round-off: 4e-15 relative, 18 ulp (measured: at most 1 ulp, 2.2e-16).
  std::mt19937_64 rng(20261225);
  int beyond = 0, within = 0, states = 0;
  double worst = 0.0;
  for (const char* name : {"copper", "aluminium", "tantalum", "steel-304", "tungsten", "lead", "beryllium", "nickel"}) {
    const Material& mat = builtin_material(name);
    for (int i = 0; i < 12; ++i) {
      const State k = test::random_state(rng, mat, test::Regime::elastic, 300.0);
      ++states;
      with_medium(mat, [&](const auto& md) {
        const exact::SideCurve probe(md, with_energy(md, k), exact::Side::left);
        const double sk = probe.ahead().sigma(), syt = probe.tension_yield_state().sigma();
        ASSERT_GT(syt, sk);
        const double ulp = std::nextafter(syt, 2.0 * std::abs(syt) + 1.0) - syt;
        const double gap = syt - sk;
        for (const double target : {sk + 1.0, sk + 1e-6 * gap, sk + 0.5 * gap, syt - 4.0 * ulp, syt - ulp, syt,
                                    syt + ulp, syt + 4.0 * ulp, syt + 0.5 * gap, syt + 2.0 * gap}) {
          SCOPED_TRACE(std::string(name) + " K = " + test::to_string(k) + " target - sigma(Y_t) = " +
                       std::to_string(target - syt) + " Pa");
          const exact::SideCurve trial(md, with_energy(md, k), exact::Side::left);
          const exact::SideCurve decided(md, with_energy(md, k), exact::Side::left);
          (void)decided.tension_yield_state();
          const auto a = trial.at_sigma(target);
          const auto b = decided.at_sigma(target);
          ASSERT_EQ(a.has_value(), b.has_value());
          if (!a) continue;
          worst = std::fmax(worst, std::abs(a->rho - b->rho) / b->rho);
          EXPECT_EQ(a->rho < trial.rho_tension_yield(), b->rho < decided.rho_tension_yield()) << "not the same piece";
          if (target > syt + 4.0 * ulp) {
            EXPECT_LT(a->rho, trial.rho_tension_yield()) << "a target beyond Y_t lies on the plastic fan";
            ++beyond;
          } else if (target < syt - 4.0 * ulp) {
            EXPECT_GT(a->rho, trial.rho_tension_yield()) << "a target short of Y_t lies on the elastic fan";
            ++within;
          }
        }
      });
    }
  }
  // every state's targets were solved: three short of Y_t and two beyond it
  EXPECT_EQ(within, 3 * states);
  EXPECT_EQ(beyond, 2 * states);
  EXPECT_LE(worst, 4e-15);
}

TEST(ExactConsistency, MirrorImagesEndAlikeAtTheTensionEnd) {
  // Fuzzer findings (verification/fuzz/findings, items 5, 7, 8): separating states deep in tension,
  // where the star stress lies at the tension end of a wave curve. A problem and its mirror image
  // (sides swapped, velocities negated) must end the same way: the same (u*, sigma*) up to the sign
  // of u* (to 1e-9 relative: the root's tolerance), or both a cavitation PhysicsError.
  //   item 5: Al | Ta and Ta | strengthless Cu (a root at the tension end, or beyond it);
  //   item 7: Cu | strengthless Cu at p = 11.8 GPa separating at 1588 m/s: beyond the fan's c^2 = 0
  //     end the inversion returned the end state, so u was constant there and G(sigma) had spurious
  //     roots (u* = 336.4 in one orientation, -322.5 in the other; both are cavitation);
  //   item 8: two stiffened gases separating at 2153 m/s: a "root" at p* = -p_inf (the vacuum
  //     limit, where sigma(u) is flat) with u_L* - u_R* = -183 m/s; the mirror: cavitation.
  const Material& al = builtin_material("aluminium");
  const Material& ta = builtin_material("tantalum");
  const Material& cu = builtin_material("copper");
  const Material cu_fluid{"copper-eos", make_mie_gruneisen(8930, 3940, 2, 1.49), Hydrodynamic{}};
  const Material water{"stiffened-gas", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}};
  struct Case {
    State l, r;
    const Material *ml, *mr;
  };
  const Case cases[] = {
      {{2696.4758038247974, -1990.4714246481565, 9398304933.3642883, -2e8},
       {16196.736840759608, 865.41072590634303, 34893231749.534607, -513333333.33333331}, &al, &ta},
      {{15877.032019845707, -1999.999999997824, -1428947571.7557056, -513333333.33333331},
       {8680.9217080780763, -284.77085420336812, -2e9, 0.0}, &ta, &cu_fluid},
      {{8649.1187862716288, -133.14931180079134, -1145741584.6624696, -48830469.705433503},
       {8499.9540702930171, 1454.5714486081442, 11815360291.416378, 0.0}, &cu, &cu_fluid},
      {{1091.0692401960785, -1878.278858718862, 69684671.15083234, 0.0},
       {1013.7254901960783, 274.50980392156862, 69684814.608663604, 0.0}, &water, &water},
  };
  for (const Case& c : cases) {
    const Outcome a = outcome(c.l, c.r, *c.ml, *c.mr);
    const State lm{c.r.rho, -c.r.u, c.r.p, c.r.s}, rm{c.l.rho, -c.l.u, c.l.p, c.l.s};
    const Outcome b = outcome(lm, rm, *c.mr, *c.ml);
    ASSERT_EQ(a.solved, b.solved) << "one orientation: " << (a.solved ? b.error : a.error);
    if (a.solved) {
      EXPECT_NEAR(a.u_star, -b.u_star, 1e-9 * (std::abs(c.l.u) + std::abs(c.r.u)));
      EXPECT_NEAR(a.sigma_star, b.sigma_star, 1e-9 * std::abs(a.sigma_star));
    } else {
      EXPECT_NE(a.error.find("cavitation"), std::string::npos) << a.error;
      EXPECT_NE(b.error.find("cavitation"), std::string::npos) << b.error;
    }
  }
}

}  // namespace
}  // namespace ep1d
