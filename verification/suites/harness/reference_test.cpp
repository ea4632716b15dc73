// References on a run's cells (harness/reference.hpp): the mass-coordinate projection and the
// exact reference of a Riemann-type scene.
#include <gtest/gtest.h>

#include <cmath>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d_test.hpp"

namespace ep1d::harness {
namespace {

Profile uniform_profile(std::size_t n, double (*rho)(double), double (*u)(double)) {
  Profile p;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = double(i) / double(n), b = double(i + 1) / double(n);
    // Exact cell averages of rho (and of rho u, for u) by 5-point Gauss quadrature (exact for these polynomials).
    const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
    const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
    double m = 0.0, mu = 0.0;
    for (int k = 0; k < 5; ++k) {
      const double x = 0.5 * (a + b) + 0.5 * (b - a) * xg[k];
      m += 0.5 * (b - a) * wg[k] * rho(x);
      mu += 0.5 * (b - a) * wg[k] * rho(x) * u(x);
    }
    p.x.push_back(0.5 * (a + b));
    p.dx.push_back(b - a);
    p.mass.push_back(m);
    p.material.push_back(0);
    p[Field::rho].push_back(m / (b - a));
    p[Field::u].push_back(mu / m);
    for (Field f : {Field::p, Field::s_xx, Field::sigma}) p[f].push_back(0.0);
  }
  return p;
}

TEST(Reference, IntegerRatioProjectionIsTheMassWeightedAverage) {
  // Constant density, linear velocity: 2 fine cells per coarse cell average exactly.
  const auto rho = [](double) { return 2.0; };
  const auto u = [](double x) { return 3.0 * x; };
  const Profile fine = uniform_profile(40, rho, u), coarse = uniform_profile(20, rho, u);
  const Profile proj = project_in_mass(fine, coarse);
  for (std::size_t i = 0; i < coarse.cells(); ++i) {
    EXPECT_NEAR(proj[Field::rho][i], coarse[Field::rho][i], 4 * test::kEps * 2.0);
    EXPECT_NEAR(proj[Field::u][i], coarse[Field::u][i], 16 * test::kEps * 3.0);
  }
}

TEST(Reference, NonIntegerRatioProjectionIsThirdOrder) {
  // A smooth profile projected 20 -> 8 (ratio 2.5): cut fine cells are integrated with the
  // average-preserving parabola, so the projection error falls as h_fine^3 (the plain
  // piecewise-constant rule would fall as h_fine). Measured orders ~3; bound 2.7.
  const auto rho = [](double x) { return 1.0 + 0.3 * std::sin(6.0 * x); };
  const auto u = [](double x) { return std::cos(5.0 * x); };
  double prev = 0.0;
  for (std::size_t nc : {8u, 16u, 32u, 64u}) {
    const Profile coarse = uniform_profile(nc, rho, u);
    const Profile fine = uniform_profile(nc * 5 / 2, rho, u);
    const Profile proj = project_in_mass(fine, coarse);
    double err = 0.0;
    for (std::size_t i = 0; i < nc; ++i)
      err = std::max(err, std::abs(proj[Field::u][i] - coarse[Field::u][i]) + std::abs(proj[Field::rho][i] - coarse[Field::rho][i]));
    if (prev > 0.0) {
      EXPECT_GT(std::log2(prev / err), 2.7) << "nc=" << nc;
    }
    prev = err;
  }
}

}  // namespace
}  // namespace ep1d::harness
