// HLLCE-specific properties (riemann/hllce.hpp, MODEL.md section 3): p* is continuous by
// construction, and sigma* jumps when the two sides clamp to different yield strengths — the
// paper's motivation for MHLLCEP (introduction, case 2b).
#include <gtest/gtest.h>

#include <cmath>

#include "ep1d/riemann/solvers.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

TEST(Hllce, PressureIsContinuousAcrossTheContact) {
  // p*_l and p*_r come from two algebraically equal expressions (MODEL.md 3.4); their difference is
  // rounding of terms ~ |p| + |A (u* + x - u)|, bounded by 64 ulps of that scale.
  for (const auto& pb : test::random_problems(3001, 600)) {
    const RiemannResult r = solve_riemann(RiemannSolverKind::hllce, WaveSpeeds::paper, pb.left, pb.right,
                                          *pb.left_material, *pb.right_material);
    const double scale = std::abs(pb.left.p) + std::abs(pb.right.p) + std::abs(r.left_star.p);
    EXPECT_NEAR(r.left_star.p, r.right_star.p, 64 * test::kEps * scale) << pb.describe();
  }
}

TEST(Hllce, CauchyStressJumpsWhenSidesClampToDifferentYieldStrengths) {
  // The Cu/Al interface of paper 5.5 after impact: copper at its compressive yield (-2/3 9e7),
  // aluminium at its own (-2/3 3e8), still converging at 10 m/s. HLLCE carries s linearly through
  // the star region and clamps each side with its own Y0 (MODEL.md 3.2): copper clamps, aluminium does
  // not, and with p* continuous sigma* jumps by exactly s*_l - s*_r (~1e8 Pa here). MHLLCEP on the
  // same problem keeps sigma continuous.
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const State l{9000.0, 35.0, 8e8, -6e7}, r{2850.0, 25.0, 8e8, -2e8};
  const RiemannResult h = solve_riemann(RiemannSolverKind::hllce, WaveSpeeds::paper, l, r, cu, al);
  EXPECT_TRUE(h.plastic_left);
  EXPECT_FALSE(h.plastic_right);
  EXPECT_DOUBLE_EQ(h.left_star.s, -6e7);
  const double jump = h.sigma_star - h.sigma_star_right;
  // sigma*_l - sigma*_r = (s*_l - p*) - (s*_r - p*): one rounding of |sigma*| per side.
  EXPECT_NEAR(jump, h.left_star.s - h.right_star.s, 8 * test::kEps * std::abs(h.sigma_star));
  EXPECT_GT(std::abs(jump), 0.1 * (2.0 / 3.0) * (3e8 - 9e7));  // a physical-size jump, not round-off
  const RiemannResult m = solve_riemann(RiemannSolverKind::mhllcep, WaveSpeeds::paper, l, r, cu, al);
  EXPECT_EQ(m.sigma_star, m.sigma_star_right);
}

TEST(Hllce, NoJumpForTheSameMaterial) {
  // Case 2a of the paper's introduction: same material, both sides yielded -> no sigma error.
  const Material& cu = builtin_material("copper");
  const State l{8930.0, 20.0, 1e5, 0.0}, r{8930.0, -20.0, 1e5, 0.0};
  const RiemannResult h = solve_riemann(RiemannSolverKind::hllce, WaveSpeeds::paper, l, r, cu, cu);
  EXPECT_NEAR(h.sigma_star, h.sigma_star_right, 64 * test::kEps * std::abs(h.sigma_star));
}

}  // namespace
}  // namespace ep1d
