// The configurations behind `ep1d bench`, the Google Benchmark suite and the allocation test
// (harness/bench.hpp): each scene is what its name says, and the performance page reads the
// callgrind JSON that ctest/callgrind-cell-step.sh writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/bench.hpp"
#include "ep1d/scheme/lagrangian.hpp"
#include "ep1d_test.hpp"

namespace {
using namespace ep1d;

std::size_t segments(const scheme::Scene& scene) {
  const scheme::LagrangianScheme s(scene, scene.options);
  return s.mesh().segments.size();
}

TEST(BenchScenes, PistonIsOnePlasticMaterial) {
  const scheme::Scene s = harness::bench_scene("piston", EP1D_SCENES_DIR, 400);
  EXPECT_EQ(s.total_cells(), 400u);
  EXPECT_EQ(segments(s), 1u);
  ASSERT_TRUE(s.materials[0].has_strength());
  EXPECT_EQ(s.materials[0].yield_strength(), 9e7);  // copper, MODEL.md 2.5
}

TEST(BenchScenes, ElasticAndFluidTwinsChangeOnlyTheStrength) {
  const scheme::Scene elastic = harness::bench_scene("piston-elastic", EP1D_SCENES_DIR, 200);
  const scheme::Scene fluid = harness::bench_scene("piston-fluid", EP1D_SCENES_DIR, 200);
  EXPECT_EQ(elastic.materials[0].yield_strength(), 3e12);
  EXPECT_EQ(elastic.materials[0].shear_modulus(), 4.5e10);
  EXPECT_FALSE(fluid.materials[0].has_strength());
  EXPECT_EQ(fluid.materials[0].shear_modulus(), 0.0);
  EXPECT_EQ(segments(elastic), 1u);
  EXPECT_EQ(segments(fluid), 1u);
  // the hypo-elastic twin: the same shear modulus, no yield surface (the scheme skips the returns)
  const scheme::Scene hypo = harness::bench_scene("piston-hypo-elastic", EP1D_SCENES_DIR, 200);
  EXPECT_TRUE(hypo.materials[0].has_strength());
  EXPECT_FALSE(hypo.materials[0].can_yield());
  EXPECT_EQ(hypo.materials[0].shear_modulus(), 4.5e10);
  EXPECT_EQ(segments(hypo), 1u);
}

TEST(BenchScenes, TwoMaterialPistonHasAnInterface) {
  // copper' differs by 1e-9 in the Hugoniot slope: a distinct material to the marker (4.16).
  const scheme::Scene s = harness::bench_scene("piston-two-material", EP1D_SCENES_DIR, 400);
  EXPECT_EQ(s.total_cells(), 400u);
  EXPECT_EQ(s.layers.size(), 2u);
  EXPECT_EQ(segments(s), 2u);
  EXPECT_FALSE(scheme::same_parameters(s.materials[0], s.materials[1]));
}

TEST(BenchScenes, ImpactsAreTwoMaterials) {
  for (const char* name : {"impact-elastic", "impact-plastic"}) {
    const scheme::Scene s = harness::bench_scene(name, EP1D_SCENES_DIR, 400);
    EXPECT_EQ(s.total_cells(), 400u) << name;
    EXPECT_EQ(segments(s), 2u) << name;
  }
}

TEST(BenchScenes, UnknownNamesAreInputErrors) {
  EXPECT_THROW((void)harness::bench_scene("piston-foam", EP1D_SCENES_DIR, 400), InputError);
  EXPECT_THROW((void)harness::bench_variant("weno5"), InputError);
  // A near miss is offered the known name (core/suggest.hpp).
  using test::input_error_message;
  EXPECT_NE(input_error_message([] { (void)harness::bench_scene("pistn", EP1D_SCENES_DIR, 400); }).find("did you mean \"piston\""),
            std::string::npos);
  EXPECT_NE(input_error_message([] { (void)harness::bench_variant("weno-jz"); }).find("did you mean \"weno-js\""), std::string::npos);
}

TEST(BenchVariants, OneChangeAtATime) {
  EXPECT_EQ(harness::bench_variant("paper"), Options{});
  EXPECT_EQ(harness::bench_variant("hllce").riemann, RiemannSolverKind::hllce);
  EXPECT_EQ(harness::bench_variant("primitive").variables, ReconVariables::primitive);
  const Options fo = harness::bench_variant("first-order");
  EXPECT_EQ(fo.reconstruction, Reconstruction::first_order);
  EXPECT_EQ(fo.time, TimeIntegrator::euler);
  EXPECT_EQ(harness::bench_variant("first-order-rk3").time, TimeIntegrator::ssprk3);
  for (std::string_view v : harness::bench_variant_names()) EXPECT_NO_THROW((void)harness::bench_variant(v)) << v;
  for (std::string_view s : harness::bench_scene_names())
    EXPECT_NO_THROW((void)harness::bench_scene(s, EP1D_SCENES_DIR, 64)) << s;
}

TEST(PerformanceReport, ShowsTheAnchorAndTheCallgrindFigure) {
  harness::BenchResult r;
  harness::SchemeFigure f;
  f.scene = "piston";
  f.variant = "paper";
  f.window = "full";
  f.cells = 400;
  f.steps = 573;
  f.timing.best_ns = 393.0;
  f.timing.median_ns = 400.0;
  f.timing.wall_best_ns = 770.0;
  r.scheme.push_back(f);
  const auto dir = std::filesystem::temp_directory_path() / ("ep1d-perf-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string cg = (dir / "callgrind.json").string();
  std::ofstream(cg) << R"({"tool": "callgrind", "git_sha": "abc", "points": [{"cells": 400, "steps": 573,)"
                    << R"( "instructions": 690573725, "instructions_per_cell_step": 3013.0}]})";
  const std::string md = harness::performance_report(r, cg);
  EXPECT_NE(md.find("| 0.46 | 0.393 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 5000 | 3013 |"), std::string::npos) << md;
  // Without the callgrind file the page says how to get the figure.
  const std::string without = harness::performance_report(r, (dir / "missing.json").string());
  EXPECT_NE(without.find("run ctest/callgrind-cell-step.sh"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
