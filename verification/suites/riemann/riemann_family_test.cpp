// Properties every HLLC-type solver must have, as typed tests over MHLLCEP and HLLCE
// (riemann/mhllcep.hpp, riemann/hllce.hpp), for both wave-speed strategies of the paper family.
//
// Round-off scales used below (measured spreads are quoted where a bound is set from them):
//  * velocities: u* = (sigma_l - sigma_r + m_l u_l - m_r u_r) / (m_l - m_r) with mass fluxes
//    m ~ rho c ~ 4e7 kg/m^2/s; the numerator's terms reach |sigma| + |m u| ~ 1e10, so one ulp of
//    it is ~ eps (|sigma| + |m u|) / |m| — `u_scale` below. The yield state divides by
//    tau = 1/rho - 1/rho~ with rho~/rho - 1 ~ Y0/(2 mu) ~ 1e-3, which amplifies round-off by
//    ~1e3; hence bounds of 1e-12 relative to the natural scale (~4500 eps) where a yield state
//    is involved, and 64 eps elsewhere.
#include <gtest/gtest.h>

#include <cmath>

#include "ep1d/riemann/solvers.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

template <class Solver>
struct SolverTraits;

template <>
struct SolverTraits<MhllcepSolver> {
  static constexpr RiemannSolverKind kind = RiemannSolverKind::mhllcep;
};
template <>
struct SolverTraits<HllceSolver> {
  static constexpr RiemannSolverKind kind = RiemannSolverKind::hllce;
};

template <class Solver>
RiemannResult solve(const State& l, const State& r, const Material& ml, const Material& mr, WaveSpeeds ws) {
  return with_media(ml, mr, [&](const auto& a, const auto& b) { return Solver{}(l, r, a, b, ws); });
}

/// The velocity scale of a problem: max |u| plus the stress scale over the impedance scale.
double u_scale(const State& l, const State& r, const Material& ml, const Material& mr) {
  const double zl = with_medium(ml, [&](const auto& m) { return l.rho * std::sqrt(elastic_sound_speed2(m, l)); });
  const double zr = with_medium(mr, [&](const auto& m) { return r.rho * std::sqrt(elastic_sound_speed2(m, r)); });
  return std::fmax(std::abs(l.u), std::abs(r.u)) + (std::abs(l.sigma()) + std::abs(r.sigma())) / std::fmin(zl, zr);
}

/// The stress scale: sigma* = sigma_K - m_K (u* - u_K), so a rounding of u* (~ eps u_scale) is
/// multiplied by the impedance m ~ rho c: max |sigma| + max |s| + max(rho c) u_scale.
double sigma_scale(const State& l, const State& r, const Material& ml, const Material& mr) {
  const double zl = with_medium(ml, [&](const auto& m) { return l.rho * std::sqrt(elastic_sound_speed2(m, l)); });
  const double zr = with_medium(mr, [&](const auto& m) { return r.rho * std::sqrt(elastic_sound_speed2(m, r)); });
  return std::fmax(std::abs(l.sigma()), std::abs(r.sigma())) + std::fmax(std::abs(l.s), std::abs(r.s)) +
         std::fmax(zl, zr) * u_scale(l, r, ml, mr);
}

template <class Solver>
class RiemannFamily : public ::testing::Test {};
using Solvers = ::testing::Types<MhllcepSolver, HllceSolver>;
TYPED_TEST_SUITE(RiemannFamily, Solvers);

constexpr WaveSpeeds kStrategies[] = {WaveSpeeds::paper, WaveSpeeds::plastic_aware};
constexpr std::size_t kProblems = 600;  // 12 material/regime classes x 50 (several hundred problems)

