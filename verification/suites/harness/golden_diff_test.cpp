// Self-tests of the golden differ (harness/golden_diff.hpp): it must catch what a regression
// looks like — a 1e-6 relative perturbation, a changed option, a missing or an extra field, NaN —
// and it must draw the line exactly at |a - g| = abs + rel |g| (the boundary tests below), so that
// a differ that is too lenient by any factor, or drops one of the two parts, fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/golden_diff.hpp"
#include "ep1d_test.hpp"

namespace ep1d::harness {
namespace {

io::Json golden() {
  return io::Json::parse(R"({
    "scene": "piston", "options": {"riemann": "mhllcep", "cfl": 0.5},
    "t": 1.5e-4, "steps": 573,
    "cells": {"rho": [8930.0, 8938.9, 8973.5], "u": [20.0, 4.72, 0.0], "material": [0, 0, 0]},
    "timing": {"wall_s": 0.1}
  })");
}

Tolerances tolerances() {
  return parse_tolerances(io::Json::parse(R"({
    "default": {"abs": 1e-12, "rel": 1e-9},
    "fields": {"cells.u": {"abs": 1e-9, "rel": 1e-9}},
    "overrides": [{"golden": "piston/hllce", "field": "cells.rho", "abs": 0, "rel": 1e-5,
                   "reason": "test: a looser tolerance for one golden"}],
    "ignore": ["timing"]})"), "tolerances");
}

TEST(GoldenDiff, IdenticalOutputMatchesAndTimingIsIgnored) {
  io::Json a = golden();
  a["timing"]["wall_s"] = 7.0;
  EXPECT_TRUE(diff(a, golden(), tolerances(), "piston/mhllcep").empty());
}

TEST(GoldenDiff, OneMicroRelativePerturbationFails) {
  io::Json a = golden();
  a["cells"]["rho"][1] = 8938.9 * (1 + 1e-6);
  const auto v = diff(a, golden(), tolerances(), "piston/mhllcep");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].path, "cells.rho");
  EXPECT_EQ(v[0].worst_index, 1);
  EXPECT_EQ(v[0].count, 1u);
  EXPECT_NEAR(v[0].ratio, 1e-6 / 1e-9, 1.0);  // ~1000 x the tolerance
  EXPECT_NE(v[0].describe().find("worst [1]"), std::string::npos);
  // ... but the override for another golden accepts it, and only for that golden.
  EXPECT_TRUE(diff(a, golden(), tolerances(), "piston/hllce").empty());
}

TEST(GoldenDiff, ChangedOptionFails) {
  io::Json a = golden();
  a["options"]["cfl"] = 0.45;
  const auto v = diff(a, golden(), tolerances(), "piston/mhllcep");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].path, "options.cfl");
  io::Json b = golden();
  b["options"]["riemann"] = "hllce";
  const auto w = diff(b, golden(), tolerances(), "piston/mhllcep");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].what, "text");
}

TEST(GoldenDiff, MissingAndExtraFieldsFail) {
  io::Json a = golden();
  a["cells"].erase("u");
  a["cells"]["p"] = io::Json::array({1.0, 2.0, 3.0});
  const auto v = diff(a, golden(), tolerances(), "piston/mhllcep");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].path, "cells.u");
  EXPECT_EQ(v[0].what, "missing");
  EXPECT_EQ(v[1].path, "cells.p");
  EXPECT_EQ(v[1].what, "extra");
  io::Json b = golden();
  b["cells"]["rho"].push_back(1.0);
  const auto w = diff(b, golden(), tolerances(), "piston/mhllcep");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].what, "length");
}

TEST(GoldenDiff, NonFiniteValuesAreHandledExplicitly) {
  // JSON cannot carry NaN: outputs write null for it. null matches only null.
  io::Json a = golden();
  a["cells"]["u"][2] = nullptr;
  const auto v = diff(a, golden(), tolerances(), "piston/mhllcep");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].what, "nan");
  io::Json g = golden();
  g["cells"]["u"][2] = nullptr;
  EXPECT_TRUE(diff(g, g, tolerances(), "piston/mhllcep").empty());
}

