// The exact solver on Riemann problems whose two states agree up to round-off: every such problem
// has a solution (no PhysicsError), and u*, sigma* are the common state up to the round-off scale of
// the states; genuinely separating states still report cavitation. A scheme's cells differ by
// round-off wherever the flow is undisturbed, so every node of a run meets these problems (the
// scheme-level runs are in exact_scenes_test.cpp).
//
// Round-off scales (eps = 2.22e-16). sigma(rho) is resolved only to one ulp of rho, i.e.
// eps rho c^2 (d sigma / d rho = -c^2, and sigma at a fixed density carries that absolute round-off:
// ~3e-5 Pa in copper even at sigma = 0), and |sigma| itself rounds at eps |sigma| (and s at eps |s|);
// u rounds at eps |u|, which moves sigma by Z eps |u| (Z = rho c). In u, one ulp of rho is eps c.
// So the scales of the common state are
//   u:     eps (c + |u|),
//   sigma: eps (rho c^2 + |sigma| + |s| + Z |u|),
// with c, Z, rho c^2 the larger of the two sides (elastic c). The jumps drawn below are at most 4
// ulps of one quantity, so the acoustic solution lies within ~4 of these scales of either state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "ep1d/core/error.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/riemann/riemann.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

using test::kEps;

double ulps(double x, int n) {
  for (int k = 0; k < std::abs(n); ++k) x = std::nextafter(x, n > 0 ? HUGE_VAL : -HUGE_VAL);
  return x;
}

double sound_speed(const Material& m, const State& w) {
  return std::sqrt(with_medium(m, [&](const auto& md) { return elastic_sound_speed2(md, w); }));
}

/// The yield deviator 2 Y0 / 3 (0 for a fluid; a hypo-elastic solid is not drawn here).
double s_yield(const Material& m) { return m.can_yield() ? 2.0 * m.yield_strength() / 3.0 : 0.0; }

double reference_density(const Material& m) {
  if (const auto* mg = std::get_if<MieGruneisen>(&m.eos)) return mg->rho0;
  if (std::holds_alternative<StiffenedGas>(m.eos)) return 1000.0;
  return 1.0;
}

struct Level {
  double p;
  double s_frac;  ///< s_xx as a fraction of the smaller side's 2 Y0 / 3
};

/// Stress levels: near zero (the free-surface and impact scenes' p = 1e-6, 1e-12 Pa), moderate
/// tension and compression, pre-stressed on (|s_frac| = 1) and inside the yield surface.
std::vector<Level> solid_levels() {
  return {{0.0, 0.0},  {1e-6, 0.0}, {-1e-6, 0.0}, {1e-12, 0.0}, {0.0, 1.0},  {0.0, -1.0},
          {-1e8, 1.0}, {1e9, 0.0},  {1e9, -1.0},  {1e8, 0.5},   {-1e8, 0.3}, {2e8, 1.0}};
}
std::vector<Level> gas_levels(const Material& m) {
  if (std::holds_alternative<StiffenedGas>(m.eos)) return {{0.0, 0.0}, {1e-6, 0.0}, {-1e8, 0.0}, {1e5, 0.0}, {1e9, 0.0}};
  return {{1e-12, 0.0}, {1e-6, 0.0}, {1e5, 0.0}, {1e9, 0.0}};
}

/// Perturbations of the right state, d ulps (d = +-1 .. +-4).
enum class Offset {
  density_same_energy,  ///< rho_R = rho_L + d ulps at the same specific energy (as a scheme's cells)
  density_same_pressure,
  pressure_and_deviator,  ///< p + d ulps, s - d ulps
  velocity,
  none,  ///< identical states (mixed materials: equal sigma and u exactly)
};
constexpr Offset kOffsets[] = {Offset::density_same_energy, Offset::density_same_pressure, Offset::pressure_and_deviator,
                               Offset::velocity};

struct Outcome {
  bool solved = false;
  std::string error;
  double u_err = 0.0, sigma_err = 0.0;  ///< in units of the round-off scales above
};

Outcome solve_and_measure(const State& l, const State& r, const Material& ml, const Material& mr) {
  Outcome o;
  try {
    const exact::ExactSolution x = exact::solve_exact(l, r, ml, mr);
    o.solved = true;
    const double cl = sound_speed(ml, l), cr = sound_speed(mr, r);
    const double c = std::fmax(cl, cr), z = std::fmax(l.rho * cl, r.rho * cr);
    const double k = std::fmax(l.rho * cl * cl, r.rho * cr * cr);
    const double u = std::fmax(std::abs(l.u), std::abs(r.u));
    const double u_scale = kEps * (c + u);
    const double s_scale = kEps * (k + std::fmax(std::abs(l.sigma()), std::abs(r.sigma())) +
                                   std::fmax(std::abs(l.s), std::abs(r.s)) + z * u);
    o.u_err = std::abs(x.u_star - l.u) / u_scale;
    o.sigma_err = std::abs(x.sigma_star - l.sigma()) / s_scale;
  } catch (const PhysicsError& e) {
    o.error = e.what();
  }
  return o;
}

