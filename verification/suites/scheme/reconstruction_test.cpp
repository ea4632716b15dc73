// WENO3 variants and the characteristic eigensystem (scheme/reconstruction.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "ep1d/core/material.hpp"
#include "ep1d/core/registry.hpp"
#include "ep1d/scheme/reconstruction.hpp"
#include "ep1d_test.hpp"

namespace ep1d::scheme {
namespace {

template <WenoWeights W>
void expect_exact_on_linear_data() {
  // Both candidate polynomials are exact for linear data, so every convex combination is:
  // the result is a + 1.5 b up to a few ulps of the data's magnitude.
  for (double b : {-3.0, 0.0, 1e-3, 7.0}) {
    const double a = 2.0;
    EXPECT_NEAR(weno3<W>(a - b, a, a + b), a + 0.5 * b, 8 * test::kEps * (std::abs(a) + std::abs(b)));
  }
}

TEST(Weno3, ExactForLinearData) {
  expect_exact_on_linear_data<WenoWeights::js>();
  expect_exact_on_linear_data<WenoWeights::z>();
  expect_exact_on_linear_data<WenoWeights::liu>();
  expect_exact_on_linear_data<WenoWeights::liu_relative>();
}

struct FaceErrors {
  double max = 0.0, mean = 0.0;
};

template <WenoWeights W>
FaceErrors face_errors(int n) {
  // Cell averages of A sin(2 pi x) on a periodic [0, 1] mesh, A = 1e3 so that eps (1e-6, absolute)
  // is negligible against the indicators; the face value at x_{i+1/2}.
  constexpr double amp = 1e3;
  const double h = 1.0 / n;
  const auto avg = [&](int i) {
    const double xl = i * h, xr = xl + h;
    return amp * (std::cos(2 * std::numbers::pi * xl) - std::cos(2 * std::numbers::pi * xr)) / (2 * std::numbers::pi * h);
  };
  FaceErrors err;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(weno3<W>(avg((i + n - 1) % n), avg(i), avg((i + 1) % n)) -
                              amp * std::sin(2 * std::numbers::pi * (i + 1) * h));
    err.max = std::max(err.max, d);
    err.mean += d / n;
  }
  return err;
}

template <WenoWeights W>
void expect_orders(double min_mean_order) {
  // WENO3 drops to second order at critical points (all three variants, in the max norm); the
  // mean error is dominated by smooth monotone parts. Measured (80 -> 160 cells): max-norm 2.00
  // for js, z and liu; mean 2.67 (js), 2.93 (z), 3.00 (liu).
  const FaceErrors a = face_errors<W>(80), b = face_errors<W>(160);
  EXPECT_GE(std::log2(a.max / b.max), 1.9) << name_of(W);
  EXPECT_GE(std::log2(a.mean / b.mean), min_mean_order) << name_of(W);
}

TEST(Weno3, OrderOnSmoothData) {
  expect_orders<WenoWeights::js>(2.5);
  expect_orders<WenoWeights::z>(2.8);
  expect_orders<WenoWeights::liu>(2.9);
  expect_orders<WenoWeights::liu_relative>(2.9);
}

template <WenoWeights W>
void expect_no_new_extremum_at_a_step() {
  // A step: the face value must stay within the data's range up to the weight the variant leaves
  // on the stencil crossing the jump. eps is absolute (1e-6 for js and liu, as named in the
  // registry), so this holds for jumps >> sqrt(eps): the liu variant (power 1) leaves a relative
  // weight ~ eps / (8 jump^2), i.e. an overshoot <= 1e-7 jump for jump >= 1; js and z far less.
  // (For jumps ~ 1e-3 in SI units the js/liu weights are no longer non-oscillatory: a property of
  // the named eps, recorded here rather than hidden.)
  for (double jump : {1.0, 1e3, 1e6}) {
    const double left = weno3<W>(0.0, 0.0, jump);   // cell i at the foot of the step
    const double right = weno3<W>(0.0, jump, jump); // cell i at the top
    EXPECT_GE(left, -1e-7 * jump);
    EXPECT_LE(left, 0.5 * jump);
    EXPECT_LE(right, jump * (1 + 1e-7));
    EXPECT_GE(right, 0.5 * jump);
  }
}

TEST(Weno3, NoNewExtremumAtAStep) {
  expect_no_new_extremum_at_a_step<WenoWeights::js>();
  expect_no_new_extremum_at_a_step<WenoWeights::z>();
  expect_no_new_extremum_at_a_step<WenoWeights::liu>();
  expect_no_new_extremum_at_a_step<WenoWeights::liu_relative>();
}

TEST(Weno3, LiuRelativeIsScaleInvariant) {
  // liu-relative's eps is relative to the stencil's own differences, so scaling the data by k
  // scales the face value by k (up to rounding). Data: a smooth stencil, a near-extremum, a step.
  const double stencils[][3] = {{1.0, 1.3, 1.5}, {0.9, 1.0, 0.95}, {0.0, 0.0, 1.0}, {0.0, 1.0, 1.0}};
  for (const auto& st : stencils) {
    const double ref = weno3<WenoWeights::liu_relative>(st[0], st[1], st[2]);
    for (double k : {1e-9, 1e-3, 1e6, 1e12}) {
      const double v = weno3<WenoWeights::liu_relative>(k * st[0], k * st[1], k * st[2]);
      EXPECT_NEAR(v, k * ref, 16 * test::kEps * k * 1.5) << "k = " << k;
    }
  }
}

TEST(Weno3, SmallJumpsAreLimitedOnlyWithTheRelativeEps) {
  // The diagnosis of the piston's WENO3 orders (verification/suites/scheme/convergence_test.cpp): the
  // characteristic amplitudes of the piston's waves are unit-free (~ du / (2c) ~ 1e-3), so the liu
  // weights' absolute eps = 1e-6 is comparable to or larger than the indicator 4 jump^2 and the weights
  // fall towards the linear ones: at the top of a step the face value overshoots by 4.5 % of the jump
  // at jump = 1e-3 (omega0 = 1/11) and by 16 % at 1e-4 (the linear weights' (1/3)(3/2) + (2/3)(1) =
  // 7/6). liu-relative keeps the step non-oscillatory at every amplitude.
  for (double jump : {1e-4, 1e-3}) {
    const double liu_top = weno3<WenoWeights::liu>(0.0, jump, jump);
    EXPECT_GT(liu_top, jump * (1 + 0.04)) << "jump " << jump;
    const double rel_top = weno3<WenoWeights::liu_relative>(0.0, jump, jump);
    const double rel_foot = weno3<WenoWeights::liu_relative>(0.0, 0.0, jump);
    EXPECT_LE(rel_top, jump * (1 + 1e-6)) << "jump " << jump;  // relative weight ~ eps / 8
    EXPECT_GE(rel_foot, -1e-6 * jump) << "jump " << jump;
  }
  // Uniform data stay exactly uniform (q0 = q1 = 0: the tiny floor keeps the ideal weights finite).
  EXPECT_EQ(weno3<WenoWeights::liu_relative>(2.5, 2.5, 2.5), 2.5);
  EXPECT_EQ(weno3<WenoWeights::liu_relative>(0.0, 0.0, 0.0), 0.0);
}

template <WenoWeights W>
void expect_faces_match_scalar_weno3(std::mt19937_64& rng) {
  // weno3_faces (the sweeps' four-field, cross-multiplied form) against the scalar reference on
  // random stencils spanning smooth, kinked and step-like data and magnitudes 1e-8 .. 1e9. Both
  // compute the same convex combination with reassociated operations: the difference is round-off
  // of the data's magnitude (bound 16 eps max|u|; measured <= 4 eps).
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double scale = std::pow(10.0, 17.0 * (0.5 * uni(rng) + 0.5) - 8.0);
    Arr4 um, u0, up;
    for (int f = 0; f < 4; ++f) {
      um[f] = scale * uni(rng);
      u0[f] = (k % 3 == 0) ? um[f] : scale * uni(rng);  // a flat side every third stencil
      up[f] = (k % 5 == 0) ? u0[f] + 1e-9 * scale * uni(rng) : scale * uni(rng);
    }
    const FacePair fp = weno3_faces<W>(um, u0, up);
    for (int f = 0; f < 4; ++f) {
      const double mag = std::max({std::abs(um[f]), std::abs(u0[f]), std::abs(up[f])});
      ASSERT_NEAR(fp.plus[f], weno3<W>(um[f], u0[f], up[f]), 16 * test::kEps * mag) << name_of(W) << " plus, k=" << k;
      ASSERT_NEAR(fp.minus[f], weno3<W>(up[f], u0[f], um[f]), 16 * test::kEps * mag) << name_of(W) << " minus, k=" << k;
    }
  }
}