// ---- The tolerance boundary ---------------------------------------------------------------------
// One value of the golden is moved by sign * f * bound, bound = abs + rel |g| from the tolerance that
// applies to it (override, then field, then default), and the differ is asked at f = 0.5 and 0.99
// (must match) and 1.01 and 2 (must report one violation at that path, with ratio f, the worst index,
// and both values). Each part of the bound is tested alone (a field with rel = 0, a field with
// abs = 0), then both together (where 0.99 x the sum exceeds either part alone), for array elements
// and scalars, through a per-field tolerance, the default and an override.
//
// Round-off of the comparison: forming a = g + d rounds once, by at most |g| eps / 2 (|d| << |g|
// here); a - g is then exact (Sterbenz); the bound and the quotient add a few eps relative. So the
// differ's ratio is f to within eps (|g| / bound + 10), at most 2.2e-7 in these cases (the default,
// rel = 1e-9: |g| / bound = 1e9): 0.99 and 1.01 are 4e4 times that from the boundary.

io::Json boundary_golden() {
  return io::Json::parse(R"({
    "t": 1.5e-4, "u_surface": -28.19,
    "cells": {"rho": [8930.0, 8938.9, 8973.5], "u": [20.0, -4.72, 0.0], "p": [1e5, -2.5e8, 1e9],
              "x": [0.0125, 0.0375, 0.0625]}
  })");
}

Tolerances boundary_tolerances() {
  return parse_tolerances(io::Json::parse(R"({
    "default": {"abs": 1e-12, "rel": 1e-9},
    "fields": {"cells.u": {"abs": 1e-6, "rel": 0}, "u_surface": {"abs": 1e-6, "rel": 0},
               "cells.rho": {"abs": 0, "rel": 1e-6}, "t": {"abs": 0, "rel": 1e-8},
               "cells.p": {"abs": 1e3, "rel": 1e-6}},
    "overrides": [{"golden": "piston/hllce", "field": "cells.rho", "abs": 0, "rel": 1e-4,
                   "reason": "test: a looser relative tolerance for one golden"},
                  {"golden": "piston/hllce", "field": "u_surface", "abs": 1e-3, "rel": 0,
                   "reason": "test: a looser absolute tolerance for one golden"}]})"), "tolerances");
}

struct BoundaryCase {
  const char* name;
  const char* golden_id;
  const char* field;  ///< "cells.rho" (an array, element `index`) or "t" (a scalar)
  long index;         ///< -1: a scalar
  double abs, rel;    ///< the tolerance that must apply (written out, not asked of the differ)
};

const BoundaryCase kBoundaryCases[] = {
    {"AbsoluteOnlyArrayElement", "piston/mhllcep", "cells.u", 0, 1e-6, 0.0},
    {"AbsoluteOnlyNegativeArrayElement", "piston/mhllcep", "cells.u", 1, 1e-6, 0.0},
    {"AbsoluteOnlyScalar", "piston/mhllcep", "u_surface", -1, 1e-6, 0.0},
    {"RelativeOnlyArrayElement", "piston/mhllcep", "cells.rho", 1, 0.0, 1e-6},
    {"RelativeOnlyScalar", "piston/mhllcep", "t", -1, 0.0, 1e-8},
    {"AbsolutePlusRelativeArrayElement", "piston/mhllcep", "cells.p", 2, 1e3, 1e-6},
    {"AbsolutePlusRelativeNegativeArrayElement", "piston/mhllcep", "cells.p", 1, 1e3, 1e-6},
    {"DefaultArrayElement", "piston/mhllcep", "cells.x", 1, 1e-12, 1e-9},
    {"OverrideRelativeArrayElement", "piston/hllce", "cells.rho", 2, 0.0, 1e-4},
    {"OverrideAbsoluteScalar", "piston/hllce", "u_surface", -1, 1e-3, 0.0},
};

void PrintTo(const BoundaryCase& c, std::ostream* os) { *os << c.name; }

class GoldenDiffBoundary : public ::testing::TestWithParam<BoundaryCase> {};

io::Json& value_at(io::Json& doc, const BoundaryCase& c) {
  const std::string f = c.field;
  if (c.index < 0) return doc[f];
  return doc["cells"][f.substr(f.find('.') + 1)][static_cast<std::size_t>(c.index)];
}

