// What the two baselines share, one typed test over both: HLL (riemann/hll.hpp, MODEL.md 3.5) and
// Rusanov (riemann/rusanov.hpp, MODEL.md 3.6), which is HLL with the symmetric pair (R1), so every
// property of B3-B7 that does not depend on which speeds they are holds for either. Each solver's
// own properties: hll_test.cpp, rusanov_test.cpp. Round-off scales: baseline_support.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "baseline_support.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

/// Each solver's problems: seeds 2101, 2102, ... for HLL and 2201, ... for Rusanov, one per test.
template <class Solver>
constexpr std::uint64_t kSeeds = 0;
template <>
constexpr std::uint64_t kSeeds<HllSolver> = 2100;
template <>
constexpr std::uint64_t kSeeds<RusanovSolver> = 2200;

template <class Solver>
class Baseline : public ::testing::Test {};
using BaselineSolvers = ::testing::Types<HllSolver, RusanovSolver>;
TYPED_TEST_SUITE(Baseline, BaselineSolvers);

TYPED_TEST(Baseline, EqualStatesAreAFixedPoint) {
  // W_l = W_r: u* = u, sigma* = sigma, the star state is W (rho, e and s) and no side is plastic.
  // u*, sigma*: a few roundings of their scales (16 ulps). rho* = 1 / tau*, tau* a sum of two
  // terms ~ tau: 16 ulps of rho. e* = E* - u*^2/2: 16 ulps of |e| + u^2. s*: each side's elastic
  // path over ln(rho*/rho) ~ 1e-16 times (4/3) mu, so 16 ulps of |s| + mu. The same for the
  // symmetric pair: B3-B7 do not depend on which two speeds they are given.
  for (const WaveSpeeds ws : test::kStrategies) {
    for (const auto& pb : test::random_problems(kSeeds<TypeParam> + 1, test::kProblems)) {
      const State& w = pb.left;
      const Material& m = *pb.left_material;
      const RiemannResult r = test::solve_with<TypeParam>(w, w, m, m, ws);
      const double e = internal_energy(m.eos, w.rho, w.p);
      EXPECT_NEAR(r.u_star, w.u, 16 * test::kEps * test::u_scale(w, w, m, m)) << test::to_string(w);
      EXPECT_NEAR(r.sigma_star, w.sigma(), 16 * test::kEps * test::sigma_scale(w, w, m, m)) << test::to_string(w);
      EXPECT_NEAR(r.left_star.rho, w.rho, 16 * test::kEps * w.rho) << test::to_string(w);
      EXPECT_NEAR(r.left_star.e, e, 16 * test::kEps * (std::abs(e) + w.u * w.u)) << test::to_string(w);
      EXPECT_NEAR(r.left_star.s, w.s, 16 * test::kEps * (std::abs(w.s) + m.shear_modulus())) << test::to_string(w);
      EXPECT_FALSE(r.plastic_left) << test::to_string(w);
      EXPECT_FALSE(r.plastic_right) << test::to_string(w);
    }
  }
}

TYPED_TEST(Baseline, MirrorSymmetryIsExact) {
  // Swap the sides and negate the velocities: with a_l <-> -a_r every term of B3-B7 maps to itself
  // or its negative, and IEEE rounding is symmetric under negation, so the mirror image is exact to
  // the bit (the Davis bounds negate exactly too, and Rusanov's u_bar and S map to -u_bar and S):
  // u* negated, everything else swapped.
  for (const WaveSpeeds ws : test::kStrategies) {
    for (const auto& pb : test::random_problems(kSeeds<TypeParam> + 2, test::kProblems)) {
      const State ml{pb.right.rho, -pb.right.u, pb.right.p, pb.right.s};
      const State mr{pb.left.rho, -pb.left.u, pb.left.p, pb.left.s};
      const RiemannResult a = test::solve_with<TypeParam>(pb.left, pb.right, *pb.left_material, *pb.right_material, ws);
      const RiemannResult b = test::solve_with<TypeParam>(ml, mr, *pb.right_material, *pb.left_material, ws);
      EXPECT_EQ(a.u_star, -b.u_star) << pb.describe();
      EXPECT_EQ(a.sigma_star, b.sigma_star) << pb.describe();
      EXPECT_EQ(a.left_star.rho, b.right_star.rho) << pb.describe();
      EXPECT_EQ(a.left_star.e, b.right_star.e) << pb.describe();
      EXPECT_EQ(a.left_star.s, b.right_star.s) << pb.describe();
      EXPECT_EQ(a.right_star.s, b.left_star.s) << pb.describe();
      EXPECT_EQ(a.lambda_left, -b.lambda_right) << pb.describe();
      EXPECT_EQ(a.plastic_left, b.plastic_right) << pb.describe();
      EXPECT_EQ(a.plastic_right, b.plastic_left) << pb.describe();
    }
  }
}

TYPED_TEST(Baseline, VelocityAndStressAreContinuousAndSatisfyBothMomentumRelations) {
  // One state, so u* and sigma* are single-valued by construction (bitwise). B5 is also each side's
  // momentum relation sigma* = sigma_K - a_K (u* - u_K), a_K = rho_K (lambda_K - u_K): three
  // algebraically equal forms, 64 ulps of the stress scale apart.
  for (const WaveSpeeds ws : test::kStrategies) {
    for (const auto& pb : test::random_problems(kSeeds<TypeParam> + 3, test::kProblems)) {
      const State &l = pb.left, &r = pb.right;
      const RiemannResult h = test::solve_with<TypeParam>(l, r, *pb.left_material, *pb.right_material, ws);
      EXPECT_EQ(h.sigma_star, h.sigma_star_right);
      EXPECT_EQ(h.left_star.u, h.u_star);
      EXPECT_EQ(h.right_star.u, h.u_star);
      EXPECT_EQ(h.left_star.rho, h.right_star.rho);
      EXPECT_EQ(h.left_star.e, h.right_star.e);
      const double a_l = l.rho * (h.lambda_left - l.u), a_r = r.rho * (h.lambda_right - r.u);
      EXPECT_LT(a_l, 0.0);
      EXPECT_GT(a_r, 0.0);
      const double tol = 64 * test::kEps * test::sigma_scale(l, r, *pb.left_material, *pb.right_material);
      EXPECT_NEAR(h.sigma_star, l.sigma() - a_l * (h.u_star - l.u), tol) << pb.describe();
      EXPECT_NEAR(h.sigma_star, r.sigma() - a_r * (h.u_star - r.u), tol) << pb.describe();
    }
  }
}

}  // namespace
}  // namespace ep1d
