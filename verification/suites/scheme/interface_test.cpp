// Material interfaces in the scheme (paper section 4.1.3): the contact conditions (3.18) — u and
// sigma continuous — and the star states either side of the contact, against the exact solver; and
// the ghost cells (4.17)-(4.18), which must continue sigma and u of the other material across the
// interface.
//
// Why two kinds of test. In a Riemann scene the contact settles into equilibrium within a few steps
// (u and sigma equal in the cells either side). There the ghost (4.17)-(4.18) differs from the own
// cell only in u, so a ghost that wrongly keeps the own s_xx (hence the own sigma) is the same ghost,
// and the interface Riemann solver returns u* = u, sigma* = sigma whatever its wave speeds. The star
// states are then set by the conservation form of the scheme: they catch a stencil that crosses the
// interface or a node that breaks the contact conditions, not a mis-composed ghost (measured: a ghost
// that keeps the own s_xx scales the errors below by 0.17 ... 3.4 and leaves all within their bounds
// but one, the noisy gas-drives-copper node with liu weights, 4.0e-2 against 3e-2). The ghost matters
// when sigma and u vary across the interface: a smooth wave crossing it (InterfaceTransparency).
//
// Errors are relative to the problem's scales: u to du = max over the sides |u_ahead - u*|, p, s_xx
// and sigma to dsig = max over the sides |sigma_ahead - sigma*| (the jumps the waves carry), rho to
// the exact star density.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/core/strength.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/lagrangian.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d_test.hpp"
#include "scheme_test_support.hpp"