TEST_P(GoldenDiffBoundary, MatchesInsideAndFailsOutsideWithTheRightRatio) {
  const BoundaryCase& c = GetParam();
  io::Json g = boundary_golden();
  const double gv = value_at(g, c).get<double>();
  const double bound = c.abs + c.rel * std::abs(gv);
  const double roundoff = test::kEps * (std::abs(gv) / bound + 10.0);
  ASSERT_LT(roundoff, 1e-4);  // 0.99 and 1.01 stay 100 x the round-off of the ratio from 1
  for (double sign : {1.0, -1.0}) {
    for (double f : {0.5, 0.99, 1.01, 2.0}) {
      SCOPED_TRACE(std::string(c.field) + " moved by " + std::to_string(sign * f) + " x bound");
      io::Json a = boundary_golden();
      const double av = gv + sign * f * bound;
      value_at(a, c) = av;
      const auto v = diff(a, g, boundary_tolerances(), c.golden_id);
      if (f < 1.0) {
        EXPECT_TRUE(v.empty()) << v.front().describe();
        continue;
      }
      ASSERT_EQ(v.size(), 1u);
      EXPECT_EQ(v[0].path, c.field);
      EXPECT_EQ(v[0].what, "value");
      EXPECT_EQ(v[0].count, 1u);
      EXPECT_EQ(v[0].worst_index, c.index);
      EXPECT_EQ(v[0].actual, av);
      EXPECT_EQ(v[0].expected, gv);
      EXPECT_NEAR(v[0].ratio, f, roundoff);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(GoldenDiff, GoldenDiffBoundary, ::testing::ValuesIn(kBoundaryCases),
                         [](const ::testing::TestParamInfo<BoundaryCase>& i) { return std::string(i.param.name); });

TEST(GoldenDiff, WorstOfSeveralOutOfToleranceElementsIsReported) {
  // Two elements of cells.rho beyond the relative bound (2x and -3x), one inside (0.5x): count 2,
  // worst the -3x element, its ratio 3.
  io::Json g = boundary_golden(), a = boundary_golden();
  const auto& rho = g["cells"]["rho"];
  const double b0 = 1e-6 * rho[0].get<double>(), b1 = 1e-6 * rho[1].get<double>(), b2 = 1e-6 * rho[2].get<double>();
  a["cells"]["rho"][0] = rho[0].get<double>() + 2.0 * b0;
  a["cells"]["rho"][1] = rho[1].get<double>() + 0.5 * b1;
  a["cells"]["rho"][2] = rho[2].get<double>() - 3.0 * b2;
  const auto v = diff(a, g, boundary_tolerances(), "piston/mhllcep");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].count, 2u);
  EXPECT_EQ(v[0].worst_index, 2);
  EXPECT_NEAR(v[0].ratio, 3.0, 1e-8);  // round-off as above: eps (|g| / bound + 10) ~ 2e-10
  EXPECT_NE(v[0].describe().find("worst [2]"), std::string::npos);
}

TEST(GoldenDiff, RelativeOnlyToleranceAcceptsNoChangeOfAZeroGolden) {
  // abs = 0, rel > 0 and g = 0: the bound is 0, so any change fails (ratio infinite) and only the
  // exact value matches.
  io::Json g = boundary_golden();
  g["cells"]["rho"][0] = 0.0;
  io::Json a = g;
  EXPECT_TRUE(diff(a, g, boundary_tolerances(), "piston/mhllcep").empty());
  a["cells"]["rho"][0] = 1e-300;
  const auto v = diff(a, g, boundary_tolerances(), "piston/mhllcep");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(std::isinf(v[0].ratio));
}

TEST(GoldenDiff, OverridesNeedAReason) {
  EXPECT_THROW((void)parse_tolerances(io::Json::parse(R"({"default": {"abs": 0, "rel": 0},
      "overrides": [{"golden": "a/b", "field": "cells.rho", "abs": 1, "rel": 0}]})"), "tolerances"), InputError);
}

}  // namespace
}  // namespace ep1d::harness