TEST(Weno3, FourFieldFacesMatchTheScalarReference) {
  std::mt19937_64 rng(4242);
  expect_faces_match_scalar_weno3<WenoWeights::js>(rng);
  expect_faces_match_scalar_weno3<WenoWeights::z>(rng);
  expect_faces_match_scalar_weno3<WenoWeights::liu>(rng);
  expect_faces_match_scalar_weno3<WenoWeights::liu_relative>(rng);
}

// ---- z4: four-point weights (reconstruction.hpp, weno3_z4) -------------------------------------

/// Cell averages of A sin(2 pi (x - x0)) on a periodic [0, 1] mesh of n cells.
double sine_average(int i, int n, double amp, double x0) {
  const double h = 1.0 / n, xl = i * h - x0, xr = xl + h;
  return amp * (std::cos(2 * std::numbers::pi * xl) - std::cos(2 * std::numbers::pi * xr)) / (2 * std::numbers::pi * h);
}

/// Max error of the face values x_{i+1/2}^- over the mesh, for data shifted by x0.
double z4_max_face_error(int n, double amp, double x0) {
  double e = 0.0;
  const auto u = [&](int i) { return sine_average(((i % n) + n) % n, n, amp, x0); };
  for (int i = 0; i < n; ++i)
    e = std::max(e, std::abs(weno3_z4(u(i - 1), u(i), u(i + 1), u(i + 2)) - amp * std::sin(2 * std::numbers::pi * ((i + 1.0) / n - x0))));
  return e;
}

