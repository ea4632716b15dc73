// reports/stability.md's body (harness::stability_report): one row per hard scene, with the
// outcome each scene's own test asserts (hard_scenes_test.cpp). Slow tier: it runs every hard
// scene, the fine piston at N = 10000 (~15-20 s in all).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "ep1d/harness/stability.hpp"

namespace ep1d {
namespace {

TEST(StabilityReport, OneRowPerHardSceneWithItsOutcome) {
  const std::string md = harness::stability_report(EP1D_SCENES_DIR, 2);
  std::printf("%s\n", md.c_str());
  for (const auto& c : harness::stability_cases()) {
    const auto row = md.find("| " + c.scene + " | ");
    ASSERT_NE(row, std::string::npos) << c.scene;
    const std::string line = md.substr(row, md.find('\n', row) - row);
    // Only the tension case stops (at a node whose cell averages have c^2 < 0); toro-2 runs since
    // nodes without a finite solution from the reconstructed faces fall back to the cell averages.
    const bool stops = c.scene == "tension-beyond-eos";
    EXPECT_NE(line.find(stops ? "| stopped: `blow-up " : "| stable |"), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace ep1d
