// Strength model (core/strength.hpp): the radial return (3.40) and the elastic path (3.26), (3.49).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ep1d/core/strength.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

TEST(Strength, RadialReturnClampsToVonMises) {
  constexpr double y0 = 9e7;
  EXPECT_EQ(radial_return(0.0, y0), 0.0);
  EXPECT_EQ(radial_return(5e7, y0), 5e7);
  EXPECT_EQ(radial_return(7e7, y0), 6e7);
  EXPECT_EQ(radial_return(-7e7, y0), -6e7);
  EXPECT_EQ(radial_return(1.0, 0.0), 0.0);
}

TEST(Strength, ElasticPathInvertsYieldDensity) {
  // (3.49) is the inverse of (3.26): following the elastic path to the yield density gives the
  // yield stress back. ln(rho/rho0) of a ratio near 1 carries an absolute error of ~eps, which
  // (4/3) mu multiplies: the round-off scale is mu eps (1e-5 Pa for copper), not Y0 eps.
  constexpr double mu = 4.5e10, y0 = 9e7;
  for (double s0 : {-5e7, 0.0, 3e7}) {
    for (double target : {-2 * y0 / 3, 2 * y0 / 3}) {
      const double rho = elastic_density_at(target, s0, 8930.0, mu);
      EXPECT_NEAR(elastic_deviator(s0, 8930.0, rho, mu), target, 16 * test::kEps * mu);
    }
  }
  // Copper from rest: 8930 exp(Y0 / (2 mu)) = 8938.934466...
  EXPECT_NEAR(elastic_density_at(-2 * y0 / 3, 0.0, 8930.0, mu), 8938.934466, 1e-6);
}

TEST(Strength, LogRatioMatchesLongDoubleLog) {
  // log_ratio against the long-double log of the exact ratio of the two doubles, over both branches
  // (series for |z| <= 1/16, std::log beyond). The series' truncation is < 2^-56 relative; rounding
  // of z and of the Horner sum give a few ulp: the bound is 4 ulp of the result (measured <= 2).
  std::mt19937_64 gen(20261213);
  std::uniform_real_distribution<double> ratio(0.6, 1.9), base(1.0, 2e4);
  for (int k = 0; k < 200000; ++k) {
    const double from = base(gen);
    const double to = from * (k % 4 == 0 ? 1.0 + 1e-6 * (ratio(gen) - 1.0) : ratio(gen));
    // Reference: log1p of the relative difference, in long double (to - from is exact in double when
    // the two are within a factor 2; the long-double ratio would itself carry 5e-20 absolute error).
    const long double exact =
        std::log1p((static_cast<long double>(to) - static_cast<long double>(from)) / static_cast<long double>(from));
    const double got = log_ratio(to, from);
    ASSERT_LE(std::abs(static_cast<long double>(got) - exact), 4 * test::kEps * std::abs(exact) + 1e-300L)
        << "to = " << to << ", from = " << from;
  }
  EXPECT_EQ(log_ratio(3.0, 3.0), 0.0);
  EXPECT_TRUE(std::isnan(log_ratio(-1.0, 2.0)));
  EXPECT_TRUE(std::isnan(log_ratio(std::nan(""), 2.0)));
}

}  // namespace
}  // namespace ep1d