std::string describe(const State& l, const State& r, const Material& ml, const Material& mr) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%s | %s: left rho=%.17g u=%.17g p=%.17g s=%.17g; right rho=%.17g u=%.17g p=%.17g s=%.17g",
                ml.name.c_str(), mr.name.c_str(), l.rho, l.u, l.p, l.s, r.rho, r.u, r.p, r.s);
  return buf;
}

TEST(ExactRoundoff, StatesWithinRoundOffGiveTheCommonState) {
  // Seeded sweep: 4 metals, strengthless copper, an ideal gas and a water-like stiffened gas.
  // Same material: every stress level x u in {0, 60, U(-1500, 1500)} x the four offsets x d = +-1..4,
  // at a density drawn within +-2 % of the reference. Mixed materials (every ordered pair of
  // distinct ones): equal sigma and u (same p and s; s = 0 if either side is a fluid), exactly and
  // with the pressure, deviator or velocity offsets. Bound: 16 of the round-off scales (file
  // comment); measured 2.98 in u and 2.14 in sigma (26037 problems).
  const Material cu_fluid{"copper-fluid", make_mie_gruneisen(8930, 3940, 2, 1.49), Hydrodynamic{}};
  const Material gas{"ideal-gas", make_ideal_gas(1.4), Hydrodynamic{}};
  const Material water{"stiffened-gas", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}};
  const std::vector<const Material*> mats = {&builtin_material("copper"), &builtin_material("aluminium"),
                                             &builtin_material("tantalum"), &builtin_material("steel-304"),
                                             &cu_fluid, &gas, &water};
  const auto is_gas = [](const Material& m) { return !std::holds_alternative<MieGruneisen>(m.eos); };
  std::mt19937_64 rng(20260217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double kBound = 16.0;
  int n = 0, failed = 0;
  double worst_u = 0.0, worst_sigma = 0.0;
  const auto check = [&](const State& l, const State& r, const Material& ml, const Material& mr) {
    ++n;
    const Outcome o = solve_and_measure(l, r, ml, mr);
    if (!o.solved) {
      if (++failed <= 10) ADD_FAILURE() << describe(l, r, ml, mr) << ": " << o.error;
      return;
    }
    worst_u = std::fmax(worst_u, o.u_err);
    worst_sigma = std::fmax(worst_sigma, o.sigma_err);
    if (o.u_err > kBound || o.sigma_err > kBound) {
      if (++failed <= 10)
        ADD_FAILURE() << describe(l, r, ml, mr) << ": u* off by " << o.u_err << ", sigma* by " << o.sigma_err
                      << " round-off scales";
    }
  };
  for (const Material* ml : mats) {
    const double sy = s_yield(*ml);
    for (const Level& lv : is_gas(*ml) ? gas_levels(*ml) : solid_levels()) {
      for (const double u : {0.0, 60.0, 1500.0 * unit(rng)}) {
        for (const Offset off : kOffsets) {
          for (int d = -4; d <= 4; ++d) {
            if (d == 0) continue;
            const State l{reference_density(*ml) * (1.0 + 0.02 * unit(rng)), u, lv.p, lv.s_frac * sy};
            State r = l;
            switch (off) {
              case Offset::density_same_energy:
                r.rho = ulps(l.rho, d);
                r.p = pressure(ml->eos, r.rho, internal_energy(ml->eos, l.rho, l.p));
                break;
              case Offset::density_same_pressure: r.rho = ulps(l.rho, d); break;
              case Offset::pressure_and_deviator:
                r.p = ulps(l.p, d);
                r.s = ulps(l.s, -d);
                if (std::abs(r.s) > sy) r.s = l.s;  // stay on the yield surface
                break;
              case Offset::velocity: r.u = ulps(l.u, d); break;
              case Offset::none: break;
            }
            check(l, r, *ml, *ml);
          }
        }
      }
    }
  }
  for (const Material* ml : mats) {
    for (const Material* mr : mats) {
      if (ml == mr) continue;
      const bool fluid = !ml->has_strength() || !mr->has_strength();
      const double sy = std::fmin(s_yield(*ml), s_yield(*mr));
      const std::vector<Level> levels = is_gas(*ml) ? gas_levels(*ml) : is_gas(*mr) ? gas_levels(*mr) : solid_levels();
      for (const Level& lv : levels) {
        // a gas needs p > 0 (an ideal gas) or p + p_inf > 0: use the level only where both sides admit it
        if ((std::holds_alternative<IdealGas>(ml->eos) || std::holds_alternative<IdealGas>(mr->eos)) && !(lv.p > 0.0)) continue;
        if ((is_gas(*ml) || is_gas(*mr)) && lv.p < 0.0) continue;
        for (const double u : {0.0, 60.0, 1500.0 * unit(rng)}) {
          const double s = fluid ? 0.0 : lv.s_frac * sy;
          const State l{reference_density(*ml) * (1.0 + 0.02 * unit(rng)), u, lv.p, s};
          const State r0{reference_density(*mr) * (1.0 + 0.02 * unit(rng)), u, lv.p, s};
          check(l, r0, *ml, *mr);
          for (int d = -4; d <= 4; ++d) {
            if (d == 0) continue;
            State r = r0;
            r.p = ulps(r0.p, d);
            check(l, r, *ml, *mr);
            r = r0;
            r.u = ulps(r0.u, d);
            check(l, r, *ml, *mr);
            if (!fluid && std::abs(ulps(s, d)) <= sy) {
              r = r0;
              r.s = ulps(s, d);
              check(l, r, *ml, *mr);
            }
          }
        }
      }
    }
  }
  std::printf("round-off sweep: %d problems, %d failed; worst u* %.2f, sigma* %.2f round-off scales\n", n, failed,
              worst_u, worst_sigma);
  EXPECT_EQ(failed, 0);
  EXPECT_GT(n, 5000);
}

