// White-box checks of solver/src/scheme/stage.hpp: the covariance term of the deviator's volume
// average (scheme.stress_update=average-rate, the default; solver/CONVENTIONS.md, "The deviator as a
// volume average"), d s_i / dt = ((4/3) mu du* + int_i (s - s_i) u_x dx) / dx_i.
//
// Why white-box. The term is O(h^2) and quadratic in the amplitude, so on the suite's fast scenes
// it moves s_xx by far less than their bounds, whatever its sign; its order is for the slow tier's
// smooth-order studies to show (verification/suites/harness/table51_test.cpp, s_xx third order).
// Here the integral itself is computed by quadrature and compared with covariance_rate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "stage.hpp"  // private to solver/src/scheme

namespace ep1d::scheme::op {
namespace {

/// (1 / dx) int over [c0 - dx/2, c0 + dx/2] of (s(x) - s_bar) u'(x) dx, s_bar the cell average of s,
/// by 8-point Gauss-Legendre on each of 16 sub-intervals (exact for polynomials, ~1e-16 for the
/// smooth functions below).
double covariance_by_quadrature(const std::function<double(double)>& s, const std::function<double(double)>& du,
                                double c0, double dx) {
  static constexpr double kNode[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static constexpr double kWeight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const auto integrate = [&](const std::function<double(double)>& f) {
    constexpr int parts = 16;
    const double h = dx / parts;
    double sum = 0.0;
    for (int k = 0; k < parts; ++k) {
      const double mid = c0 - 0.5 * dx + (k + 0.5) * h;
      for (int j = 0; j < 4; ++j) sum += 0.5 * h * kWeight[j] * (f(mid - 0.5 * h * kNode[j]) + f(mid + 0.5 * h * kNode[j]));
    }
    return sum;
  };
  const double s_bar = integrate(s) / dx;
  return integrate([&](double x) { return (s(x) - s_bar) * du(x); }) / dx;
}

TEST(CovarianceRate, IsExactForLinearSAndQuadraticUOnANonUniformStencil) {
  // s = s0 + b (x - c0), u = u0 + a (x - c0) + c (x - c0)^2: the three-point differences of
  // covariance_rate are exact, and the integral is b c dx^2 / 6 (per unit width). Neighbour widths
  // 0.8 and 1.3 of the cell's: the Lagrangian mesh's centres are not equally spaced.
  const double dx = 1e-4, c0 = 0.02, cm = c0 - 0.5 * dx - 0.4 * dx, cp = c0 + 0.5 * dx + 0.65 * dx;
  const double s0 = -4e7, b = 3e11, u0 = 12.0, a = -2e4, c = 5e8;
  const auto s = [&](double x) { return s0 + b * (x - c0); };
  const auto u = [&](double x) { return u0 + a * (x - c0) + c * (x - c0) * (x - c0); };
  const auto du = [&](double x) { return a + 2.0 * c * (x - c0); };
  const double expected = covariance_by_quadrature(s, du, c0, dx);
  EXPECT_NEAR(expected, b * c * dx * dx / 6.0, 1e-12 * std::abs(b * c * dx * dx));  // the quadrature
  const double got = covariance_rate(cm, c0, cp, s(cm), s(cp), u(cm), u(c0), u(cp), dx);
  // Round-off of the differences: s and u are differenced over ~1e-4 of their values.
  EXPECT_NEAR(got, expected, 1e-8 * std::abs(expected));
  EXPECT_GT(got * expected, 0.0);
}

TEST(CovarianceRate, ConvergesToTheIntegralOnSmoothData) {
  // s = S sin(k x), u = U cos(2 k x) (cell average of s by the quadrature), on a smooth mesh (the
  // neighbours' widths 1 -+ 5 dx / lambda of the cell's, as a Lagrangian mesh's vary): the
  // three-point formula is the integral's leading term, so its relative error falls as dx^2.
  // Measured at dx = 1/100 and 1/200 of the wavelength, worst over three cells: 1.43e-2 and 3.58e-3
  // (a factor 3.99); required: below 5 % and a factor of three per halving (design four).
  const double k = 2.0 * std::numbers::pi / 0.01, S = 5e7, U = 3.0;
  const auto s = [&](double x) { return S * std::sin(k * x); };
  const auto u = [&](double x) { return U * std::cos(2.0 * k * x); };
  const auto du = [&](double x) { return -2.0 * k * U * std::sin(2.0 * k * x); };
  const auto worst_error = [&](double dx) {
    double worst = 0.0;
    for (double c0 : {0.0011, 0.0023, 0.0047}) {
      const double eps = 5.0 * dx / 0.01;
      const double cm = c0 - 0.5 * dx * (2.0 - eps), cp = c0 + 0.5 * dx * (2.0 + eps);
      const double exact = covariance_by_quadrature(s, du, c0, dx);
      const double got = covariance_rate(cm, c0, cp, s(cm), s(cp), u(cm), u(c0), u(cp), dx);
      worst = std::max(worst, std::abs(got - exact) / std::abs(exact));
    }
    return worst;
  };
  const double e1 = worst_error(1e-4), e2 = worst_error(5e-5);
  std::printf("covariance term: relative error %.3e at dx = 1e-4, %.3e at 5e-5\n", e1, e2);
  EXPECT_LT(e1, 0.05);
  EXPECT_GT(e1 / e2, 3.0);
}

}  // namespace
}  // namespace ep1d::scheme::op