TEST(Weno3Z4, ThirdOrderInTheMaxNormAlsoAtCriticalPoints) {
  // The failure z4 was built for: an extremum of the data on a face (x0 = 0: the extrema of
  // sin 2 pi x at x = 1/4, 3/4 are faces for n divisible by 4), where q1 = 0 by symmetry and a
  // scale-free three-point weight jumps to the one-sided candidate (liu-relative: max-norm order
  // ~ 2, the Table 5.1 failure). Also an extremum inside a cell (x0 = 0.3 / n) and one at an
  // arbitrary position (x0 = 0.137). Amplitudes 1e-6 and 1e6: the weights are scale-free. Measured
  // max-norm errors 7.87e-5, 9.85e-6, 1.23e-6, 1.54e-7 for n = 64 ... 512 at every x0 (order 3.00);
  // bound 2.8.
  for (double amp : {1e-6, 1e6}) {
    for (double x0 : {0.0, 0.3 / 64, 0.137}) {
      double prev = z4_max_face_error(64, amp, x0);
      for (int n = 128; n <= 512; n *= 2) {
        const double e = z4_max_face_error(n, amp, x0);
        const double order = std::log2(prev / e);
        EXPECT_GE(order, 2.8) << "amp " << amp << " x0 " << x0 << " n " << n;
        prev = e;
      }
    }
  }
  // liu-relative on the same face-centred extremum: second order (measured 2.00 for 256 -> 512;
  // liu's absolute eps hides it only once q^2 << 1e-6, i.e. for small enough amplitude or h).
  const auto rel_err = [](int n) {
    double e = 0.0;
    const auto u = [&](int i) { return sine_average(((i % n) + n) % n, n, 1.0, 0.0); };
    for (int i = 0; i < n; ++i)
      e = std::max(e, std::abs(weno3<WenoWeights::liu_relative>(u(i - 1), u(i), u(i + 1)) - std::sin(2 * std::numbers::pi * (i + 1.0) / n)));
    return e;
  };
  EXPECT_LT(std::log2(rel_err(256) / rel_err(512)), 2.2);
}

TEST(Weno3Z4, StepsOfEveryAmplitudeAreLimited) {
  // A step in any of the four positions of the stencil, amplitudes 1e-4 (a weak elastic precursor's
  // characteristic amplitude, which liu leaves 16 % overshooting) to 1e4: the face value stays within
  // 2e-4 of the jump outside [min, max] of the two cells it lies between (the crossing candidate
  // keeps a weight of ~(kappa/4)^2: measured 4.95e-5 of the jump at most, at every amplitude).
  for (double jump : {1e-4, 1e-3, 1.0, 1e4}) {
    const double cases[][4] = {{0, 0, jump, jump}, {0, jump, jump, jump}, {0, 0, 0, jump}, {0, 0, jump, 0}};
    for (const auto& c : cases) {
      const double v = weno3_z4(c[0], c[1], c[2], c[3]);
      const double lo = std::min(c[1], c[2]), hi = std::max(c[1], c[2]);
      EXPECT_LE(v, hi + 2e-4 * jump) << "jump " << jump;
      EXPECT_GE(v, lo - 2e-4 * jump) << "jump " << jump;
    }
  }
}

TEST(Weno3Z4, RoundOffLevelDifferencesSeeTheIdealWeights) {
  // Differences of a few ulps of a field whose natural scale is 1 (the sweeps reconstruct relative
  // to cell i, so the values are the differences), with a noisy shape: q = (-3, 2, -6) x 1e-15. The
  // noise floor (1e-10 of the scale, squared: 1e-20) dominates the indicators (tau = 1.7e-28), so
  // the weights are the ideal ones to (tau / floor)^2 ~ 3e-16 and the face value is the linear
  // WENO3 combination q0/6 + q1/3 = 1.67e-16 (bound 1e-3 of the noise amplitude). Without the floor
  // the same data pick a candidate: 7.5e-16 (bound: more than 0.1 of the amplitude away).
  const double n = 1e-15;
  const double um = 3 * n, u0 = 0.0, up = 2 * n, upp = -4 * n;
  const double linear = u0 + (u0 - um) / 6.0 + (up - u0) / 3.0;
  EXPECT_NEAR(weno3_z4(um, u0, up, upp, z4_noise_floor(1.0)), linear, 1e-3 * n);
  EXPECT_GT(std::abs(weno3_z4(um, u0, up, upp) - linear), 0.1 * n);
}

