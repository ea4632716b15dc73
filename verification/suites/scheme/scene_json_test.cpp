// Scene files: the strict schema (io/scene_json.hpp), --set, --cells, and every shipped scene.
#include <gtest/gtest.h>

#include <string>

#include "ep1d/core/error.hpp"
#include "ep1d/io/scene_json.hpp"
#include "scheme_test_support.hpp"

namespace ep1d::io {
namespace {

Json piston() { return read_json_file(test::scene_path("piston")); }

std::string error_path(Json doc) {
  try {
    (void)parse_scene(doc);
  } catch (const InputError& e) {
    return e.path();
  }
  return "(no error)";
}

Json with(Json doc, const std::string& set) {
  apply_set(doc, set);
  return doc;
}

TEST(SceneJson, EveryShippedSceneParses) {
  for (const char* name : {"accuracy", "piston", "wilkins", "wilkins-early", "impact-elastic", "impact-plastic",
                           "impact-plastic-mirror"}) {
    const scheme::Scene sc = parse_scene(read_json_file(test::scene_path(name)));
    EXPECT_EQ(sc.name, name);
    EXPECT_GT(sc.total_cells(), 0u);
  }
  // Missing "scheme" keys are the Options{} defaults (the paper's scheme).
  EXPECT_EQ(parse_scene(piston()).options, Options{});
}

TEST(SceneJson, ErrorsNameTheJsonPath) {
  EXPECT_EQ(error_path(with(piston(), "bogus=1")), "bogus");                                       // unknown key
  EXPECT_EQ(error_path(with(piston(), "layers[0].initial.temperature=300")), "layers[0].initial.temperature");
  Json missing = piston();
  missing.erase("t_end");
  EXPECT_EQ(error_path(missing), "t_end");                                                          // missing key
  EXPECT_EQ(error_path(with(piston(), "t_end=\"soon\"")), "t_end");                                 // wrong type
  EXPECT_EQ(error_path(with(piston(), "t_end=-1")), "t_end");                                       // unphysical
  EXPECT_EQ(error_path(with(piston(), "layers[0].initial.rho=-5")), "layers[0].initial.rho");
  EXPECT_EQ(error_path(with(piston(), "layers[0].cells=0")), "layers[0].cells");
  EXPECT_EQ(error_path(with(piston(), "layers[0].cells=2.5")), "layers[0].cells");
  EXPECT_EQ(error_path(with(piston(), "layers[0].x=[1, 0]")), "layers[0].x");
  EXPECT_EQ(error_path(with(piston(), "layers[0].material=lead")), "layers[0].material");
  EXPECT_EQ(error_path(with(piston(), "layers[0].initial.s_xx=-1e9")), "layers[0].initial.s_xx");  // beyond yield
  EXPECT_EQ(error_path(with(piston(), "boundaries.left.type=slippery")), "boundaries.left.type");
  EXPECT_EQ(error_path(with(piston(), "boundaries.right.u=3")), "boundaries.right.u");            // u only for a piston
  EXPECT_EQ(error_path(with(piston(), "boundaries.left={\"type\": \"periodic\"}")), "boundaries");
  EXPECT_EQ(error_path(with(piston(), "scheme.riemann=roe")), "scheme.riemann");
  EXPECT_EQ(error_path(with(piston(), "scheme.weights=weno5")), "scheme.weights");
  EXPECT_EQ(error_path(with(piston(), "scheme.cfl=1.5")), "scheme.cfl");
  EXPECT_EQ(error_path(with(piston(), "scheme.flux=hllc")), "scheme.flux");
  EXPECT_EQ(error_path(with(piston(), "layers[0].initial.rho={\"mean\": 8930, \"amplitude\": 1}")),
            "layers[0].initial.rho.wavelength");
}

TEST(SceneJson, NonContiguousLayersAreRejected) {
  Json doc = read_json_file(test::scene_path("impact-plastic"));
  doc["layers"][1]["x"] = {0.03, 0.05};
  EXPECT_EQ(error_path(doc), "layers[1].x[0]");
}

TEST(SceneJson, SetOverridesByPath) {
  const scheme::Scene sc = parse_scene(with(with(with(piston(), "scheme.riemann=hllce"), "t_end=1e-6"),
                                            "scheme.stress_update=rate"));
  EXPECT_EQ(sc.options.riemann, RiemannSolverKind::hllce);
  EXPECT_EQ(sc.options.stress_update, StressUpdate::rate);
  EXPECT_EQ(sc.t_end, 1e-6);
  Json doc = piston();
  EXPECT_THROW(apply_set(doc, "layers[3].cells=5"), InputError);  // no such element
  EXPECT_THROW(apply_set(doc, "no-equals-sign"), InputError);
}

TEST(SceneJson, CellsScaleWithLayerLength) {
  scheme::Scene sc = parse_scene(read_json_file(test::scene_path("wilkins")));  // 5 mm + 45 mm
  scheme::scale_cells(sc, 100);
  EXPECT_EQ(sc.layers[0].cells, 10u);
  EXPECT_EQ(sc.layers[1].cells, 90u);
  scheme::scale_cells(sc, 333);
  EXPECT_EQ(sc.total_cells(), 333u);
  EXPECT_THROW(scheme::scale_cells(sc, 1), InputError);
}

TEST(SceneJson, WeightsAndVariablesAreSelectedByNameAndEchoed) {
  // Every WENO weights variant (the registry table) parses from --set and is echoed by name.
  for (const auto& c : choices(WenoWeights{})) {
    scheme::Scene sc = parse_scene(with(with(with(piston(), "layers[0].cells=8"), "t_end=1e-7"),
                                        "scheme.weights=" + std::string(c.name)));
    EXPECT_EQ(sc.options.weights, c.value) << c.name;
    EXPECT_EQ(run_to_json(scheme::run(sc))["options"]["weights"], c.name);
  }
  for (const auto& c : choices(ReconVariables{})) {  // likewise every reconstruction-variables choice
    scheme::Scene sc = parse_scene(with(with(with(piston(), "layers[0].cells=8"), "t_end=1e-7"),
                                        "scheme.variables=" + std::string(c.name)));
    EXPECT_EQ(sc.options.variables, c.value) << c.name;
    EXPECT_EQ(run_to_json(scheme::run(sc))["options"]["variables"], c.name);
  }
}

TEST(SceneJson, OutputEchoesEveryResolvedChoice) {
  scheme::Scene sc = parse_scene(with(with(piston(), "layers[0].cells=20"), "t_end=1e-6"));
  const OrderedJson out = run_to_json(scheme::run(sc));
  for (const char* key : {"riemann", "wave_speeds", "reconstruction", "weights", "variables", "time", "stress_update", "cfl"})
    EXPECT_TRUE(out["options"].contains(key)) << key;
  for (const char* key : {"x", "dx", "rho", "u", "p", "s_xx", "sigma", "e", "material"})
    EXPECT_EQ(out["cells"][key].size(), 20u) << key;
  EXPECT_EQ(out["nodes"]["x"].size(), 21u);
  EXPECT_EQ(out["t"].get<double>(), 1e-6);  // the last step lands on t_end
}

}  // namespace
}  // namespace ep1d::io
