// The exact solver inside the scheme: the paper's scenes run to t_end with scheme.riemann=exact and
// with scheme.wave_speeds=exact-shock (MHLLCEP and HLLCE). Every node of the undisturbed material
// solves a Riemann problem between cells that differ only by round-off (their primitives come
// from the conserved variables), at p = 1e-12 Pa in the impact scenes: each of those must have the
// trivial solution, not a cavitation PhysicsError (exact_roundoff_test.cpp checks the problems one
// by one). N = 50 (25 cells a layer in the impacts; --cells scales the layers by length).
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "ep1d/core/error.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d {
namespace {

struct Case {
  const char* scene;
  std::vector<std::string> sets;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene;
  for (const auto& s : c.sets) *os << " --set " << s;
}

class ExactInScheme : public ::testing::TestWithParam<Case> {};

TEST_P(ExactInScheme, RunsToTheEnd) {
  const Case& c = GetParam();
  scheme::Scene sc = io::load_scene(std::string(EP1D_SCENES_DIR) + "/" + c.scene + ".json", c.sets);
  scheme::scale_cells(sc, 50);
  scheme::RunResult r;
  try {
    r = scheme::run(sc);
  } catch (const PhysicsError& e) {
    FAIL() << e.what();
  }
  EXPECT_EQ(r.t, sc.t_end);
  EXPECT_GT(r.steps, 0u);
  for (double u : r.node_u) ASSERT_TRUE(std::isfinite(u));
  for (double s : r.cells.sigma) ASSERT_TRUE(std::isfinite(s));
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* scene : {"impact-plastic", "impact-plastic-mirror", "impact-elastic", "piston", "wilkins-early"}) {
    out.push_back({scene, {"scheme.riemann=exact"}});
    out.push_back({scene, {"scheme.riemann=mhllcep", "scheme.wave_speeds=exact-shock"}});
    out.push_back({scene, {"scheme.riemann=hllce", "scheme.wave_speeds=exact-shock"}});
  }
  return out;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n = std::string(info.param.scene) + "_" +
                  (info.param.sets.size() == 1 ? std::string("exact") : info.param.sets[0].substr(15) + "_exact_shock");
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExactInScheme, ::testing::ValuesIn(cases()), case_name);

}  // namespace
}  // namespace ep1d
