// Properties of the scheme that hold to round-off: a split single material is the interface-free
// run; a stationary contact stays at rest; impact-plastic and impact-plastic-mirror are mirror +
// Galilean images of each other; a Riemann problem at 2N cells to t / 2 is the one at N cells to t.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/lagrangian.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "ep1d_test.hpp"
#include "scheme_test_support.hpp"

namespace ep1d::scheme {
namespace {

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

class Solvers : public ::testing::TestWithParam<const char*> {};

TEST_P(Solvers, SplitSingleMaterialIsTheInterfaceFreeRun) {
  // piston.json at N = 100, and the same mesh with the right half marked as a second material
  // entry of identical parameters (an inline copy of copper). Identical parameters are one
  // material to the marker (4.16), so no interface path is taken and the result is the same run:
  // bit-identical (same mesh, same arithmetic). The scene parser merges such keys as well.
  const std::string solver = GetParam();
  Scene sc = test::load_scene("piston", {"scheme.riemann=" + solver}, 100);
  LagrangianScheme whole(sc, sc.options);
  std::vector<Material> two = sc.materials;
  two.push_back(Material{"copper-copy", MieGruneisen{8930, 3940, 2, 1.49}, ElasticPerfectlyPlastic{4.5e10, 9e7}});
  Mesh mesh = build_mesh(sc);
  for (std::size_t i = 50; i < 100; ++i) mesh.material[i] = 1;
  LagrangianScheme split(two, mesh, sc.left, sc.right, sc.options);
  ASSERT_EQ(split.mesh().segments.size(), 1u);
  double t = 0.0;
  for (std::size_t n = 0; t < sc.t_end; ++n) {
    const double dt = std::min(whole.stable_dt(n, t), sc.t_end - t);
    ASSERT_EQ(dt, std::min(split.stable_dt(n, t), sc.t_end - t));
    whole.step(dt);
    split.step(dt);
    t += dt;
  }
  EXPECT_EQ(whole.mesh().x, split.mesh().x);
  EXPECT_EQ(whole.mesh().momentum, split.mesh().momentum);
  EXPECT_EQ(whole.mesh().energy, split.mesh().energy);
  EXPECT_EQ(whole.mesh().s, split.mesh().s);

  // The scene form: two keys, identical parameters, one material.
  io::Json doc = io::read_json_file(test::scene_path("piston"));
  doc["materials"]["copper-copy"] = io::Json::parse(
      R"({"eos": {"type": "mie-gruneisen", "rho0": 8930, "a0": 3940, "gamma0": 2, "s": 1.49},
          "shear_modulus": 4.5e10, "yield_strength": 9e7})");
  io::Json second = doc["layers"][0];
  doc["layers"][0]["x"] = {0.0, 0.5};
  second["material"] = "copper-copy";
  second["x"] = {0.5, 1.0};
  doc["layers"].push_back(second);
  EXPECT_EQ(io::parse_scene(doc).materials.size(), 1u);
}

TEST_P(Solvers, HypoElasticMaterialsRunTheElasticImpactWithoutYieldChecks) {
  // impact-elastic.json (the paper's 5.4: Y0 = 3e12, which no state of the run approaches) and the
  // same scene with hypo-elastic materials (shear_modulus, no yield_strength): the scheme skips the
  // radial returns of faces and cells and the Riemann solvers never classify a side as plastic, so
  // the two runs are the same arithmetic: bit-identical cells. The output records the materials
  // without a yield strength.
  const std::string solver = GetParam();
  io::Json doc = io::read_json_file(test::scene_path("impact-elastic"));
  for (auto& [name, m] : doc["materials"].items()) m.erase("yield_strength");
  Scene elastic = io::parse_scene(doc);
  elastic.options.riemann = parse_choice<RiemannSolverKind>(solver, "solver");
  scale_cells(elastic, 200);
  ASSERT_FALSE(elastic.materials[0].can_yield());
  ASSERT_FALSE(elastic.materials[1].can_yield());
  const RunResult a = run(elastic);
  const RunResult b = run(test::load_scene("impact-elastic", {"scheme.riemann=" + solver}, 200));
  ASSERT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.cells.x, b.cells.x);
  EXPECT_EQ(a.cells.u, b.cells.u);
  EXPECT_EQ(a.cells.p, b.cells.p);
  EXPECT_EQ(a.cells.s, b.cells.s);
  for (const Material& m : elastic.materials) {
    const io::OrderedJson mj = io::to_json(m);
    EXPECT_FALSE(mj.contains("yield_strength")) << m.name;
    EXPECT_EQ(mj.at("shear_modulus").get<double>(), m.shear_modulus()) << m.name;
  }
}