/// A four-point weight's both-face, four-field form against its scalar reference on random stencils,
/// smooth to step-like, magnitudes 1e-8 .. 1e9; round-off bound 16 eps of the stencil's magnitude.
template <class Scalar, class Increments>
void four_field_matches_scalar(Scalar scalar, Increments increments, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double scale = std::pow(10.0, 17.0 * (0.5 * uni(rng) + 0.5) - 8.0);
    Arr4 u[5];
    for (int f = 0; f < 4; ++f)
      for (int j = 0; j < 5; ++j) u[j][f] = (k % 3 == 0 && j == 1) ? u[0][f] : scale * uni(rng);
    const Arr4 noise = Arr4::Constant(z4_noise_floor(scale));
    const FacePair d = increments(u[1] - u[0], u[2] - u[1], u[3] - u[2], u[4] - u[3], noise);
    for (int f = 0; f < 4; ++f) {
      double mag = 0.0;
      for (const auto& v : u) mag = std::max(mag, std::abs(v[f]));
      ASSERT_NEAR(u[2][f] + d.plus[f], scalar(u[1][f], u[2][f], u[3][f], u[4][f], noise[f]), 16 * test::kEps * mag) << "plus, k=" << k;
      ASSERT_NEAR(u[2][f] + d.minus[f], scalar(u[3][f], u[2][f], u[1][f], u[0][f], noise[f]), 16 * test::kEps * mag) << "minus, k=" << k;
    }
  }
}

/// Scale invariance (k times the data: k times the face value, to 16 eps of the data), exactness
/// on linear and uniform data.
template <class Scalar>
void scale_invariant_and_exact_on_linear_data(Scalar w) {
  const double stencils[][4] = {{1.0, 1.3, 1.5, 1.6}, {0.9, 1.0, 1.0, 0.9}, {0.0, 0.0, 1.0, 1.0}, {0.0, 1.0, 1.0, 1.0}};
  for (const auto& st : stencils) {
    const double ref = w(st[0], st[1], st[2], st[3], 0.0);
    for (double k : {1e-12, 1e-3, 1e6, 1e12})
      EXPECT_NEAR(w(k * st[0], k * st[1], k * st[2], k * st[3], 0.0), k * ref, 16 * test::kEps * k * 1.6) << "k = " << k;
  }
  for (double b : {-3.0, 0.0, 1e-3, 7.0})  // linear data: both candidates exact, so is the blend
    EXPECT_NEAR(w(2.0 - b, 2.0, 2.0 + b, 2.0 + 2 * b, 0.0), 2.0 + 0.5 * b, 8 * test::kEps * (2.0 + std::abs(b)));
  EXPECT_EQ(w(2.5, 2.5, 2.5, 2.5, 0.0), 2.5);
  EXPECT_EQ(w(0.0, 0.0, 0.0, 0.0, 0.0), 0.0);
}

TEST(Weno3Z4, ScaleInvariantAndExactOnLinearAndUniformData) {
  scale_invariant_and_exact_on_linear_data([](double a, double b, double c, double d, double n) { return weno3_z4(a, b, c, d, n); });
}

TEST(Weno3Z4, FourFieldIncrementsMatchTheScalarReference) {
  four_field_matches_scalar([](double a, double b, double c, double d, double n) { return weno3_z4(a, b, c, d, n); },
                            [](const Arr4& a, const Arr4& b, const Arr4& c, const Arr4& d, const Arr4& n) {
                              return four_point_increments<WenoWeights::z4>(a, b, c, d, n);
                            },
                            977);
}

// ---- z-squared: the WENO3-Z indicator with z4's floor, power 2 (reconstruction.hpp, weno3_zsq) ---

TEST(Weno3ZSquared, ScaleInvariantAndExactOnLinearAndUniformData) {
  scale_invariant_and_exact_on_linear_data([](double a, double b, double c, double d, double n) { return weno3_zsq(a, b, c, d, n); });
}

TEST(Weno3ZSquared, StepsAndSmearedShocksOfEveryAmplitudeAreLimited) {
  // Steps as for z4, plus the cells of a shock smeared over three cells (0, 0.1, 0.9, 1 of the
  // jump), where z4's third difference is small in the middle cell and its weights lean towards the
  // linear ones. Measured: a step's face value is at most 4.95e-5 of the jump outside [min, max] of
  // the two cells it lies between, at every amplitude (the crossing candidate's weight ~(kappa/4)^2,
  // as z4; bound 1e-4), and inside the smeared shock never outside them (measured 0; bound 5e-3).
  for (double jump : {1e-4, 1e-3, 1.0, 1e4}) {
    const double cases[][4] = {{0, 0, jump, jump}, {0, jump, jump, jump}, {0, 0, 0, jump}, {0, 0, jump, 0}};
    for (const auto& c : cases) {
      const double v = weno3_zsq(c[0], c[1], c[2], c[3]);
      const double lo = std::min(c[1], c[2]), hi = std::max(c[1], c[2]);
      EXPECT_LE(v, hi + 1e-4 * jump) << "jump " << jump;
      EXPECT_GE(v, lo - 1e-4 * jump) << "jump " << jump;
    }
    const double smeared[] = {0.0, 0.0, 0.1 * jump, 0.9 * jump, jump, jump};
    for (int i = 1; i + 2 < 6; ++i) {
      const double v = weno3_zsq(smeared[i - 1], smeared[i], smeared[i + 1], smeared[i + 2]);
      EXPECT_LE(v, std::max(smeared[i], smeared[i + 1]) + 5e-3 * jump) << "jump " << jump << " cell " << i;
      EXPECT_GE(v, std::min(smeared[i], smeared[i + 1]) - 5e-3 * jump) << "jump " << jump << " cell " << i;
    }
  }
}

