// The very fine piston: verification/scenes/hard/piston-fine.json, N = 20000 (dx = 50 um),
// t = 30 us (~90 s of CPU: the slow tier). Stable, conservative to round-off (measured momentum 8.8e-15,
// energy 3.9e-14 relative after 5724 steps), and much closer to the exact piston solution than at N = 400.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ep1d/harness/stability.hpp"
#include "robustness_support.hpp"

namespace ep1d {
namespace {

TEST(FinePiston, N20000RunsStablyAndConverges) {
  const harness::StabilityOutcome fine = harness::assess_stability(test::load_hard_scene("piston-fine"));
  const harness::StabilityOutcome coarse = harness::assess_stability(test::load_hard_scene("piston-fine", {}, 400));
  for (const auto* o : {&coarse, &fine}) {
    std::printf("piston-fine N=%zu: steps %zu wall %.1f s; min rho %.6g min dx %.3g; defects mom %.1e energy %.1e\n",
                o->cells, o->steps, o->wall_s, o->min_rho, o->min_dx, o->momentum_defect_rel, o->energy_defect_rel);
    for (int k = 0; k < 5; ++k) std::printf("  field %d L1_rel %.3e overshoot %.4f\n", k, o->l1_rel[k], o->overshoot[k]);
  }
  ASSERT_TRUE(fine.reached_t_end) << fine.diagnostic;
  EXPECT_EQ(fine.cells, 20000u);
  EXPECT_TRUE(fine.all_finite);
  EXPECT_GT(fine.min_rho, 0.0);
  EXPECT_GT(fine.min_dx, 0.0);
  EXPECT_EQ(fine.mass_defect_rel, 0.0);
  // Round-off over 5724 steps: 4 eps steps = 5e-12 (measured 8.8e-15 momentum, 3.9e-14 energy).
  EXPECT_LE(std::abs(fine.momentum_defect_rel), 4.0 * 2.22e-16 * double(fine.steps));
  EXPECT_LE(std::abs(fine.energy_defect_rel), 4.0 * 2.22e-16 * double(fine.steps));
  ASSERT_TRUE(fine.has_exact);
  const char* names[] = {"rho", "u", "p", "s_xx", "sigma"};
  for (std::size_t k = 0; k < 5; ++k) {
    // 50x finer. Measured L1 ratios N = 400 / N = 20000: rho 17.6, u 21.5, p 17.7, sigma 17.1
    // (observed order ~0.75, as the piston's convergence study at coarser N), s_xx 6.4 (order 0.47:
    // the plastic wave's s_xx converges slowest, cf. 0.61 for the free release in
    // verification/suites/scheme/exact_comparison_test.cpp). Asserted: at least 10x, and 4x for s_xx.
    EXPECT_LE(fine.l1_rel[k], coarse.l1_rel[k] / (k == 3 ? 4.0 : 10.0)) << names[k];
    // Overshoot at the shock does not grow with refinement (it is a fraction of the jump).
    EXPECT_LE(fine.overshoot[k], std::max(1.5 * coarse.overshoot[k], 2e-3)) << names[k];
  }
}

}  // namespace
}  // namespace ep1d