TEST_P(Solvers, StationaryContactStaysAtRest) {
  // Cu | Al at equal sigma = -1.03 GPa and u = 0, with different p and s on the two sides (Cu
  // p = 1 GPa, s = -30 MPa; Al p = 0.98 GPa, s = -50 MPa), walls at both ends. The exact solution
  // is the initial data. Ghost cells (4.17)-(4.18) reproduce the own cell here and the solvers
  // return u* = 0, sigma* = sigma at the contact to round-off, so everything stays put. The node
  // positions keep their initial values bit for bit where u* = 0 (stage_value, lagrangian.hpp), so
  // rho and p do too; what is left is the characteristic projection's round-off in the face states,
  // sigma* an ulp off sigma, which moves the nodes by u* ~ 1e-14 m/s and s by ~1e-7 Pa. Measured
  // (every solver): |u| <= 1.2e-14 m/s, p exact, s and sigma within 2.9e-7 Pa. Bounds: u 1e-12 m/s,
  // p, s and sigma 1e-5 Pa (1e-14 of 1 GPa), about 35 times the measured drift; an ulp of a node
  // position in each stage (ulp(x)/dx ~ 1e-14 of a cell's width here) moves p by ~1e-3 Pa.
  const std::string solver = GetParam();
  const io::Json doc = io::Json::parse(R"({
    "name": "stationary-contact",
    "materials": {"copper": "copper", "aluminium": "aluminium"},
    "layers": [
      {"material": "copper", "x": [0, 0.01], "cells": 40, "initial": {"rho": 8950, "u": 0, "p": 1e9, "s_xx": -3e7}},
      {"material": "aluminium", "x": [0.01, 0.02], "cells": 40, "initial": {"rho": 2800, "u": 0, "p": 0.98e9, "s_xx": -5e7}}
    ],
    "boundaries": {"left": {"type": "wall"}, "right": {"type": "wall"}},
    "t_end": 2e-6})");
  Scene sc = io::parse_scene(doc);
  sc.options.riemann = parse_choice<RiemannSolverKind>(solver, "solver");
  const RunResult r = run(sc);
  ASSERT_GT(r.steps, 50u);
  for (std::size_t i = 0; i < r.cells.x.size(); ++i) {
    const bool cu = i < 40;
    EXPECT_LE(std::abs(r.cells.u[i]), 1e-12) << "cell " << i;
    EXPECT_NEAR(r.cells.p[i], cu ? 1e9 : 0.98e9, 1e-5) << "cell " << i;
    EXPECT_NEAR(r.cells.s[i], cu ? -3e7 : -5e7, 1e-5) << "cell " << i;
    EXPECT_NEAR(r.cells.sigma[i], -1.03e9, 1e-5) << "cell " << i;
  }
  EXPECT_LE(max_abs(r.node_u), 1e-12);
}

