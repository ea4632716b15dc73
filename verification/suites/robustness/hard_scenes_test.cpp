// The hard scenes (verification/scenes/hard/*.json) through the Lagrangian scheme
// (MHLLCEP, characteristic WENO3, SSPRK3 unless a scene says otherwise). Each either runs stably
// - reaches t_end, every value finite, density and cell size positive, mass exact, momentum and
// energy to round-off net of the boundary ledger - and agrees with the exact solution where there
// is one (bounded L1_rel and overshoot, harness/stability.hpp), or stops with the documented
// blow-up diagnostic (PhysicsError: "blow-up in cell I (...) at step K, t = T: ...").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/harness/stability.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d_test.hpp"
#include "robustness_support.hpp"

namespace ep1d {
namespace {

using harness::StabilityOutcome;

void print(const StabilityOutcome& o) {
  std::printf("%s N=%zu: %s steps %zu wall %.2f s; min rho %.6g min dx %.3g; defects mass %.1e mom %.1e energy %.1e\n",
              o.scene.c_str(), o.cells, o.reached_t_end ? "t_end" : o.diagnostic.c_str(), o.steps, o.wall_s, o.min_rho,
              o.min_dx, o.mass_defect_rel, o.momentum_defect_rel, o.energy_defect_rel);
  if (o.has_exact) {
    const char* names[] = {"rho", "u", "p", "s_xx", "sigma"};
    for (int k = 0; k < 5; ++k)
      std::printf("  %-5s L1_rel %.3e overshoot %.4f\n", names[k], o.l1_rel[k], o.overshoot[k]);
  }
}

/// What every run that reaches t_end must satisfy.
void expect_stable(const StabilityOutcome& o) {
  ASSERT_TRUE(o.reached_t_end) << o.diagnostic;
  EXPECT_TRUE(o.all_finite);
  EXPECT_GT(o.min_rho, 0.0);
  EXPECT_GT(o.min_dx, 0.0);
  // Mass: cell masses are never written, the sums are the same sum.
  EXPECT_EQ(o.mass_defect_rel, 0.0);
  // Momentum and energy: round-off, growing like eps * steps; measured <= 6e-14 on the N = 400
  // scenes (<= 1300 steps) and 3.0e-13 on the long Wilkins run (5442 steps). 1e-12 as in
  // verification/suites/scheme/conservation_test.cpp: a missing boundary term of one step is ~1e-3.
  EXPECT_LE(std::abs(o.momentum_defect_rel), 1e-12);
  EXPECT_LE(std::abs(o.energy_defect_rel), 1e-12);
}

struct Case {
  const char* scene;
  std::vector<std::string> sets;
  /// Measured at N = 400 (the scenes' own counts) with the default scheme (z-hybrid weights,
  /// cell-width coefficients clipped at the width ratio 1.2, flattening at strong shocks,
  /// average-rate stress update) and the case's overrides, rho, u, p, s_xx, sigma (NaN: the
  /// field is not checked - s_xx in a fluid). The bounds are 1.5x these, with floors of 1e-4
  /// (L1_rel) and 2e-3 (overshoot, 0.2 % of the jump): room for round-off-level changes of the
  /// kernels (FMA, summation order) that move a shock by a fraction of a cell, while a lost order of
  /// accuracy or an oscillating shock fails by far more (a first-order run of a scene with smooth
  /// parts or weak waves has 2-4x the L1_rel; an unlimited shock overshoots by 10-30 %).
  std::array<double, 5> l1_measured;
  std::array<double, 5> overshoot_measured;
};
constexpr double kNA = std::numeric_limits<double>::quiet_NaN();

class HardScene : public ::testing::TestWithParam<Case> {};

TEST_P(HardScene, RunsStablyAndAgreesWithTheExactSolution) {
  const Case& c = GetParam();
  const std::vector<std::string>& sets = c.sets;
  scheme::Scene sc = io::load_scene(test::hard_scene_path(c.scene), sets);
  const StabilityOutcome o = harness::assess_stability(sc);
  print(o);
  expect_stable(o);
  ASSERT_TRUE(o.has_exact);
  const char* names[] = {"rho", "u", "p", "s_xx", "sigma"};
  for (std::size_t k = 0; k < 5; ++k) {
    if (std::isnan(c.l1_measured[k])) continue;
    EXPECT_LE(o.l1_rel[k], std::max(1.5 * c.l1_measured[k], 1e-4)) << names[k] << " L1_rel";
    EXPECT_LE(o.overshoot[k], std::max(1.5 * c.overshoot_measured[k], 2e-3)) << names[k] << " overshoot";
  }
  RecordProperty("max_overshoot", std::to_string(o.max_overshoot()));
  RecordProperty("max_l1_rel", std::to_string(o.max_l1_rel()));
}

/// The scene, then each override's value ("none" as no_<option>): toro_2_primitive,
/// overdriven_al_al_no_flattening.
std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.scene;
  for (const std::string& set : info.param.sets) {
    const std::size_t dot = set.find('.');
    const std::size_t eq = set.find('=');
    const std::string key = set.substr(dot + 1, eq - dot - 1);
    const std::string value = set.substr(eq + 1);
    n += value == "none" ? "_no_" + key : "_" + value;
  }
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, HardScene,
    ::testing::Values(
        // Overdriven impacts: one shock each way (the plastic shock outruns the precursor). Every
        // wave is a strong shock, which the default flattens to first order (MODEL.md 4.1), so its
        // L1 errors are those of first-order faces under TVD-RK3 (measured 0.93-0.97x them, s_xx
        // 0.72-0.77x), 1.0-1.5x first-order Godunov's with forward Euler (whose time error cancels
        // part of the upwind dissipation at CFL 0.5, TVD-RK3's does not) and 2.1-3.1x WENO3's
        // without flattening. The unflattened and first-order cases keep the test of WENO3 and of
        // the first-order path on these shocks.
        Case{"overdriven-al-al", {}, {1.639e-02, 6.569e-03, 1.255e-02, 5.000e-02, 1.274e-02}, {0.0000, 0.0000, 0.0004, 0.0000, 0.0002}},
        Case{"overdriven-cu-al", {}, {2.323e-03, 7.095e-03, 1.399e-02, 3.343e-02, 1.416e-02}, {0.0000, 0.0000, 0.0004, 0.0000, 0.0002}},
        Case{"overdriven-al-al", {"scheme.flattening=none"}, {5.443e-03, 2.188e-03, 3.997e-03, 2.244e-02, 4.108e-03}, {0.0001, 0.0000, 0.0001, 0.0000, 0.0001}},
        Case{"overdriven-cu-al", {"scheme.flattening=none"}, {7.484e-04, 2.279e-03, 4.582e-03, 1.574e-02, 4.676e-03}, {0.0000, 0.0000, 0.0001, 0.0000, 0.0001}},
        Case{"overdriven-al-al", {"scheme.reconstruction=first-order", "scheme.time=euler"}, {1.114e-02, 4.494e-03, 8.415e-03, 4.503e-02, 8.625e-03}, {0.0000, 0.0000, 0.0002, 0.0000, 0.0002}},
        Case{"overdriven-cu-al", {"scheme.reconstruction=first-order", "scheme.time=euler"}, {1.868e-03, 5.307e-03, 1.082e-02, 3.433e-02, 1.102e-02}, {0.0000, 0.0000, 0.0003, 0.0000, 0.0002}},
        // Strong release: elastic precursors and plastic fans into ~4 GPa tension.
        Case{"separation-cu", {}, {7.759e-03, 3.780e-03, 7.549e-03, 1.454e-02, 7.645e-03}, {0.0230, 0.0000, 0.0027, 0.0000, 0.0000}},
        // Fluid limit: the piston without strength (no post-shock overshoot with the default weights).
        Case{"fluid-piston", {}, {5.651e-03, 5.613e-03, 5.612e-03, kNA, 5.612e-03}, {0.0000, 0.0000, 0.0000, kNA, 0.0000}},
        Case{"sod", {}, {1.915e-03, 3.353e-03, 1.757e-03, kNA, 1.757e-03}, {0.0000, 0.0005, 0.0000, kNA, 0.0000}},
        Case{"toro-1", {}, {1.921e-03, 3.382e-03, 1.761e-03, kNA, 1.761e-03}, {0.0000, 0.0005, 0.0000, kNA, 0.0000}},
        // Toro 2 (the 123 problem): with characteristic WENO3 some reconstructed face states of the
        // near-vacuum centre have c^2 <= 0; those nodes fall back to the cell averages
        // (retry_node_first_order in scheme/lagrangian.cpp).
        Case{"toro-2", {}, {3.626e-03, 1.831e-02, 3.854e-03, kNA, 3.854e-03}, {0.0024, 0.0000, 0.0000, kNA, 0.0000}},
        Case{"toro-2", {"scheme.variables=primitive"}, {3.402e-03, 1.284e-02, 6.061e-03, kNA, 6.061e-03}, {0.0000, 0.0000, 0.0000, kNA, 0.0000}},
        Case{"toro-3", {}, {7.975e-04, 2.437e-03, 1.020e-03, kNA, 1.020e-03}, {0.0089, 0.0007, 0.0000, kNA, 0.0000}},
        Case{"toro-4", {}, {8.852e-04, 2.493e-03, 1.061e-03, kNA, 1.061e-03}, {0.0061, 0.0020, 0.0000, kNA, 0.0000}},
        // Toro 5: the density overshoots by 19.3 % at the contact (the Lagrangian scheme's start-up error of
        // two colliding shocks; 8 % with the liu weights, the only hard scene the default weights make worse, as z-squared's do).
        Case{"toro-5", {}, {2.920e-03, 1.912e-03, 2.088e-03, kNA, 2.088e-03}, {0.1928, 0.0000, 0.0081, kNA, 0.0081}},
        // Extreme impedance ratio (~3000): ideal gas against copper. The velocity jump is small (the
        // copper is nearly a wall: u* = 2.37 m/s), and the gas rarefaction rings by 0.06 % of it (2.0 % with z-squared's
        // weights alone, 16 % with the liu weights). rho's range spans both materials (1 to 9000 kg/m^3), so its L1_rel is tiny.
        Case{"gas-drives-copper", {}, {2.247e-06, 1.056e-02, 3.120e-03, 4.469e-03, 4.466e-03}, {0.0000, 0.0006, 0.0000, 0.0000, 0.0000}},
        Case{"piston-cfl09", {}, {6.272e-03, 6.279e-03, 6.260e-03, 7.231e-03, 6.320e-03}, {0.0002, 0.0000, 0.0039, 0.0000, 0.0000}}),
    case_name);

// ---- Scenes that stop: the documented blow-up diagnostic (error.hpp, CONVENTIONS "Errors"). ----

struct Diagnostic {
  std::size_t cell = 0, step = 0;
  std::string material;
};

/// Parses the two documented forms (scheme/lagrangian.cpp, scheme/run.cpp):
///   "blow-up in cell I (MATERIAL, x = X) at step K, t = T: ..."             (a cell state, stable_dt)
///   "blow-up at node F between cells I and J (ML | MR, x = X): ...; at step K, t = T (dt = D)"
///                                                          (no finite Riemann solution at a node)
/// For the node form, `cell` is the left cell I. Every number in either message is finite.
Diagnostic parse_diagnostic(const std::string& what) {
  static const std::regex cell_re(R"(blow-up in cell ([0-9]+) \(([^,]+), x = [^)]*\) at step ([0-9]+), t = [0-9.eE+-]+: )");
  static const std::regex node_re(
      R"(blow-up at node [0-9]+ between cells ([0-9]+) and [0-9]+ \(([^ ]+) \| [^,]+, x = [^)]*\): .*; at step ([0-9]+), t = [0-9.eE+-]+ )");
  EXPECT_EQ(what.find("nan"), std::string::npos) << "a NaN in the diagnostic: " << what;
  std::smatch m;
  if (!std::regex_search(what, m, cell_re) && !std::regex_search(what, m, node_re)) {
    ADD_FAILURE() << "not a documented blow-up diagnostic: " << what;
    return {};
  }
  return {std::stoul(m[1]), std::stoul(m[3]), m[2]};
}

TEST(HardSceneStops, TensionBeyondTheEosStopsWithTheDiagnosticAtTheInterface) {
  // Copper separating at -+1000 m/s: the exact solver reports cavitation (no star state before
  // c^2 -> 0); the scheme stops at step 24 in cell 198 (measured), next to the interface between
  // cells 199 and 200. Asserted: the diagnostic's form, a cell within 3 of the interface, no
  // output (assess_stability returns before any output exists; the CLI test below checks files).
  const StabilityOutcome o = harness::assess_stability(test::load_hard_scene("tension-beyond-eos"));
  print(o);
  ASSERT_FALSE(o.reached_t_end);
  const Diagnostic d = parse_diagnostic(o.diagnostic);
  EXPECT_EQ(d.material, "copper");
  EXPECT_GE(d.cell, 196u);
  EXPECT_LE(d.cell, 203u);
  EXPECT_GE(d.step, 1u);
  // The exact solver agrees that there is no solution: cavitation is a PhysicsError there too.
  EXPECT_THROW((void)harness::exact_reference(test::load_hard_scene("tension-beyond-eos")), PhysicsError);
}

// ---- The long run: Wilkins between two walls to 50 us. ----

TEST(HardSceneLongRun, WilkinsBetweenWallsConservesEnergyToRoundOff) {
  // One run (assess_stability would run it a second time: ~2 s here, ~30x that under ASan).
  const scheme::RunResult r = scheme::run(test::load_hard_scene("wilkins-walls"));
  const auto& c = r.cells;
  for (std::size_t i = 0; i < c.rho.size(); ++i) {
    ASSERT_TRUE(std::isfinite(c.rho[i]) && std::isfinite(c.u[i]) && std::isfinite(c.p[i]) && std::isfinite(c.s[i]) &&
                std::isfinite(c.e[i]))
        << "cell " << i;
    ASSERT_GT(c.rho[i], 0.0) << "cell " << i;
    ASSERT_GT(c.dx[i], 0.0) << "cell " << i;
  }
  // Momentum: the walls' impulse is in the ledger (round-off, as expect_stable).
  const double p_scale = std::max({std::abs(r.initial.momentum), std::abs(r.final.momentum), std::abs(r.boundary_work.momentum)});
  EXPECT_LE(std::abs(r.final.momentum - r.initial.momentum - r.boundary_work.momentum), 1e-12 * p_scale);
  // ~5400 steps: the shock crosses the 45 mm target (~6.5 km/s) about 7 times, the flyer's release
  // many more; the left wall pulls the flyer into ~9 GPa tension at the start.
  EXPECT_GT(r.steps, 4000u);
  // Walls do no work (u* = 0 exactly), so the energy ledger is exactly zero and the total energy
  // itself is conserved: to round-off eps * steps (each step adds N flux differences, rounded).
  // Measured 3.0e-13 relative after 5442 steps; bound 4 eps steps = 4.8e-12.
  EXPECT_EQ(r.boundary_work.energy, 0.0);
  EXPECT_EQ(r.final.mass, r.initial.mass);  // no mass drift: bit for bit
  const double de = std::abs(r.final.energy - r.initial.energy) / r.initial.energy;
  std::printf("wilkins-walls: %zu steps, relative energy change %.2e, momentum %.6g -> %.6g (wall impulse %.6g)\n",
              r.steps, de, r.initial.momentum, r.final.momentum, r.boundary_work.momentum);
  EXPECT_LE(de, 4.0 * test::kEps * double(r.steps));
}

}  // namespace
}  // namespace ep1d