TEST(Weno3ZSquared, SecondOrderAtAFaceCentredExtremumAsDeclared) {
  // What `ep1d list` says of z-squared: at an extremum on a face tau / beta is O(1) and the face
  // value is second order there (measured max-norm orders 2.00 for n = 64 ... 512), where z4 is
  // third (Weno3Z4.ThirdOrderInTheMaxNormAlsoAtCriticalPoints). Asserted: below 2.5, so a change
  // that makes z-squared third order here is seen (and `ep1d list` must then be updated).
  const auto err = [](int n) {
    double e = 0.0;
    const auto u = [&](int i) { return sine_average(((i % n) + n) % n, n, 1.0, 0.0); };
    for (int i = 0; i < n; ++i)
      e = std::max(e, std::abs(weno3_zsq(u(i - 1), u(i), u(i + 1), u(i + 2)) - std::sin(2 * std::numbers::pi * (i + 1.0) / n)));
    return e;
  };
  EXPECT_LT(std::log2(err(256) / err(512)), 2.5);
  EXPECT_GT(std::log2(err(256) / err(512)), 1.8);
}

TEST(Weno3ZSquared, FourFieldIncrementsMatchTheScalarReference) {
  four_field_matches_scalar([](double a, double b, double c, double d, double n) { return weno3_zsq(a, b, c, d, n); },
                            [](const Arr4& a, const Arr4& b, const Arr4& c, const Arr4& d, const Arr4& n) {
                              return four_point_increments<WenoWeights::z_squared>(a, b, c, d, n);
                            },
                            978);
}

// ---- z-hybrid: z4 blended into z-squared by the shock sensor (reconstruction.hpp, weno3_zhybrid) --

TEST(Weno3ZHybrid, TheBlendsEndsAreZ4AndZSquared) {
  // b = 0 is z4 and b = 1 is z-squared, the same factors combined the same way: equal to round-off
  // of the data (the scalar references order their operations differently; 16 eps as elsewhere).
  std::mt19937_64 rng(979);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double scale = std::pow(10.0, 17.0 * (0.5 * uni(rng) + 0.5) - 8.0);
    double u[4];
    for (double& v : u) v = scale * uni(rng);
    const double n = z4_noise_floor(scale), mag = 2.0 * scale;
    ASSERT_NEAR(weno3_zhybrid(u[0], u[1], u[2], u[3], n, 0.0), weno3_z4(u[0], u[1], u[2], u[3], n), 16 * test::kEps * mag);
    ASSERT_NEAR(weno3_zhybrid(u[0], u[1], u[2], u[3], n, 1.0), weno3_zsq(u[0], u[1], u[2], u[3], n), 16 * test::kEps * mag);
  }
}

TEST(Weno3ZHybrid, ScaleInvariantAndExactOnLinearAndUniformDataAtEveryBlend) {
  for (double b : {0.0, 0.3, 1.0})
    scale_invariant_and_exact_on_linear_data(
        [b](double u0, double u1, double u2, double u3, double n) { return weno3_zhybrid(u0, u1, u2, u3, n, b); });
}

TEST(Weno3ZHybrid, FourFieldIncrementsMatchTheScalarReference) {
  for (double b : {0.0, 0.3, 1.0})
    four_field_matches_scalar([b](double u0, double u1, double u2, double u3, double n) { return weno3_zhybrid(u0, u1, u2, u3, n, b); },
                              [b](const Arr4& qm, const Arr4& q0, const Arr4& q1, const Arr4& qp, const Arr4& n) {
                                return four_point_increments<WenoWeights::z_hybrid>(qm, q0, q1, qp, n, b);
                              },
                              980);
}

TEST(Weno3ZHybrid, TheBlendRisesSmoothlyBetweenItsThresholds) {
  // b(J) = smoothstep on [lo, hi], capped at b_max: 0 up to lo (smooth data, z4), b_max = 1/2 from
  // the smoothstep's half (a strong jump: half z4's factors, half z-squared's), continuous and
  // non-decreasing between, so that a stencil drifting across the threshold changes its weights
  // continuously.
  static_assert(ZHybrid::b_max == 0.5);
  EXPECT_EQ(z_hybrid_blend(0.0), 0.0);
  EXPECT_EQ(z_hybrid_blend(ZHybrid::lo), 0.0);
  EXPECT_DOUBLE_EQ(z_hybrid_blend(0.5 * (ZHybrid::lo + ZHybrid::hi)), 0.5);
  EXPECT_LT(z_hybrid_blend(0.45 * (ZHybrid::lo + ZHybrid::hi)), 0.5);
  EXPECT_EQ(z_hybrid_blend(ZHybrid::hi), ZHybrid::b_max);
  EXPECT_EQ(z_hybrid_blend(1.0), ZHybrid::b_max);
  double last = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double b = z_hybrid_blend(ZHybrid::lo + (ZHybrid::hi - ZHybrid::lo) * k / 1000.0);
    EXPECT_GE(b, last);
    EXPECT_LE(b - last, 2e-3);  // the slope of smoothstep is at most 1.5: 1.5e-3 a step
    last = b;
  }
}

// ---- WENO3 on a non-uniform mesh (StencilGeometry; CONVENTIONS.md, "WENO3 on the Lagrangian mesh")