double mirror_defect(const std::string& solver, const std::string& reconstruction, const std::string& weights = "liu") {
  // impact-plastic (Cu at 60 m/s onto Al) mapped by x -> L - x, u -> -u, then u -> u + 60 m/s is
  // impact-plastic-mirror (Al at 60 m/s onto Cu; MODEL.md 2.6). Cell i of one is cell N-1-i of
  // the other. The boundaries differ only where nothing happens before t_end (a free surface at
  // sigma = -1e-12 Pa against a piston moving with the material). Returns the worst difference
  // relative to each field's range over rho, p, s_xx, u and x.
  const std::vector<std::string> sets{"scheme.riemann=" + solver, "scheme.reconstruction=" + reconstruction,
                                      reconstruction == "first-order" ? "scheme.time=euler" : "scheme.time=ssprk3",
                                      "scheme.weights=" + weights};
  const RunResult a = run(test::load_scene("impact-plastic", sets, 200));
  const RunResult b = run(test::load_scene("impact-plastic-mirror", sets, 200));
  EXPECT_EQ(a.steps, b.steps);
  const std::size_t n = a.cells.x.size();
  const double L = 0.05, shift = 60.0;
  double worst = 0.0;
  const auto compare = [&](const std::vector<double>& qa, const std::vector<double>& qb, double sign, double offset) {
    const double scale = std::max(max_abs(qa), max_abs(qb));
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(qb[n - 1 - i] - (offset + sign * qa[i])) / scale);
  };
  compare(a.cells.rho, b.cells.rho, 1.0, 0.0);
  compare(a.cells.p, b.cells.p, 1.0, 0.0);
  compare(a.cells.s, b.cells.s, 1.0, 0.0);
  compare(a.cells.u, b.cells.u, -1.0, shift);
  compare(a.cells.x, b.cells.x, -1.0, L + shift * a.t);
  std::printf("mirror %s %s %s: worst relative difference %.3g\n", solver.c_str(), reconstruction.c_str(), weights.c_str(), worst);
  return worst;
}

TEST_P(Solvers, ImpactPlasticMirrorIsTheMirrorAndGalileanImageAtFirstOrder) {
  // First order: round-off. Measured 2.6e-11 (MHLLCEP), 3.1e-11 (HLLCE) of the ranges; bound 1e-10.
  const double worst = mirror_defect(GetParam(), "first-order");
  RecordProperty("worst_relative", std::to_string(worst));
  EXPECT_LE(worst, 1e-10);
}

TEST_P(Solvers, ImpactPlasticMirrorIsTheMirrorAndGalileanImageWithWeno3) {
  // WENO3 (characteristic variables, SSPRK3): round-off too. Measured 8.3e-11 (MHLLCEP), 8.8e-11
  // (HLLCE) of the ranges at 4e35d3f (an earlier version of the scheme differed by ~1e-6 at the
  // elastic precursors; that is gone). Bound 1e-9: about 10x the measured value, for other
  // compilers and optimisation levels (the checked preset builds at -O1); a real asymmetry shows
  // at 1e-6 or more.
  const double worst = mirror_defect(GetParam(), "weno3");
  RecordProperty("worst_relative", std::to_string(worst));
  EXPECT_LE(worst, 1e-9);
}

TEST_P(Solvers, ImpactPlasticMirrorIsTheMirrorAndGalileanImageWithZ4Weights) {
  // The four-point weights read a second ghost layer at the Cu/Al interface and at both ends; the
  // mirror maps each layer onto the other's. Measured 1.3e-10 (MHLLCEP), 1.7e-10 (HLLCE); same bound
  // as above. Before z4 got its noise floor (reconstruction.hpp) this test failed at 8.7e-7 and
  // 6.6e-3: weights that follow the shape of round-off amplify the two orientations' different
  // rounding (a symmetric Cu/Cu collision was asymmetric by 1e-3 m/s of 30 m/s).
  const double worst = mirror_defect(GetParam(), "weno3", "z4");
  RecordProperty("worst_relative", std::to_string(worst));
  EXPECT_LE(worst, 1e-9);
}

