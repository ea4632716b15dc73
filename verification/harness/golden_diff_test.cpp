// Self-tests of the golden differ (harness/golden_diff.hpp): it must catch what a regression
// looks like — a 1e-6 relative perturbation, a changed option, a missing or an extra field, NaN.
#include <gtest/gtest.h>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/golden_diff.hpp"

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

TEST(GoldenDiff, OverridesNeedAReason) {
  EXPECT_THROW((void)parse_tolerances(io::Json::parse(R"({"default": {"abs": 0, "rel": 0},
      "overrides": [{"golden": "a/b", "field": "cells.rho", "abs": 1, "rel": 0}]})"), "tolerances"), InputError);
}

}  // namespace
}  // namespace ep1d::harness