TEST(Weno3Mesh, IdealWeightsAreExactForQuadraticsOnAnyMesh) {
  // With the nonlinear factors at 1 (the ideal weights), the combination of the two linear
  // candidates is the face value of the quadratic with the three cells' averages: exact for every
  // quadratic on every mesh whose neighbour ratios are within kMaxWidthRatio (wider ones are
  // clipped: the next test). Random widths h0 in [0.2, 5], neighbours within the ratio, and random
  // coefficients; the bound is round-off of the data's magnitude (64 eps).
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> width(0.2, 5.0), ratio(1.0 / kMaxWidthRatio, kMaxWidthRatio), coef(-2.0, 2.0);
  const WeightFactors ideal{Arr4::Ones(), Arr4::Ones(), Arr4::Ones(), Arr4::Ones()};
  for (int k = 0; k < 200; ++k) {
    const double h0 = width(rng), hm = h0 * ratio(rng), hp = h0 * ratio(rng);
    const double a = coef(rng), b = coef(rng), c = coef(rng);
    // u(x) = a + b x + c x^2; cells [-hm - h0/2, -h0/2], [-h0/2, h0/2], [h0/2, h0/2 + hp]
    const auto prim = [&](double x) { return a * x + b * x * x / 2 + c * x * x * x / 3; };
    const auto avg = [&](double x0, double x1) { return (prim(x1) - prim(x0)) / (x1 - x0); };
    const double um = avg(-hm - h0 / 2, -h0 / 2), u0 = avg(-h0 / 2, h0 / 2), up = avg(h0 / 2, h0 / 2 + hp);
    const auto exact = [&](double x) { return a + b * x + c * x * x; };
    const StencilGeometry g = uniform_geometry(stencil_widths(hm, h0, hp));
    const FacePair f = combine(ideal, Arr4::Constant(u0 - um), Arr4::Constant(up - u0), g);
    const double scale = std::abs(a) + std::abs(b) * 5 + std::abs(c) * 25;
    EXPECT_NEAR(u0 + f.plus[0], exact(h0 / 2), 64 * test::kEps * scale) << "k = " << k;
    EXPECT_NEAR(u0 + f.minus[0], exact(-h0 / 2), 64 * test::kEps * scale) << "k = " << k;
  }
}

TEST(Weno3Mesh, WidthRatiosBeyondTheLimitAreClipped) {
  // A contact or shock compresses the cells by its density ratio: the neighbours' widths are then
  // taken at kMaxWidthRatio times the cell's, whatever the jump.
  const StencilWidths clipped = stencil_widths(100.0, 1.0, 1e-3);
  const StencilWidths limit = stencil_widths(kMaxWidthRatio, 1.0, 1.0 / kMaxWidthRatio);
  EXPECT_EQ(clipped.l, limit.l);
  EXPECT_EQ(clipped.r, limit.r);
  EXPECT_EQ(clipped.dp0, limit.dp0);
  EXPECT_EQ(clipped.dm0, limit.dm0);
  const StencilWidths inside = stencil_widths(1.1, 1.0, 0.9);
  EXPECT_DOUBLE_EQ(inside.l, 1.0 / 2.1);
  EXPECT_DOUBLE_EQ(inside.r, 1.0 / 1.9);
  EXPECT_DOUBLE_EQ(inside.dp0, 0.9 / 3.0);
  EXPECT_DOUBLE_EQ(inside.dm0, 1.1 / 3.0);
}

TEST(Weno3Mesh, EqualWidthsGiveTheUniformCombination) {
  // stencil_widths(h, h, h) is l = r = 1/2, d0 = 1/3: combine() then agrees with the uniform
  // mesh's cross-multiplied form to round-off (16 eps of the differences), for every weight family.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const StencilGeometry g = uniform_geometry(stencil_widths(0.3, 0.3, 0.3));
  for (int k = 0; k < 100; ++k) {
    Arr4 qm, q0, q1, qp;
    for (int f = 0; f < 4; ++f) qm[f] = uni(rng), q0[f] = uni(rng), q1[f] = uni(rng), qp[f] = uni(rng);
    const Arr4 noise = Arr4::Zero();
    const auto check = [&](const FacePair& u, const FacePair& n, const char* what) {
      for (int f = 0; f < 4; ++f) {
        const double mag = std::abs(q0[f]) + std::abs(q1[f]);
        EXPECT_NEAR(n.plus[f], u.plus[f], 16 * test::kEps * mag) << what;
        EXPECT_NEAR(n.minus[f], u.minus[f], 16 * test::kEps * mag) << what;
      }
    };
    check(face_increments<WenoWeights::liu, true>(qm, q0, q1, qp, noise, g),
          face_increments<WenoWeights::liu, false>(qm, q0, q1, qp, noise, g), "liu");
    check(face_increments<WenoWeights::z, true>(qm, q0, q1, qp, noise, g),
          face_increments<WenoWeights::z, false>(qm, q0, q1, qp, noise, g), "z");
    check(face_increments<WenoWeights::z4, true>(qm, q0, q1, qp, noise, g),
          face_increments<WenoWeights::z4, false>(qm, q0, q1, qp, noise, g), "z4");
    check(face_increments<WenoWeights::z_squared, true>(qm, q0, q1, qp, noise, g),
          face_increments<WenoWeights::z_squared, false>(qm, q0, q1, qp, noise, g), "z-squared");
    check(face_increments<WenoWeights::z_hybrid, true>(qm, q0, q1, qp, noise, g, 0.4),
          face_increments<WenoWeights::z_hybrid, false>(qm, q0, q1, qp, noise, g, 0.4), "z-hybrid");
  }
}