namespace ep1d::scheme {
namespace {

// ---- Star states either side of the contact, against the exact solution -------------------------

/// Bounds of one scene (the same for liu and z4 weights without the flattening, and for the default
/// z-hybrid weights with it; each is 2-3 x the largest measured value at N = 400, quoted in
/// kInterfaceScenes).
struct StarBounds {
  double node;     ///< u*, sigma* at the interface node
  double contact;  ///< u, sigma of the two cells either side of the contact
  double rho;      ///< plateau density
  double u;        ///< plateau velocity
  double stress;   ///< plateau p, s_xx, sigma
};

struct InterfaceScene {
  const char* scene;
  const char* weights;
  const char* flattening;
  /// Plateau cells: at least `wave_cells` cell widths inside the exact innermost wave (x_event + tail t),
  /// and at least 3 cells from the contact (the contact cells keep the impact's start-up error in rho,
  /// p, e, since a Lagrangian cell exchanges no mass: impact-plastic, z4, rho error 2.9e-5 next to the
  /// contact, at most 7.6e-6 from 3 cells on).
  double wave_cells;
  StarBounds bounds;
};

void PrintTo(const InterfaceScene& c, std::ostream* os) { *os << c.scene << " " << c.weights << " " << c.flattening; }

// Measured at N = 400 (node; contact cells; plateau rho, u, stress), liu / z4:
//   impact-plastic (and its mirror, the same numbers mirrored):
//     8.3e-4 / 1.2e-4; 8.3e-4 / 1.2e-4; 3.7e-5 / 7.6e-6; 1.8e-3 / 6.1e-4; 6.4e-3 / 1.8e-3
//   impact-elastic:
//     2.7e-6 / 1.2e-5; 2.8e-6 / 1.2e-5; 6.3e-5 / 7.7e-6; 5.9e-3 / 3.8e-4; 6.8e-3 / 9.0e-4
//   overdriven-cu-al:
//     1.8e-4 / 1.3e-3; 5.7e-4 / 1.5e-3; 6.3e-4 / 9.7e-4; 6.7e-4 / 3.8e-4; 1.1e-3 / 4.1e-3
//   gas-drives-copper (20 cells from the waves: behind the gas's weak fan the liu weights leave noise
//   of 7 % of the 2.4 m/s velocity jump over the whole gas plateau, and z4 an oscillation that
//   decays over ~20 cells):
//     1.2e-2 / 1.7e-6; 8.7e-2 / 3.5e-6; 1.4e-5 / 1.4e-6; 6.9e-2 / 7.0e-3; 2.7e-3 / 1.6e-5
//   (with the default cell-width coefficients (CONVENTIONS.md) the liu node error is 7.1e-2:
//   the same noise, which the linear weights of the cell widths spread differently; its bound is
//   1e-1 and z4's, 1.7e-6, keeps the scene's test of the node)
// With the default (z-hybrid weights, flattening at strong shocks) the paper's scenes and
// gas-drives-copper are within the same bounds (impact-plastic: 8.3e-5; 8.3e-5; 1.3e-5; 1.3e-3;
// 2.6e-3; impact-elastic: 1.8e-5; 1.8e-5; 2.2e-5; 2.0e-3; 2.4e-3; gas-drives-copper: 2.5e-6;
// 2.8e-6; 2.9e-7; 1.4e-3; 2.5e-5). At the overdriven Cu/Al contact the flattening makes the
// start-up of the two strong shocks first order, and first order leaves the larger start-up error
// in the density of the cells next to the contact (an entropy error of the contact family, fixed in
// its cells like wall heating: MODEL.md 1.8), so the node and contact cells are better and rho
// worse. With flattening, z-hybrid / z4 / liu:
//   overdriven-cu-al: 4.1e-5 / 5.9e-5 / 1.2e-4; 1.1e-4 / 2.6e-4 / 4.5e-4; 7.7e-3 / 7.7e-3 / 7.7e-3;
//     1.7e-3 / 8.4e-4 / 6.5e-4; 4.4e-3 / 2.3e-3 / 1.4e-3
//   (in rho, the 2nd and 16th cells right of the contact: first-order Godunov 1.5e-2 and 1.2e-3,
//   the flattened default 1.7e-2 and 1.9e-3, without flattening 7.4e-3 and 1.5e-4).
// A reconstruction whose stencil crosses the interface (the real neighbour instead of the ghost)
// gives contact-cell errors of 0.97 (impact-plastic, z4), 0.57 (impact-elastic, z4), 7.5e-5
// (impact-elastic, liu), 0.14 (overdriven-cu-al, z4).
constexpr StarBounds kImpactPlastic{2e-3, 2e-3, 1e-4, 5e-3, 2e-2};
constexpr StarBounds kImpactElastic{3e-5, 3e-5, 2e-4, 2e-2, 2e-2};
constexpr StarBounds kOverdriven{3e-3, 4e-3, 3e-3, 2e-3, 1e-2};
constexpr StarBounds kOverdrivenFlattened{3e-4, 1e-3, 2e-2, 4e-3, 1e-2};
constexpr StarBounds kGasDrivesCopper{1e-1, 2e-1, 4e-5, 2e-1, 8e-3};

const InterfaceScene kInterfaceScenes[] = {
    {"impact-plastic", "liu", "none", 8, kImpactPlastic},
    {"impact-plastic", "z4", "none", 8, kImpactPlastic},
    {"impact-plastic-mirror", "liu", "none", 8, kImpactPlastic},
    {"impact-plastic-mirror", "z4", "none", 8, kImpactPlastic},
    {"impact-elastic", "liu", "none", 8, kImpactElastic},
    {"impact-elastic", "z4", "none", 8, kImpactElastic},
    {"hard/overdriven-cu-al", "liu", "none", 8, kOverdriven},
    {"hard/overdriven-cu-al", "z4", "none", 8, kOverdriven},
    {"hard/gas-drives-copper", "liu", "none", 20, kGasDrivesCopper},
    {"hard/gas-drives-copper", "z4", "none", 20, kGasDrivesCopper},
    {"impact-plastic", "z-hybrid", "strong-shocks", 8, kImpactPlastic},
    {"impact-plastic-mirror", "z-hybrid", "strong-shocks", 8, kImpactPlastic},
    {"impact-elastic", "z-hybrid", "strong-shocks", 8, kImpactElastic},
    {"hard/overdriven-cu-al", "z-hybrid", "strong-shocks", 8, kOverdrivenFlattened},
    {"hard/overdriven-cu-al", "z4", "strong-shocks", 8, kOverdrivenFlattened},
    {"hard/overdriven-cu-al", "liu", "strong-shocks", 8, kOverdrivenFlattened},
    {"hard/gas-drives-copper", "z-hybrid", "strong-shocks", 20, kGasDrivesCopper},
};

class InterfaceStarStates : public ::testing::TestWithParam<InterfaceScene> {};

TEST_P(InterfaceStarStates, MatchTheExactSolutionOnBothSidesOfTheContact) {
  const InterfaceScene& c = GetParam();
  const StarBounds& b = c.bounds;
  const Scene sc = test::load_scene(
      c.scene, {std::string("scheme.weights=") + c.weights, std::string("scheme.flattening=") + c.flattening}, 400);
  ASSERT_EQ(sc.options.riemann, RiemannSolverKind::mhllcep);
  const harness::ExactReference ref = harness::exact_reference(sc);
  const exact::ExactSolution& ex = ref.solution;
  const RunResult r = run(sc);
  const CellData& cells = r.cells;
  ASSERT_EQ(r.mesh.segments.size(), 2u);
  const std::size_t f = r.mesh.segments[0].end;  // the interface node: cells f - 1 | f
  const double t = r.t;

  const ThermoState ahead_l = ex.model(exact::Side::left).ahead, ahead_r = ex.model(exact::Side::right).ahead;
  const double du = std::max(std::abs(ahead_l.u - ex.u_star), std::abs(ahead_r.u - ex.u_star));
  const double dsig = std::max(std::abs(ahead_l.sigma() - ex.sigma_star), std::abs(ahead_r.sigma() - ex.sigma_star));
  const auto u_err = [&](double u) { return std::abs(u - ex.u_star) / du; };
  const auto sigma_err = [&](double s) { return std::abs(s - ex.sigma_star) / dsig; };

  // (i) The contact conditions (3.18). MHLLCEP has one sigma* per node, which both cells take: at
  // every node sigma on the left equals sigma on the right, exactly (else momentum is not conserved).
  for (std::size_t k = 0; k < r.node_sigma_left.size(); ++k)
    ASSERT_EQ(r.node_sigma_left[k], r.node_sigma_right[k]) << "node " << k;
  const double node = std::max(u_err(r.node_u[f]), sigma_err(r.node_sigma_left[f]));
  double contact = 0.0;
  for (std::size_t i = f - 2; i < f + 2; ++i) contact = std::max({contact, u_err(cells.u[i]), sigma_err(cells.sigma[i])});
  EXPECT_LE(node, b.node) << "u* = " << r.node_u[f] << ", sigma* = " << r.node_sigma_left[f] << "; exact "
                          << ex.u_star << ", " << ex.sigma_star;
  EXPECT_LE(contact, b.contact);

  // (ii) The star plateaus: left of the contact the exact left_star, right of it right_star.
  const double x_wave_l = ref.x_event + ex.left_waves().back().tail * t;    // innermost left wave
  const double x_wave_r = ref.x_event + ex.right_waves().front().tail * t;  // innermost right wave
  constexpr std::size_t kContactCells = 3;
  double worst[2][5] = {};
  std::size_t count[2] = {0, 0};
  for (std::size_t i = 0; i < cells.x.size(); ++i) {
    const double reach = c.wave_cells * cells.dx[i];
    const bool left = i + kContactCells < f && cells.x[i] - reach > x_wave_l;
    const bool right = i >= f + kContactCells && cells.x[i] + reach < x_wave_r;
    if (!left && !right) continue;
    const ThermoState& st = left ? ex.left_star : ex.right_star;
    const double q[5] = {cells.rho[i], cells.u[i], cells.p[i], cells.s[i], cells.sigma[i]};
    const double qs[5] = {st.rho, st.u, st.p, st.s, st.sigma()};
    const double scale[5] = {st.rho, du, dsig, dsig, dsig};
    const int side = left ? 0 : 1;
    ++count[side];
    for (int k = 0; k < 5; ++k) worst[side][k] = std::max(worst[side][k], std::abs(q[k] - qs[k]) / scale[k]);
  }
  std::printf("%s %s: node %.2e, contact cells %.2e; plateau (rho u p s sigma) left %.2e %.2e %.2e %.2e %.2e (%zu cells), "
              "right %.2e %.2e %.2e %.2e %.2e (%zu cells)\n",
              c.scene, c.weights, node, contact, worst[0][0], worst[0][1], worst[0][2], worst[0][3], worst[0][4], count[0],
              worst[1][0], worst[1][1], worst[1][2], worst[1][3], worst[1][4], count[1]);
  static const char* const kNames[5] = {"rho", "u", "p", "s_xx", "sigma"};
  for (int side = 0; side < 2; ++side) {
    const char* name = side == 0 ? "left" : "right";
    ASSERT_GE(count[side], 10u) << name << " plateau";  // not an empty check
    EXPECT_LE(worst[side][0], b.rho) << name << " " << kNames[0];
    EXPECT_LE(worst[side][1], b.u) << name << " " << kNames[1];
    for (int k = 2; k < 5; ++k) EXPECT_LE(worst[side][k], b.stress) << name << " " << kNames[k];
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, InterfaceStarStates, ::testing::ValuesIn(kInterfaceScenes),
                         [](const ::testing::TestParamInfo<InterfaceScene>& i) {
                           std::string n = std::string(i.param.scene) + "_" + i.param.weights;
                           if (std::string_view(i.param.flattening) != "none") n += std::string("_") + i.param.flattening;
                           for (char& ch : n)
                             if (ch == '-' || ch == '/') ch = '_';
                           return n;
                         });

// ---- A smooth wave through an interface between acoustically identical media --------------------
//
// Two materials that are different to the marker (4.16) but physically the same for the wave, so the
// run takes the interface path — two segments, ghosts (4.17)-(4.18), the two-material Riemann
// problem — while the physical solution is that of one material. A right-going Gaussian pulse
// (u = c eps phi, rho = rho0 (1 + eps phi), eps = 4e-4, half-width 1 mm = 20 cells, isentropic to
// O(eps^3)) starts 4 mm left of the interface and ends 4 mm right of it; the run must equal the
// single-material run on the same mesh. With sigma varying across the interface, a ghost that does
// not continue the other side's sigma and u flattens the acoustic fields at the interface (a
// first-order face there), which the difference shows.

struct TransparencyCase {
  const char* name;
  const char* weights;
  bool solid;  ///< copper | copper with a higher yield strength; else an ideal gas | a stiffened gas with p_inf = 0
};

void PrintTo(const TransparencyCase& c, std::ostream* os) { *os << c.name; }

const TransparencyCase kTransparencyCases[] = {
    {"copper_liu", "liu", true}, {"copper_z4", "z4", true}, {"gas_liu", "liu", false}, {"gas_z4", "z4", false}};

class InterfaceTransparency : public ::testing::TestWithParam<TransparencyCase> {};

TEST_P(InterfaceTransparency, ASmoothPulseCrossesAsIfThereWereNoInterface) {
  // Copper: copper | a copper of yield strength 3e8 Pa (the same EOS and shear modulus; the pulse
  // keeps |s_xx| <= 2.4e7 Pa, below both yield surfaces, 2 Y0 / 3 >= 6e7 Pa); e = 0 (the cold curve),
  // s_xx from (3.26). Gas: an ideal gas | a stiffened gas with p_inf = 0, both gamma = 1.4 (the same
  // EOS in a different form); p = p0 (rho / rho0)^gamma, rho0 = 1, p0 = 1e5 Pa; this exercises the
  // fluid ghost (s = 0, p' = -sigma_other).
  //
  // Measured max |difference| in u / (c eps) and sigma / (rho0 c^2 eps) at N = 400: copper 1.2e-8
  // (liu), 1.3e-8 (z4), gas 3.9e-9 (liu), 9.6e-9 (z4). For copper at N = 200: 9e-8, 2.6e-7: it falls
  // as N^-3 (the ghost's rho and p are the own cell's, a non-acoustic stand-in that reaches u and
  // sigma only through the state dependence of the characteristic basis). Bound 1e-6. A solid ghost
  // that keeps the own cell's s_xx (its sigma the own one) gives 1.2e-3 (liu) / 7.7e-3 (z4), one that
  // keeps the own u the same; a fluid ghost that keeps the own p gives 1.2e-3 / 7.4e-3.
  const TransparencyCase& tc = GetParam();
  const io::Json doc = io::Json::parse(tc.solid ? R"({"name": "transparent-interface",
    "materials": {"copper": "copper",
      "copper-strong": {"eos": {"type": "mie-gruneisen", "rho0": 8930, "a0": 3940, "gamma0": 2, "s": 1.49},
                        "shear_modulus": 4.5e10, "yield_strength": 3e8}},
    "layers": [
      {"material": "copper", "x": [0, 0.01], "cells": 200, "initial": {"rho": 8930, "u": 0, "p": 0, "s_xx": 0}},
      {"material": "copper-strong", "x": [0.01, 0.02], "cells": 200, "initial": {"rho": 8930, "u": 0, "p": 0, "s_xx": 0}}],
    "boundaries": {"left": {"type": "wall"}, "right": {"type": "wall"}},
    "t_end": 1.7e-6})"
                                                : R"({"name": "transparent-interface",
    "materials": {"ideal": {"eos": {"type": "ideal-gas", "gamma": 1.4}},
                  "stiffened": {"eos": {"type": "stiffened-gas", "gamma": 1.4, "p_inf": 0}}},
    "layers": [
      {"material": "ideal", "x": [0, 0.01], "cells": 200, "initial": {"rho": 1, "u": 0, "p": 1e5, "s_xx": 0}},
      {"material": "stiffened", "x": [0.01, 0.02], "cells": 200, "initial": {"rho": 1, "u": 0, "p": 1e5, "s_xx": 0}}],
    "boundaries": {"left": {"type": "wall"}, "right": {"type": "wall"}},
    "t_end": 2.14e-5})");
  Scene sc = io::parse_scene(doc);
  sc.options.weights = parse_choice<WenoWeights>(tc.weights, "weights");
  const Material& m0 = sc.materials[0];
  const double gamma = 1.4, mu = tc.solid ? 4.5e10 : 0.0;
  const double rho0 = tc.solid ? 8930.0 : 1.0, p0 = tc.solid ? 0.0 : 1e5;
  const double c = tc.solid ? std::sqrt(3940.0 * 3940.0 + (4.0 / 3.0) * mu / rho0)  // elastic c at rho0, p = 0
                            : std::sqrt(gamma * p0 / rho0);
  const double eps = 4e-4, x0 = 0.006, width = 1e-3;
  Mesh two = build_mesh(sc);
  for (std::size_t i = 0; i < two.cells(); ++i) {
    const double phi = std::exp(-std::pow((0.5 * (two.x[i] + two.x[i + 1]) - x0) / width, 2));
    const double rho = rho0 * (1.0 + eps * phi), u = c * eps * phi, m = rho * two.dx(i);
    const double e = tc.solid ? 0.0 : internal_energy(m0.eos, rho, p0 * std::pow(rho / rho0, gamma));
    two.mass[i] = m;
    two.momentum[i] = m * u;
    two.energy[i] = m * (e + 0.5 * u * u);
    two.s[i] = tc.solid ? elastic_deviator(0.0, rho0, rho, mu) : 0.0;
  }
  Mesh one = two;
  std::fill(one.material.begin(), one.material.end(), 0u);
  rebuild_segments(one);
  LagrangianScheme split(sc.materials, two, sc.left, sc.right, sc.options);
  LagrangianScheme whole(sc.materials, one, sc.left, sc.right, sc.options);
  ASSERT_EQ(split.mesh().segments.size(), 2u);
  ASSERT_EQ(whole.mesh().segments.size(), 1u);
  double t = 0.0;
  for (std::size_t k = 0; t < sc.t_end; ++k) {
    const double dt = std::min(whole.stable_dt(k, t), sc.t_end - t);
    split.step(dt);
    whole.step(dt);
    t += dt;
  }
  const CellData a = cell_data(split), b = cell_data(whole);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.u.size(); ++i)
    worst = std::max({worst, std::abs(a.u[i] - b.u[i]) / (c * eps), std::abs(a.sigma[i] - b.sigma[i]) / (rho0 * c * c * eps)});
  // The pulse has crossed: its peak is in the second material, about 4 mm past the interface.
  const auto peak = static_cast<std::size_t>(std::max_element(a.u.begin(), a.u.end()) - a.u.begin());
  EXPECT_EQ(a.material[peak], 1u);
  EXPECT_GT(a.x[peak], 0.013);
  EXPECT_GT(a.u[peak], 0.9 * c * eps);
  if (tc.solid) {
    double s_max = 0.0;
    for (double s : b.s) s_max = std::max(s_max, std::abs(s));
    EXPECT_LT(s_max, 2.0 * 9e7 / 3.0);  // elastic throughout, as the equivalence needs
  }
  std::printf("transparent interface, %s: max difference %.2e of the pulse amplitude\n", tc.name, worst);
  EXPECT_LE(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Media, InterfaceTransparency, ::testing::ValuesIn(kTransparencyCases),
                         [](const ::testing::TestParamInfo<TransparencyCase>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace ep1d::scheme