TEST_P(Solvers, ARightFreeSurfaceIsTheMirrorOfALeftOne) {
  // A copper slab at rest, p = 1 GPa, s = -60 MPa (on the compression yield surface), released at a
  // free surface on the left (the exact release of FreeSurface.ReproducesTheExactRelease), and the
  // same slab mirrored: free on the right. x -> L - x, u -> -u maps one run onto the other, and the
  // right surface's node (sigma* = 0, u* from the one-sided problem mirrored: boundaries.hpp) must be
  // the left one's image. Every field to the round-off of its range (p and s to that of the stress
  // scale max |sigma|) magnified by the yield surface: the release fan's cells sit on it, and one
  // within rounding of it is returned or not. Measured worst over the fields at N = 200: 1.6e-9
  // (MHLLCEP, sigma) and 7.8e-10 (HLLCE, sigma); rho and x 1e-11 and 1e-14. Bound 1e-8. An
  // unmirrored right surface moves the wrong way: the release then differs by O(1).
  const std::string solver = GetParam();
  const auto scene = [&](const char* left, const char* right) {
    io::Json doc = io::Json::parse(R"({
      "name": "free-release",
      "materials": {"copper": "copper"},
      "layers": [{"material": "copper", "x": [0, 0.01], "cells": 200,
                  "initial": {"rho": 8960, "u": 0, "p": 1e9, "s_xx": -6e7}}],
      "t_end": 1e-6})");
    doc["boundaries"] = {{"left", {{"type", left}}}, {"right", {{"type", right}}}};
    Scene sc = io::parse_scene(doc);
    sc.options.riemann = parse_choice<RiemannSolverKind>(solver, "solver");
    return sc;
  };
  const RunResult a = run(scene("free", "wall"));
  const RunResult b = run(scene("wall", "free"));
  ASSERT_EQ(a.steps, b.steps);
  ASSERT_LT(a.node_u[0], -10.0);  // the left surface moves left, at ~ -28 m/s
  const double stress = std::max(max_abs(a.cells.sigma), max_abs(b.cells.sigma));
  const auto defect = [&](const char* field, const std::vector<double>& qa, const std::vector<double>& qb, double sign,
                          double offset, double scale) {
    double worst = 0.0;
    for (std::size_t i = 0; i < qa.size(); ++i)
      worst = std::max(worst, std::abs(qb[qa.size() - 1 - i] - (offset + sign * qa[i])) / scale);
    std::printf("free surface mirror %s, %s: worst difference %.3g\n", solver.c_str(), field, worst);
    return worst;
  };
  const auto range = [&](const std::vector<double>& qa, const std::vector<double>& qb) {
    return std::max(max_abs(qa), max_abs(qb));
  };
  EXPECT_LE(defect("rho", a.cells.rho, b.cells.rho, 1.0, 0.0, range(a.cells.rho, b.cells.rho)), 1e-8);
  EXPECT_LE(defect("u", a.cells.u, b.cells.u, -1.0, 0.0, range(a.cells.u, b.cells.u)), 1e-8);
  EXPECT_LE(defect("x", a.cells.x, b.cells.x, -1.0, 0.01, range(a.cells.x, b.cells.x)), 1e-8);
  EXPECT_LE(defect("node u*", a.node_u, b.node_u, -1.0, 0.0, range(a.node_u, b.node_u)), 1e-8);
  EXPECT_LE(defect("sigma", a.cells.sigma, b.cells.sigma, 1.0, 0.0, stress), 1e-8);
  EXPECT_LE(defect("p", a.cells.p, b.cells.p, 1.0, 0.0, stress), 1e-8);
  EXPECT_LE(defect("s_xx", a.cells.s, b.cells.s, 1.0, 0.0, stress), 1e-8);
}