/// Max face error of WENO3 (z4 weights) from the exact cell averages of sin 2 pi x on the periodic
/// mesh x_j = X(j / n), X(xi) = xi + (delta / 2 pi) sin 2 pi xi (widths varying by +-delta, as a
/// Lagrangian mesh follows a density variation of that size), with the uniform-mesh or the
/// cell-width coefficients.
double max_face_error_on_stretched_mesh(int n, double delta, bool cell_widths) {
  const double two_pi = 2 * std::numbers::pi;
  const auto X = [&](int j) { return double(j) / n + delta / two_pi * std::sin(two_pi * double(j) / n); };
  const auto node = [&](int j) { return X(((j % n) + n) % n) + std::floor(double(j) / n); };
  const auto avg = [&](int i) { return (std::cos(two_pi * node(i)) - std::cos(two_pi * node(i + 1))) / (two_pi * (node(i + 1) - node(i))); };
  const auto h = [&](int i) { return node(i + 1) - node(i); };
  double e = 0.0;
  for (int i = 0; i < n; ++i) {
    const Arr4 qm = Arr4::Constant(avg(i - 1) - avg(i - 2)), q0 = Arr4::Constant(avg(i) - avg(i - 1));
    const Arr4 q1 = Arr4::Constant(avg(i + 1) - avg(i)), qp = Arr4::Constant(avg(i + 2) - avg(i + 1));
    const StencilGeometry g = uniform_geometry(stencil_widths(h(i - 1), h(i), h(i + 1)));
    const FacePair f = cell_widths ? face_increments<WenoWeights::z4, false>(qm, q0, q1, qp, Arr4::Zero(), g)
                                   : face_increments<WenoWeights::z4, true>(qm, q0, q1, qp, Arr4::Zero(), g);
    e = std::max(e, std::abs(avg(i) + f.plus[0] - std::sin(two_pi * node(i + 1))));
    e = std::max(e, std::abs(avg(i) + f.minus[0] - std::sin(two_pi * node(i))));
  }
  return e;
}

TEST(Weno3Mesh, UniformCoefficientsAreSecondOrderOnAStretchedMeshAndCellWidthsThird) {
  // Why the uniform coefficients lose the smooth scene's order, isolated: on a mesh whose widths vary
  // smoothly by +-10 % (the accuracy scene's density variation), the uniform-mesh coefficients
  // leave a face error of O(h^2 delta); the cell-width ones are third order. Measured max-norm
  // orders between n = 256 and 512: uniform 2.0, cell widths 3.0 (z4 weights: at their ideal
  // weights on smooth data). Bounds 2.3 (uniform: must stay below, the test of the mechanism) and
  // 2.8 (cell widths).
  const double u1 = max_face_error_on_stretched_mesh(256, 0.1, false), u2 = max_face_error_on_stretched_mesh(512, 0.1, false);
  const double c1 = max_face_error_on_stretched_mesh(256, 0.1, true), c2 = max_face_error_on_stretched_mesh(512, 0.1, true);
  EXPECT_LT(std::log2(u1 / u2), 2.3);
  EXPECT_GE(std::log2(c1 / c2), 2.8);
  EXPECT_LT(c2, u2);
  RecordProperty("uniform_order", std::to_string(std::log2(u1 / u2)));
  RecordProperty("cell_widths_order", std::to_string(std::log2(c1 / c2)));
}

// ---- The eigensystem (MODEL.md 2.13: verify numerically, never trust (3.6) as printed) ---------

template <LinearEos E>
void check_basis_matches_matrices(const Medium<E>& m, const State& w, std::mt19937_64& rng, const std::string& what) {
  // The sweeps' closed-form projection (characteristic_basis) against the dense L and R of
  // eigensystem(): the same factors, applied sparsely; differences are round-off of the products'
  // magnitudes (bound 64 eps, as for L R = I above). In a fluid the second field (the p-s mode,
  // coefficient 1 - S^2/c^2 = 0) carries no physics and both forms return round-off of |dp| there
  // (measured 5e-15 against amplitudes 1e-3): it is not compared.
  const bool fluid = !m.strength;
  const CharacteristicBasis b = characteristic_basis(m, w);
  const EigenSystem es = eigensystem(m, w);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int k = 0; k < 8; ++k) {
    // A perturbation of Q of the size of its own components (1e-3 relative).
    const Vec4 q = conserved(m, w);
    Vec4 dq;
    for (int f = 0; f < 4; ++f) dq[f] = 1e-3 * uni(rng) * (std::abs(q[f]) + std::abs(w.s) + 1.0);
    const Arr4 wc = b.to_characteristic(dq.array());
    const Vec4 wm = es.left * dq;
    const Vec4 wscale = es.left.cwiseAbs() * dq.cwiseAbs();
    for (int f = 0; f < 4; ++f)
      if (!(fluid && f == 1)) {
        EXPECT_NEAR(wc[f], wm[f], 64 * test::kEps * wscale[f]) << what << " L, field " << f;
      }
    const Arr4 back = b.from_characteristic(wm.array());
    const Vec4 qm = es.right * wm;
    const Vec4 qscale = es.right.cwiseAbs() * wm.cwiseAbs();
    for (int f = 0; f < 4; ++f) EXPECT_NEAR(back[f], qm[f], 64 * test::kEps * qscale[f]) << what << " R, field " << f;
  }
}