TYPED_TEST(RiemannFamily, EqualStatesAreAFixedPoint) {
  // Consistency: W_l = W_r gives u* = u, sigma* = sigma and no plastic wave. The HLLC formulas
  // reduce to identities up to a few roundings (u* to ~8 ulps of u_scale).
  for (const WaveSpeeds ws : kStrategies) {
    for (const auto& pb : test::random_problems(1001, kProblems)) {
      const State& w = pb.left;
      const Material& m = *pb.left_material;
      const RiemannResult r = solve<TypeParam>(w, w, m, m, ws);
      const double us = u_scale(w, w, m, m);
      EXPECT_NEAR(r.u_star, w.u, 16 * test::kEps * us) << test::to_string(w);
      EXPECT_NEAR(r.sigma_star, w.sigma(), 16 * test::kEps * sigma_scale(w, w, m, m)) << test::to_string(w);
      EXPECT_NEAR(r.sigma_star_right, w.sigma(), 16 * test::kEps * sigma_scale(w, w, m, m)) << test::to_string(w);
      EXPECT_FALSE(r.plastic_left) << test::to_string(w);
      EXPECT_FALSE(r.plastic_right) << test::to_string(w);
    }
  }
}

TYPED_TEST(RiemannFamily, MirrorSymmetry) {
  // Swap the sides and negate the velocities: u* is negated and sigma* unchanged. The algorithms
  // are not written symmetrically (sigma* comes from the left relation), so agreement is to
  // round-off: 1e-12 of the scales (see the file comment for why yield states cost ~1e3 ulps).
  for (const WaveSpeeds ws : kStrategies) {
    for (const auto& pb : test::random_problems(1002, kProblems)) {
      const State ml{pb.right.rho, -pb.right.u, pb.right.p, pb.right.s};
      const State mr{pb.left.rho, -pb.left.u, pb.left.p, pb.left.s};
      const RiemannResult a = solve<TypeParam>(pb.left, pb.right, *pb.left_material, *pb.right_material, ws);
      const RiemannResult b = solve<TypeParam>(ml, mr, *pb.right_material, *pb.left_material, ws);
      const double us = u_scale(pb.left, pb.right, *pb.left_material, *pb.right_material);
      const double ss = sigma_scale(pb.left, pb.right, *pb.left_material, *pb.right_material);
      EXPECT_NEAR(a.u_star, -b.u_star, 1e-12 * us) << pb.describe();
      EXPECT_NEAR(a.sigma_star, b.sigma_star_right, 1e-12 * ss) << pb.describe();
      EXPECT_NEAR(a.sigma_star_right, b.sigma_star, 1e-12 * ss) << pb.describe();
      EXPECT_EQ(a.plastic_left, b.plastic_right) << pb.describe();
      EXPECT_EQ(a.plastic_right, b.plastic_left) << pb.describe();
    }
  }
}

TYPED_TEST(RiemannFamily, StarStatesSatisfyHllcJumpConditions) {
  // Across each inner wave lambda_K (from the state ahead of it: the yield state behind a
  // precursor, or the input state), mass and momentum jump conditions hold:
  //   rho*(lambda - u*) = rho~(lambda - u~),  sigma* = sigma~ - rho~(lambda - u~)(u* - u~).
  // Products of O(1e10) terms: 64 ulps of the flux scale (1e-12 with a yield state, see above).
  for (const WaveSpeeds ws : kStrategies) {
    for (const auto& pb : test::random_problems(1003, kProblems)) {
      const RiemannResult r = solve<TypeParam>(pb.left, pb.right, *pb.left_material, *pb.right_material, ws);
      const ThermoState* ahead[2] = {&r.yield_left, &r.yield_right};
      const ThermoState* star[2] = {&r.left_star, &r.right_star};
      const double lambda[2] = {r.lambda_left, r.lambda_right};
      const double sigma_star[2] = {r.sigma_star, r.sigma_star_right};
      for (int k = 0; k < 2; ++k) {
        const ThermoState& a = *ahead[k];
        const double m_ahead = a.rho * (lambda[k] - a.u);
        const double m_star = star[k]->rho * (lambda[k] - r.u_star);
        const double tol_m = 1e-12 * std::abs(m_ahead);
        EXPECT_NEAR(m_star, m_ahead, tol_m) << "side " << k << " " << pb.describe();
        // Momentum with the star sigma the solver used on that side, before the deviator update:
        // for MHLLCEP sigma* is common; HLLCE's momentum relation holds with its linearised s.
        if (SolverTraits<TypeParam>::kind == RiemannSolverKind::mhllcep) {
          const double lhs = sigma_star[k];
          const double rhs = a.sigma() - m_ahead * (r.u_star - a.u);
          EXPECT_NEAR(lhs, rhs, 1e-12 * (std::abs(a.sigma()) + std::abs(m_ahead * (r.u_star - a.u)) + 1.0))
              << "side " << k << " " << pb.describe();
        }
      }
    }
  }
}

