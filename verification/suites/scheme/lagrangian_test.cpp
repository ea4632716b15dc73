// The operator L of the Lagrangian scheme (scheme/lagrangian.cpp) on its own: what the node
// Riemann problems see at t = 0 for smooth data, before any time step.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <vector>
#include <cmath>
#include <string>
#include <utility>

#include "ep1d/core/strength.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/lagrangian.hpp"
#include "ep1d/scheme/run.hpp"
#include "scheme_test_support.hpp"

namespace ep1d::scheme {
namespace {

/// max over nodes of |sigma* - sigma(x_node)| at t = 0 on the accuracy scene at N cells: the error of
/// the face states the reconstruction hands to the Riemann solver (the data are smooth, so sigma* is
/// the faces' sigma to the faces' own accuracy).
double node_sigma_error(const std::string& variables, std::size_t n) {
  const Scene sc = test::load_scene("accuracy", {"scheme.weights=z4", "scheme.variables=" + variables}, n);
  LagrangianScheme scheme(sc, sc.options);
  scheme.evaluate_nodes();
  const InitialData& init = sc.layers.front().initial;
  double e = 0.0;
  for (std::size_t f = 0; f <= n; ++f) {
    const double x = scheme.mesh().x[f];
    e = std::max(e, std::abs(scheme.node_sigma_left()[f] - init.at(x).sigma()));
  }
  return e;
}

TEST(CellPressure, PrimitiveVariablesReconstructTheAverageOfPAndTheEosOfTheAveragesDoesNot) {
  // scheme.variables=primitive reconstructs p from each cell's average of p (Step 1b, the two-point
  // rule); primitive-eos from the EOS of the cell's averages, which is O(dx^2) off the average. On
  // the accuracy scene's smooth data (Gauss-averaged initial cells, z4 at its ideal weights) the
  // node stress sigma* at t = 0 then converges at third order with the average and at second with
  // the EOS of the averages. Measured max-norm orders between N = 200 and 400: primitive 4.0,
  // primitive-eos 2.0, characteristic 4.0 (the control: it reconstructs the conserved variables,
  // which are exact averages; the two faces' O(dx^3) terms cancel in sigma* here, hence 4). Bounds:
  // the design order less 0.2 (2.8) for the third-order ones; the EOS of the averages must stay
  // below 2.3 (the mechanism the choice exists to show).
  const auto order = [](const char* variables) {
    return std::log2(node_sigma_error(variables, 200) / node_sigma_error(variables, 400));
  };
  const double primitive = order("primitive"), eos = order("primitive-eos"), characteristic = order("characteristic");
  EXPECT_GE(primitive, 2.8);
  EXPECT_GE(characteristic, 2.8);
  EXPECT_LT(eos, 2.3);
  EXPECT_LT(node_sigma_error("primitive", 400), node_sigma_error("primitive-eos", 400));
  RecordProperty("primitive_order", std::to_string(primitive));
  RecordProperty("primitive_eos_order", std::to_string(eos));
  RecordProperty("characteristic_order", std::to_string(characteristic));
}


/// Two metals at rest, p = 0, s = 0, 32 cells each (the test edits the cells' states).
Scene two_metals() {
  return io::parse_scene(io::parse_json_text(R"({"name": "two-metals",
    "materials": {"copper": "copper", "aluminium": "aluminium"},
    "layers": [
      {"material": "copper", "x": [-0.005, 0], "cells": 32, "initial": {"rho": 8930, "u": 0, "p": 0, "s_xx": 0}},
      {"material": "aluminium", "x": [0, 0.005], "cells": 32, "initial": {"rho": 2785, "u": 0, "p": 0, "s_xx": 0}}],
    "boundaries": {"left": {"type": "wall"}, "right": {"type": "wall"}},
    "t_end": 1e-6})", "test scene"));
}

/// Sets cell i of `mesh` to the state (rho, u, e, s), keeping its mass: dx = m / rho (the nodes
/// are rebuilt left to right from x[0]).
void set_cells(Mesh& mesh, const std::function<std::array<double, 4>(std::size_t)>& state) {
  for (std::size_t i = 0; i < mesh.cells(); ++i) {
    const auto [rho, u, e, s] = state(i);
    mesh.x[i + 1] = mesh.x[i] + mesh.mass[i] / rho;
    mesh.momentum[i] = mesh.mass[i] * u;
    mesh.energy[i] = mesh.mass[i] * (e + 0.5 * u * u);
    mesh.s[i] = s;
  }
}

TEST(StableDt, IsTheCflNumberTimesTheSmallestCellCrossingTimeAtTheElasticSoundSpeed) {
  // dt = cfl min_i dx_i / c_i with c the longitudinal elastic sound speed (3.5), bulk and shear
  // together, of each cell's own state. The cells differ in width (density), internal energy, s
  // (pre-stressed inside the yield surface, so (3.5)'s s term counts) and velocity (which does not
  // enter c). The bulk sound speed alone would give a dt ~1.2 times longer (sqrt(1 + (4/3) mu /
  // (rho a0^2)): 1.20 for copper, 1.21 for aluminium), far outside the round-off bound below.
  const Scene sc = two_metals();
  Mesh mesh = build_mesh(sc);
  set_cells(mesh, [&](std::size_t i) {
    const double k = static_cast<double>(i);
    const bool cu = i < 32;
    const double rho0 = cu ? 8930.0 : 2785.0, y = cu ? 6e7 : 2e8;  // 2 Y0 / 3
    return std::array<double, 4>{rho0 * (1.0 + 0.02 * std::sin(0.7 * k)), 40.0 * std::cos(0.3 * k),
                                 2e4 * (1.0 + std::sin(1.3 * k)), 0.9 * y * std::sin(0.5 * k)};
  });
  for (const double cfl : {0.3, 0.6}) {
    Options o = sc.options;
    o.cfl = cfl;
    const LagrangianScheme scheme(sc.materials, mesh, sc.left, sc.right, o);
    double expected = std::numeric_limits<double>::infinity();
    std::size_t argmin = 0;
    for (std::size_t i = 0; i < mesh.cells(); ++i) {
      const State w = scheme.cell_state(i);
      const double c2 = with_medium(sc.materials[mesh.material[i]],
                                    [&](const auto& m) { return elastic_sound_speed2(m, w); });
      if (mesh.dx(i) / std::sqrt(c2) < expected) {
        expected = mesh.dx(i) / std::sqrt(c2);
        argmin = i;
      }
    }
    expected *= cfl;
    // Round-off: the same quantities in another order (a few ulps of dx / c).
    EXPECT_NEAR(scheme.stable_dt(0, 0.0), expected, 1e-13 * expected) << "cfl " << cfl << ", cell " << argmin;
  }
}

/// One SSPRK3 step of a uniform compression (sign -1) or extension (+1) u = -sign a x of copper,
/// every cell's s started delta inside the yield surface on the loading side, with delta half of
/// one Euler stage's elastic increment. Returns s of the middle cells after the step.
std::vector<double> homogeneous_step_s(double sign, double& s_yield) {
  Scene sc = io::parse_scene(io::parse_json_text(R"({"name": "homogeneous",
    "materials": {"copper": "copper"},
    "layers": [{"material": "copper", "x": [-0.005, 0.005], "cells": 64, "initial": {"rho": 8930, "u": 0, "p": 0, "s_xx": 0}}],
    "boundaries": {"left": {"type": "piston", "u": 0}, "right": {"type": "piston", "u": 0}},
    "t_end": 1e-6})", "test scene"));
  const Material& cu = sc.materials[0];
  s_yield = 2.0 * cu.yield_strength() / 3.0;
  Mesh mesh = build_mesh(sc);
  const double dt0 = LagrangianScheme(sc.materials, mesh, sc.left, sc.right, sc.options).stable_dt(0, 0.0);
  // a dt of 1e-6 strain: a = 1e-6 / dt; one Euler stage changes s by -(4/3) mu (du/dx) dt
  const double a = sign * 1e-6 / dt0, stage_ds = (4.0 / 3.0) * cu.shear_modulus() * a * dt0;
  const double s0 = -sign * s_yield + 0.5 * stage_ds;  // |stage_ds| / 2 inside, on the loading side
  set_cells(mesh, [&](std::size_t) { return std::array<double, 4>{8930.0, 0.0, 0.0, s0}; });
  for (std::size_t i = 0; i < mesh.cells(); ++i) mesh.momentum[i] = -mesh.mass[i] * a * 0.5 * (mesh.x[i] + mesh.x[i + 1]);
  for (std::size_t i = 0; i < mesh.cells(); ++i) mesh.energy[i] = 0.5 * mesh.momentum[i] * mesh.momentum[i] / mesh.mass[i];
  sc.left.u = -a * mesh.x.front();
  sc.right.u = -a * mesh.x.back();
  LagrangianScheme scheme(sc.materials, mesh, sc.left, sc.right, sc.options);
  scheme.step(dt0);
  // the boundaries' influence travels ~3 cells per stage: cells 16 .. 47 see the uniform field only
  return {scheme.mesh().s.begin() + 16, scheme.mesh().s.begin() + 48};
}

TEST(RadialReturn, AppliesToEachStagesResultNotInsideTheShuOsherSum) {
  // (3.40) after each of (4.19)-(4.21). With every Euler stage taking s 2 delta further and s^0
  // delta inside: stage 1 returns to the yield value; stage 2, 3/4 s^0 + 1/4 (yield + 2 delta), is
  // delta / 4 inside; stage 3, 1/3 s^0 + 2/3 (s^(2) + 2 delta), is 5 delta / 6 beyond, and returns.
  // So the step ends on the yield surface. A return inside the sum (of the Euler update alone,
  // before the weights) ends at 1/3 s^0 + 2/3 yield, delta / 3 inside (1.7e-4 of the yield value).
  for (const double sign : {+1.0, -1.0}) {
    double s_yield = 0.0;
    for (const double s : homogeneous_step_s(sign, s_yield)) {
      // the return clamps to the yield value exactly; the face Riemann problems of the uniform
      // field add round-off to u* (a few ulps of a dx), far inside delta / 3
      EXPECT_NEAR(s, -sign * s_yield, 1e-9 * s_yield) << (sign > 0 ? "compression" : "extension");
    }
  }
}


/// The final mesh of `scene` at n cells with the flattening set to `f`.
Mesh final_mesh(const std::string& scene, std::size_t n, const std::string& f) {
  const Scene sc = test::load_scene(scene, {"scheme.flattening=" + f}, n);
  return run(sc).mesh;
}

TEST(ShockFlattening, ThePapersWeakShockScenesAndSmoothDataRunBitForBitAsWithout) {
  // MODEL.md 4.1: the sensor's onset (a strain jump of 0.01 over two cells) is above every
  // compression of the paper's scenes (copper and aluminium at 20-100 m/s) and of the smooth
  // accuracy scene from N = 100 on, so f = 0 in every cell at every stage and the faces are the
  // unflattened ones exactly.
  for (const auto& [scene, n] : {std::pair{"piston", 400}, std::pair{"impact-plastic", 400}, std::pair{"impact-elastic", 400},
                                 std::pair{"accuracy", 400}, std::pair{"accuracy", 100}}) {
    const auto cells = static_cast<std::size_t>(n);
    const Mesh a = final_mesh(scene, cells, "strong-shocks"), b = final_mesh(scene, cells, "none");
    EXPECT_EQ(a.x, b.x) << scene << " N = " << n;
    EXPECT_EQ(a.momentum, b.momentum) << scene << " N = " << n;
    EXPECT_EQ(a.energy, b.energy) << scene << " N = " << n;
    EXPECT_EQ(a.s, b.s) << scene << " N = " << n;
  }
  // At N = 50 the accuracy scene's 10 % wave changes its strain by more than 0.01 over two cells
  // in its compressions, and the sensor cannot tell that from a shock: the limit of the claim above
  // (the smooth orders' first level, table51_test.cpp).
  const Mesh a = final_mesh("accuracy", 50, "strong-shocks"), b = final_mesh("accuracy", 50, "none");
  EXPECT_NE(a.momentum, b.momentum);
}

TEST(ShockFlattening, ActsOnTheStrongShocksOfThe800MsImpact) {
  // wilkins-early: aluminium on aluminium at 800 m/s, a plastic shock of strain jump ~0.06 in each
  // plate, beyond the sensor's full 0.02: the flattening acts there. What it buys (the plastic zone
  // behind strong shocks on the yield surface) is the scene families' to show (families.impacts.fast
  // and .full, against their criteria); here, that it is not silently off.
  const Mesh a = final_mesh("wilkins-early", 800, "strong-shocks"), b = final_mesh("wilkins-early", 800, "none");
  EXPECT_NE(a.s, b.s);
}

}  // namespace
}  // namespace ep1d::scheme