TEST(Eigensystem, ClosedFormProjectionMatchesTheMatrices) {
  std::mt19937_64 rng(77);
  for (const char* name : {"copper", "aluminium"}) {
    const Material& mat = builtin_material(name);
    for (auto regime : {test::Regime::elastic, test::Regime::at_yield_compression, test::Regime::at_yield_tension})
      for (int k = 0; k < 10; ++k) {
        const State w = test::random_state(rng, mat, regime, 500.0);
        with_medium(mat, [&](const auto& m) { check_basis_matches_matrices(m, w, rng, std::string(name)); });
      }
  }
  const Material air{"air", IdealGas{1.4}, Hydrodynamic{}};
  with_medium(air, [&](const auto& m) { check_basis_matches_matrices(m, State{1.2, -300.0, 1e5, 0.0}, rng, "air"); });
}

template <LinearEos E>
void check_eigensystem(const Medium<E>& m, const State& w, const std::string& what) {
  const Mat4 j = jacobian(m, w);
  const EigenSystem es = eigensystem(m, w);
  // Scales: each column of J R is compared against |lambda| |r| + |J| |r|, so the tolerance is a
  // small multiple of eps relative to the magnitudes that entered the products.
  const Mat4 jr = j * es.right;
  const Mat4 rl = es.right * es.lambda.asDiagonal();
  for (int c = 0; c < 4; ++c) {
    const double scale = (j.cwiseAbs() * es.right.col(c).cwiseAbs()).maxCoeff() +
                         std::abs(es.lambda[c]) * es.right.col(c).cwiseAbs().maxCoeff();
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(jr(r, c), rl(r, c), 64 * test::kEps * scale) << what << " J R = R Lambda, entry " << r << c;
  }
  const Mat4 lr = es.left * es.right;
  const Mat4 mag = es.left.cwiseAbs() * es.right.cwiseAbs();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(lr(r, c), r == c ? 1.0 : 0.0, 64 * test::kEps * mag(r, c)) << what << " L R = I, entry " << r << c;
  // (3.4)-(3.5): the acoustic eigenvalues are u -+ c with the elastic c.
  const double c = std::sqrt(elastic_sound_speed2(m, w));
  EXPECT_NEAR(es.lambda[2], w.u - c, 8 * test::kEps * (std::abs(w.u) + c)) << what;
  EXPECT_NEAR(es.lambda[3], w.u + c, 8 * test::kEps * (std::abs(w.u) + c)) << what;
}

TEST(Eigensystem, DiagonalisesTheJacobianForRandomMetalStates) {
  std::mt19937_64 rng(20190112);
  for (const char* name : {"copper", "aluminium", "tantalum"}) {
    const Material& mat = builtin_material(name);
    for (auto regime : {test::Regime::elastic, test::Regime::at_yield_compression, test::Regime::at_yield_tension})
      for (int k = 0; k < 20; ++k) {
        const State w = test::random_state(rng, mat, regime, 500.0);
        with_medium(mat, [&](const auto& m) { check_eigensystem(m, w, std::string(name) + test::to_string(w)); });
      }
  }
}

TEST(Eigensystem, DiagonalisesTheJacobianForAFluidAndAGas) {
  const Material water{"water", StiffenedGas{4.4, 6e8}, Hydrodynamic{}};
  with_medium(water, [&](const auto& m) { check_eigensystem(m, State{1000.0, 30.0, 1e5, 0.0}, "water"); });
  const Material air{"air", IdealGas{1.4}, Hydrodynamic{}};
  with_medium(air, [&](const auto& m) { check_eigensystem(m, State{1.2, -300.0, 1e5, 0.0}, "air"); });
}

TEST(Eigensystem, JacobianRowFourIsTheCorrectedOne) {
  // MODEL.md 2.13: row 4 of (3.3) is (4 mu u / (3 rho), -4 mu / (3 rho), 0, u).
  const Material& cu = builtin_material("copper");
  const State w{9000.0, 12.0, 1e9, -3e7};
  with_medium(cu, [&](const auto& m) {
    const Mat4 j = jacobian(m, w);
    const double k = 4.0 * m.mu / (3.0 * w.rho);
    EXPECT_DOUBLE_EQ(j(3, 0), k * w.u);
    EXPECT_DOUBLE_EQ(j(3, 1), -k);
    EXPECT_EQ(j(3, 2), 0.0);
    EXPECT_EQ(j(3, 3), w.u);
  });
}

}  // namespace
}  // namespace ep1d::scheme
