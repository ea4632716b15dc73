// MHLLCEP-specific properties (riemann/mhllcep.hpp): the yield state behind an elastic precursor
// satisfies the Rankine-Hugoniot relations (3.45)-(3.47) with the EOS, and its density is the
// elastic-path yield density (3.49). Sigma continuity at the contact (3.18) and the jump relations
// across the inner waves are checks of the check library (riemann_family_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "ep1d/riemann/solvers.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

RiemannResult mhllcep(const State& l, const State& r, const Material& ml, const Material& mr,
                      WaveSpeeds ws = WaveSpeeds::paper) {
  return solve_riemann(RiemannSolverKind::mhllcep, ws, l, r, ml, mr);
}

TEST(Mhllcep, YieldStateSatisfiesRankineHugoniot) {
  // (3.45)-(3.47) across the precursor speed lambda~ (3.50), residuals relative to the flux scales.
  // The precursor is weak (rho~/rho - 1 ~ Y0/(2 mu) ~ 1e-3): jumps are differences of nearly equal
  // fluxes, so residuals are ~1e3 ulps of the flux scale; bound 1e-12 (4500 ulps), measured max
  // ~2e-14.
  std::size_t checked = 0;
  for (const auto& pb : test::random_problems(2002, 600, 400.0)) {
    const RiemannResult r = mhllcep(pb.left, pb.right, *pb.left_material, *pb.right_material);
    for (int k = 0; k < 2; ++k) {
      const bool plastic = k == 0 ? r.plastic_left : r.plastic_right;
      if (!plastic) continue;
      ++checked;
      const State& w = k == 0 ? pb.left : pb.right;
      const Material& m = k == 0 ? *pb.left_material : *pb.right_material;
      const ThermoState& y = k == 0 ? r.yield_left : r.yield_right;
      const double lam = k == 0 ? r.lambda_precursor_left : r.lambda_precursor_right;
      const double e = internal_energy(m.eos, w.rho, w.p);
      const double E = e + 0.5 * w.u * w.u, Ey = y.e + 0.5 * y.u * y.u;
      const double j = w.rho * (w.u - lam);
      // (3.45) mass
      EXPECT_NEAR(y.rho * (y.u - lam), j, 1e-12 * std::abs(j)) << pb.describe();
      // (3.46) momentum
      const double mom_scale = std::abs(j * w.u) + std::abs(w.sigma()) + std::abs(y.sigma());
      EXPECT_NEAR(y.rho * y.u * (y.u - lam), w.rho * w.u * (w.u - lam) + y.sigma() - w.sigma(), 1e-12 * mom_scale)
          << pb.describe();
      // (3.47) energy
      const double en_scale = std::abs(j) * (std::abs(E) + std::abs(Ey)) + std::abs(y.sigma() * y.u) + std::abs(w.sigma() * w.u);
      EXPECT_NEAR(y.rho * Ey * (y.u - lam), w.rho * E * (w.u - lam) + y.sigma() * y.u - w.sigma() * w.u, 1e-12 * en_scale)
          << pb.describe();
      // EOS consistency of the yield state
      EXPECT_NEAR(pressure(m.eos, y.rho, y.e), y.p, 16 * test::kEps * 1e10);
      // (3.48)-(3.49): on the yield surface, at rho exp(3 (s - s~) / (4 mu)).
      EXPECT_DOUBLE_EQ(std::abs(y.s), 2.0 * m.yield_strength() / 3.0);
      EXPECT_NEAR(y.rho, w.rho * std::exp(0.75 * (w.s - y.s) / m.shear_modulus()), 4 * test::kEps * y.rho);
    }
  }
  EXPECT_GT(checked, 100u);
}

TEST(Mhllcep, CopperFromRestYieldsAtTheElasticLimitDensity) {
  // MODEL.md section 6: copper from rest yields at 8930 exp(Y0 / (2 mu)) = 8938.934466...
  const Material& cu = builtin_material("copper");
  const State l{8930.0, 20.0, 1e5, 0.0}, r{8930.0, -20.0, 1e5, 0.0};
  const RiemannResult res = mhllcep(l, r, cu, cu);
  ASSERT_TRUE(res.plastic_left);
  ASSERT_TRUE(res.plastic_right);
  EXPECT_NEAR(res.yield_left.rho, 8930.0 * std::exp(9e7 / (2 * 4.5e10)), 4 * test::kEps * 8939.0);
  EXPECT_NEAR(res.yield_left.rho, 8938.934466, 5e-7);  // the printed digits
  EXPECT_DOUBLE_EQ(res.yield_left.s, -6e7);
  // Compression slows a left-moving... the left material (moving right) is decelerated by its
  // precursor: MODEL.md section 2 item 1 (the summary's sign, not (3.60)'s).
  EXPECT_LT(res.yield_left.u, l.u);
  EXPECT_GT(res.yield_right.u, r.u);
}

TEST(Mhllcep, TensionBranchYieldsInTension) {
  // Separating copper plates: the precursor takes s to +2 Y0 / 3 (3.48, rho* < rho); the release
  // wave pulls the material behind it back toward the contact (u_l < u~_l < u*).
  const Material& cu = builtin_material("copper");
  const State l{8930.0, -50.0, 1e5, 0.0}, r{8930.0, 50.0, 1e5, 0.0};
  const RiemannResult res = mhllcep(l, r, cu, cu);
  ASSERT_TRUE(res.plastic_left);
  EXPECT_DOUBLE_EQ(res.yield_left.s, 6e7);
  EXPECT_LT(res.yield_left.rho, l.rho);
  EXPECT_GT(res.yield_left.u, l.u);
  EXPECT_LT(res.yield_left.u, res.u_star);
  EXPECT_LT(res.left_star.rho, l.rho);
}

}  // namespace
}  // namespace ep1d