/// The worst difference, relative to each field's range, between `scene` at n cells at t = t_end / 2
/// and at 2n cells at t / 2, cell i of the first matched to cell i + n_0 of the second (n_0: the
/// first layer's cells at n), lengths from the first layer's end doubled. Half of t_end: at t_end the
/// smeared tails of the precursors reach the coarse run's ends at 1e-8 (liu weights, N = 100) and
/// 3e-5 (first order, wilkins-early at N = 400: its flyer is 40 cells) of the ranges.
double self_similarity_defect(const std::string& scene, const std::vector<std::string>& sets, std::size_t n) {
  Scene coarse = test::load_scene(scene, sets, n);
  coarse.t_end *= 0.5;
  Scene fine = test::load_scene(scene, sets, 2 * n);
  fine.t_end = 0.5 * coarse.t_end;
  const std::size_t n0 = coarse.layers.front().cells;
  if (fine.layers.front().cells != 2 * n0) {
    ADD_FAILURE() << scene << ": the layers do not scale exactly from " << n << " to " << 2 * n << " cells";
    return 1.0;
  }
  const double x_interface = coarse.layers.front().x1;
  const RunResult a = run(coarse), b = run(fine);
  EXPECT_EQ(a.steps, b.steps) << scene;
  double worst = 0.0;
  const auto compare = [&](const std::vector<double>& qa, const std::vector<double>& qb, double scale) {
    for (std::size_t i = 0; i < qa.size(); ++i) worst = std::max(worst, std::abs(qb[i + n0] - qa[i]) / scale);
  };
  compare(a.cells.rho, b.cells.rho, max_abs(a.cells.rho));
  compare(a.cells.u, b.cells.u, max_abs(a.cells.u));
  const double stress = max_abs(a.cells.sigma);
  compare(a.cells.p, b.cells.p, stress);
  compare(a.cells.s, b.cells.s, stress);
  std::vector<double> xa(a.cells.x), xb(b.cells.x);
  for (double& x : xa) x -= x_interface;
  for (double& x : xb) x = 2.0 * (x - x_interface);
  compare(xa, xb, coarse.layers.back().x1 - coarse.layers.front().x0);
  return worst;
}

TEST_P(Solvers, ARiemannProblemIsSelfSimilarInCells) {
  // A Riemann problem has no length scale, and the scheme must not bring one: dt is cfl min dx / c
  // (so it halves with dx), and every reconstruction, weight, sensor and ghost reads values and
  // ratios of widths, never a width itself. So the run at 2N cells to t / 2 is the run at N cells
  // to t, cell for cell from the impact plane, in the same number of steps, as long as no wave
  // reaches the coarse run's ends. This is why a captured wave's imprint on the cells it crosses
  // has the same amplitude at every N (solver/MODEL.md 1.8): only the number of steps grows.
  // impact-plastic (Cu at 60 m/s onto Al, two segments and an interface) at N = 100 and 200, and
  // wilkins-early (Al at 800 m/s onto Al, one segment; its strong shock is where the flattening
  // acts) at N = 400 and 800, where its flyer is 40 cells; the default (which flattens there) and
  // the named choices that change what is computed. The only difference is the rounding of the
  // nodes' positions (x0 + i (x1 - x0) / n), carried through the run: measured
  // 1.9e-9 of the ranges with z4 weights on primitive variables (impact-plastic, MHLLCEP), at most
  // 2.5e-11 for the others. Bound 1e-8, 5x the largest; a dimensional constant in a kernel (a
  // sensor on |dsigma/dx|, an absolute width in the weights, a dt cap) changes the step count or
  // the cells at O(1) of its effect, and a wave that reaches the coarse run's end shows at 1e-8
  // to 3e-5 (above).
  const std::string solver = "scheme.riemann=" + std::string(GetParam());
  const std::vector<std::vector<std::string>> configurations{
      {solver},
      {solver, "scheme.flattening=none"},
      {solver, "scheme.weights=liu", "scheme.mesh=uniform"},
      {solver, "scheme.weights=z4", "scheme.variables=primitive"},
      {solver, "scheme.reconstruction=first-order", "scheme.time=euler"}};
  for (const auto& sets : configurations)
    for (const auto& [scene, n] : {std::pair{"impact-plastic", 100}, std::pair{"wilkins-early", 400}}) {
      const double worst = self_similarity_defect(scene, sets, static_cast<std::size_t>(n));
      std::string what = scene;
      for (const auto& s : sets) what += " " + s;
      std::printf("self-similar %s: worst relative difference %.3g\n", what.c_str(), worst);
      EXPECT_LE(worst, 1e-8) << what;
    }
}

INSTANTIATE_TEST_SUITE_P(Scheme, Solvers, ::testing::Values("mhllcep", "hllce"));

}  // namespace
}  // namespace ep1d::scheme