TEST(ExactRoundoff, TheScenesNodeProblemsAtZeroStress) {
  // The nodes of impact-plastic / impact-elastic before any wave arrives: copper at u = 60 m/s (and
  // at rest), p = 1e-6, 1e-12 or 0 Pa, s = 0, the right density 1..4 ulps from 8930 either way at the
  // left's specific energy. Every one has the trivial solution: u* = u to 16 eps (c + |u|), sigma* to
  // 16 eps rho c^2 (the file comment's scales).
  const Material& cu = builtin_material("copper");
  const double c = sound_speed(cu, {8930.0, 0.0, 0.0, 0.0});
  for (const double u : {60.0, 0.0}) {
    for (const double p : {1e-6, 1e-12, 0.0}) {
      for (int d = -4; d <= 4; ++d) {
        if (d == 0) continue;
        const State l{8930.0, u, p, 0.0};
        const double rho_r = ulps(8930.0, d);
        const State r{rho_r, u, pressure(cu.eos, rho_r, internal_energy(cu.eos, l.rho, p)), 0.0};
        SCOPED_TRACE(describe(l, r, cu, cu));
        const exact::ExactSolution x = exact::solve_exact(l, r, cu, cu);
        EXPECT_NEAR(x.u_star, u, 16.0 * kEps * (c + u));
        EXPECT_NEAR(x.sigma_star, -p, 16.0 * kEps * 8930.0 * c * c);
      }
    }
  }
}

TEST(ExactRoundoff, SeparatingStatesStillCavitate) {
  // Copper from p = 0 pulled apart at +-1000 m/s: the release fans reach c^2 = 0 before the
  // velocities meet (from p = 0 the curves meet up to +-858.7 m/s, at sigma* = 19.4 GPa; +-500 m/s
  // has sigma* = 14.2 GPa). The round-off allowance of the contact check must not hide it: the same
  // with the right density a few ulps off, and at p = 1e-12 Pa; and a root just inside the limit
  // (+-800 m/s) is still found.
  const Material& cu = builtin_material("copper");
  for (const double p : {0.0, 1e-12}) {
    for (int d = 0; d <= 3; ++d) {
      const State l{8930.0, -1000.0, p, 0.0}, r{ulps(8930.0, d), 1000.0, p, 0.0};
      SCOPED_TRACE(describe(l, r, cu, cu));
      try {
        (void)exact::solve_exact(l, r, cu, cu);
        ADD_FAILURE() << "expected a cavitation PhysicsError";
      } catch (const PhysicsError& e) {
        EXPECT_NE(std::string(e.what()).find("cavitation"), std::string::npos) << e.what();
      }
    }
  }
  const exact::ExactSolution x = exact::solve_exact({8930.0, -800.0, 0.0, 0.0}, {8930.0, 800.0, 0.0, 0.0}, cu, cu);
  EXPECT_NEAR(x.u_star, 0.0, 1e-9 * 800.0);
  EXPECT_GT(x.sigma_star, 1.4e10);
}

}  // namespace
}  // namespace ep1d
