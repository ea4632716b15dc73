// The order engine (harness/convergence.hpp) on synthetic error sequences with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ep1d/harness/convergence.hpp"
#include "ep1d_test.hpp"

namespace ep1d::harness {
namespace {

TEST(Convergence, NormsOfAKnownField) {
  // e = (1, -2, 3) with weights (0.5, 0.25, 0.25): L1 = 0.5 + 0.5 + 0.75, L2 = sqrt(0.5 + 1 + 2.25).
  const std::vector<double> q{2, 0, 6}, ref{1, 2, 3}, w{0.5, 0.25, 0.25};
  const Norms n = error_norms(q, ref, w);
  EXPECT_DOUBLE_EQ(n.L1, 1.75);
  EXPECT_DOUBLE_EQ(n.L2, std::sqrt(3.75));
  EXPECT_DOUBLE_EQ(n.Linf, 3.0);
  const Norms r = relative(n, reference_norms(ref, w));
  EXPECT_DOUBLE_EQ(r.L1, 1.75 / (0.5 + 0.5 + 0.75));
  EXPECT_DOUBLE_EQ(r.Linf, 1.0);
}

TEST(Convergence, PairwiseOrdersForAnyRatio) {
  // E = C h^p exactly, with ratios 2, 3 and 1.5: every pairwise order is p to round-off.
  for (double p : {0.5, 1.0, 2.0, 3.0}) {
    const std::vector<double> h{0.1, 0.05, 0.05 / 3, 0.05 / 4.5};
    std::vector<double> e;
    for (double x : h) e.push_back(7.0 * std::pow(x, p));
    for (double q : pairwise_orders(e, h)) EXPECT_NEAR(q, p, 64 * test::kEps);
    const PowerFit f = fit_power_law(e, h);
    EXPECT_NEAR(f.order, p, 64 * test::kEps);
    EXPECT_NEAR(f.constant, 7.0, 1e-12);
    EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  }
}

TEST(Convergence, FitOfANoisySequenceReportsItsQuality) {
  // Errors with an alternating +-20 % perturbation: the fitted order stays near 2 and R^2 < 1.
  const std::vector<double> h{1.0 / 50, 1.0 / 100, 1.0 / 200, 1.0 / 400, 1.0 / 800};
  std::vector<double> e;
  for (std::size_t i = 0; i < h.size(); ++i) e.push_back(h[i] * h[i] * (i % 2 ? 1.2 : 0.8));
  const PowerFit f = fit_power_law(e, h);
  EXPECT_NEAR(f.order, 2.0, 0.15);
  EXPECT_LT(f.r_squared, 0.999);
  EXPECT_GT(f.r_squared, 0.95);
}

TEST(Convergence, RichardsonRecoversTheLimitAndOrder) {
  // phi(h) = phi_0 + C h^p: three grids give p, phi_0 exactly (Celik 2008 eqs. 3-6), for
  // constant and for non-constant refinement ratios (the fixed-point iteration).
  for (double p : {1.0, 2.0, 3.0}) {
    for (const auto& h : std::vector<std::array<double, 3>>{{0.01, 0.02, 0.04}, {0.01, 0.015, 0.03}}) {
      const auto phi = [&](double x) { return 3.0 + 0.5 * std::pow(x, p); };
      const Richardson r = richardson(phi(h[0]), phi(h[1]), phi(h[2]), h[0], h[1], h[2]);
      EXPECT_EQ(r.kind, ConvergenceKind::monotone);
      EXPECT_NEAR(r.order, p, 1e-9) << "p=" << p << " r21=" << h[1] / h[0];
      EXPECT_NEAR(r.extrapolated, 3.0, 1e-10);
      // GCI_fine = 1.25 |e_a| / (r^p - 1) with e_a = (phi2 - phi1)/phi1, by construction.
      const double r21p = std::pow(h[1] / h[0], p);
      EXPECT_NEAR(r.gci_fine, 1.25 * std::abs((phi(h[0]) - phi(h[1])) / phi(h[0])) / (r21p - 1.0), 1e-9 * r.gci_fine);
    }
  }
}

TEST(Convergence, ClassifiesOscillatoryAndDivergentSequences) {
  EXPECT_EQ(richardson(1.0, 1.1, 0.9, 1, 2, 4).kind, ConvergenceKind::oscillatory);
  EXPECT_EQ(richardson(1.0, 1.5, 1.7, 1, 2, 4).kind, ConvergenceKind::divergent);
  EXPECT_EQ(richardson(1.0, 1.1, 1.5, 1, 2, 4).kind, ConvergenceKind::monotone);
  EXPECT_EQ(richardson(2.0, 2.0, 2.0, 1, 2, 4).kind, ConvergenceKind::converged);
  EXPECT_TRUE(std::isnan(richardson(1.0, 1.1, 0.9, 1, 2, 4).order));
}

}  // namespace
}  // namespace ep1d::harness