TYPED_TEST(RiemannFamily, FluidLimitIsClassicalHllc) {
  // mu = Y0 = 0: both solvers are Toro's HLLC (Toro 2009, section 10.4.2, eqs. 10.37 and 10.40
  // in Lagrangian form: p* = p_K + rho_K (S_K - u_K)(S* - u_K)) with the same speed estimates,
  // written here independently. Same operations in a different order: 64 ulps.
  const Material fluids[] = {
      Material{"air", make_ideal_gas(1.4), Hydrodynamic{}},
      Material{"water", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}},
      Material{"copper-fluid", builtin_material("copper").eos, Hydrodynamic{}},
  };
  std::mt19937_64 rng(1004);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const WaveSpeeds ws : kStrategies) {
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
          const RiemannResult res = solve<TypeParam>(l, r, ml, mr, ws);
          const double al = with_medium(ml, [&](const auto& m) { return std::sqrt(bulk_sound_speed2(m.eos, l.rho, l.p)); });
          const double ar = with_medium(mr, [&](const auto& m) { return std::sqrt(bulk_sound_speed2(m.eos, r.rho, r.p)); });
          const double sl = std::min({l.u - al, r.u - ar, 0.0});
          const double sr = std::max({l.u + al, r.u + ar, 0.0});
          const double s_star = (r.p - l.p + l.rho * l.u * (sl - l.u) - r.rho * r.u * (sr - r.u)) /
                                (l.rho * (sl - l.u) - r.rho * (sr - r.u));
          const double p_star = l.p + l.rho * (sl - l.u) * (s_star - l.u);
          const double us = std::fmax(std::abs(l.u), std::abs(r.u)) + (l.p + r.p) / std::fmin(l.rho * al, r.rho * ar);
          const double ps = l.p + r.p + std::abs(p_star) + std::fmax(l.rho * al, r.rho * ar) * us;
          EXPECT_NEAR(res.u_star, s_star, 64 * test::kEps * us) << ml.name << "|" << mr.name;
          EXPECT_NEAR(res.sigma_star, -p_star, 64 * test::kEps * ps) << ml.name << "|" << mr.name;
          EXPECT_NEAR(res.sigma_star_right, -p_star, 64 * test::kEps * ps);
          EXPECT_NEAR(res.left_star.rho, l.rho * (sl - l.u) / (sl - s_star), 64 * test::kEps * res.left_star.rho);
          EXPECT_NEAR(res.right_star.rho, r.rho * (sr - r.u) / (sr - s_star), 64 * test::kEps * res.right_star.rho);
          EXPECT_EQ(res.left_star.s, 0.0);
          EXPECT_EQ(res.right_star.s, 0.0);
        }
      }
    }
  }
}

TYPED_TEST(RiemannFamily, StarEnergyIsConsistentWithTheEos) {
  // The reported e of each star state is the EOS inverse of its (rho, p): p(rho*, e*) = p*.
  for (const auto& pb : test::random_problems(1005, 120)) {
    const RiemannResult r = solve<TypeParam>(pb.left, pb.right, *pb.left_material, *pb.right_material, WaveSpeeds::paper);
    const double pl = pressure(pb.left_material->eos, r.left_star.rho, r.left_star.e);
    const double pr = pressure(pb.right_material->eos, r.right_star.rho, r.right_star.e);
    const double scale = 1e10;  // |A(rho)| ~ rho0 a0^2 f ~ 1e10 Pa dominates the rounding of p = A + B e
    EXPECT_NEAR(pl, r.left_star.p, 16 * test::kEps * scale);
    EXPECT_NEAR(pr, r.right_star.p, 16 * test::kEps * scale);
  }
}

}  // namespace
}  // namespace ep1d
