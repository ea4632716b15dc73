// Table 5.1 of the paper (section 5.1, the smooth accuracy test) as a test.
//
// The ladders run once each as CTest fixtures (`ep1d converge`, see CMakeLists.txt): accuracy.json
// at N = 50, 100, 200, 400, 800 against the same scheme at N = 2000 (the paper's reference) and,
// in the slow tier, against N = 8000. The table is reproduced with primitive-variable WENO3 (liu
// weights, MHLLCEP, SSPRK3, CFL 0.5), the configuration MODEL.md section 2 item 9 found to give the
// paper's magnitudes; the scene's default characteristic-variable reconstruction is checked
// against its own measured orders (below). Errors are in the paper's normalisation (MODEL.md section 2
// item 9: rho errors / rho0, s_xx errors / max |s_xx,ref|; L1 = mean over cells, Linf = max).
//
// The published values (Liu, Cheng & Li 2019, Table 5.1: L1 orders 2.97, 2.81, 2.63 in rho and
// s_xx alike) are the accuracy scene's card, verification/scenes/cards/accuracy.json.
// The bounds held here: L1 orders of rho and s_xx >= 2.8 at every level, L1 at N = 400 no larger than the
// paper's, Linf orders >= 2.0 at every level.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ep1d/harness/scene_card.hpp"

namespace {

using nlohmann::json;

json load(const char* name) {
  const std::string path = std::string(EP1D_STUDIES_DIR) + "/" + name;
  std::ifstream in(path);
  if (!in) return json();
  return json::parse(in);
}

struct Paper {
  std::string field;
  double l1_400;
};

/// The paper's fields and their L1 errors at N = 400, from the accuracy scene's card
/// (verification/scenes/cards/accuracy.json: Table 5.1 is written there once).
const std::vector<Paper>& paper_table() {
  static const std::vector<Paper> table = [] {
    const ep1d::harness::SceneCard card = ep1d::harness::load_scene_card(EP1D_SCENES_DIR, "accuracy");
    std::vector<Paper> out;
    if (!card.published) return out;
    const std::size_t i = card.published->level(400);
    for (const auto& f : card.published->fields) out.push_back({std::string(ep1d::name_of(f.field)), f.L1[i]});
    return out;
  }();
  return table;
}

TEST(Table51Card, TheAccuracyCardCarriesThePapersTable) {
  // Table 5.1 prints rho and s_xx at N = 50 ... 400; every check below reads them from the card.
  const ep1d::harness::SceneCard card = ep1d::harness::load_scene_card(EP1D_SCENES_DIR, "accuracy");
  ASSERT_TRUE(card.published.has_value());
  EXPECT_EQ(card.published->cells, (std::vector<std::size_t>{50, 100, 200, 400}));
  EXPECT_EQ(card.published->normalisation, "paper");
  ASSERT_EQ(paper_table().size(), 2u);
  EXPECT_EQ(paper_table()[0].field, "rho");
  EXPECT_EQ(paper_table()[1].field, "s_xx");
}

// Index of N in the study's ladder.
std::size_t level(const json& study, std::size_t n) {
  const auto cells = study.at("cells").get<std::vector<std::size_t>>();
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (cells[i] == n) return i;
  ADD_FAILURE() << "N = " << n << " is not in the ladder";
  return 0;
}

void check_orders(const json& study, std::size_t up_to_n, double min_l1, double min_linf) {
  ASSERT_EQ(study.at("normalisation"), "paper");
  const std::size_t last = level(study, up_to_n);
  for (const Paper& p : paper_table()) {
    const auto l1 = study["fields"][p.field]["L1_order"].get<std::vector<double>>();
    const auto linf = study["fields"][p.field]["Linf_order"].get<std::vector<double>>();
    for (std::size_t k = 0; k < last; ++k) {
      EXPECT_GE(l1[k], min_l1) << p.field << " L1 order between levels " << k << " and " << k + 1;
      EXPECT_GE(linf[k], min_linf) << p.field << " Linf order between levels " << k << " and " << k + 1;
    }
  }
}

TEST(Table51, ThirdOrderAgainstTheN2000Reference) {
  const json study = load("accuracy-primitive-2000.json");
  ASSERT_FALSE(study.is_null()) << "the ladder fixture did not run";
  // The paper's levels N = 50 ... 400: L1 >= 2.8 (the paper: 2.97, 2.81, 2.63; measured 2.87, 3.03,
  // 2.91 for rho and s_xx), Linf >= 2.0 (the paper's Linf orders fall to 2.33; measured 2.14-2.49).
  // The Linf orders and the L1 order 2.74 from 400 to 800 against N = 8000 are liu's: its absolute
  // eps = 1e-6 is negligible against primitive fields of these scales (p ~ 1e12 Pa), so the weights
  // leave their ideal values near the extrema; z4 in primitive variables holds L1 >= 2.93 and
  // Linf >= 2.79 to N = 800 (SmoothOrders below).
  check_orders(study, 400, 2.8, 2.0);
}

TEST(Table51, ErrorsAtN400AreNoLargerThanThePapers) {
  const json study = load("accuracy-primitive-2000.json");
  ASSERT_FALSE(study.is_null());
  const std::size_t i = level(study, 400);
  for (const Paper& p : paper_table()) {
    const double ours = study["fields"][p.field]["L1"][i].get<double>();
    EXPECT_LE(ours, p.l1_400) << p.field;
    RecordProperty(std::string("L1_400_") + p.field, std::to_string(ours));
  }
}

// The ladders' N = 800 level is not asserted against N = 2000: 2000 / 800 is not an integer, and
// the mass projection of the fine cells cut by a coarse face (a parabola per fine cell) is second
// order, which the scheme's third order now reaches: s_xx's 400 -> 800 order is 0.30 against N =
// 2000 and 2.74 against N = 8000 (primitive variables, liu). N = 800 is held against integer-ratio
// references by SmoothOrders (below).

TEST(Table51, CharacteristicVariablesHoldTheTable) {
  // The paper's own configuration (section 4.1.1: characteristic variables, liu weights), with the
  // cell-width coefficients and the average-rate stress update (the defaults; CONVENTIONS.md).
  // Measured L1 orders rho 2.99, 2.99, 3.01 and s_xx 2.99, 3.00, 3.01 for N = 50 -> 400; Linf >= 3.0;
  // N = 400 errors rho 1.28e-7, s_xx 1.35e-6 (the paper: 2.25e-7, 2.39e-6). Bounds: the table's
  // L1 2.8 and Linf 2.5, and the N = 400 errors no larger than the paper's. (With the uniform-mesh
  // coefficients s_xx's 200 -> 400 order was 2.42-2.46 here: the mesh's O(h^2) term.)
  const json study = load("accuracy-characteristic-2000.json");
  ASSERT_FALSE(study.is_null());
  check_orders(study, 400, 2.8, 2.5);
  const std::size_t i = level(study, 400);
  for (const Paper& p : paper_table()) EXPECT_LE(study["fields"][p.field]["L1"][i].get<double>(), p.l1_400) << p.field;
}

TEST(Table51, CharacteristicZ4KeepsThirdOrderAndThePapersErrors) {
  // scheme.weights=z4 (the four-point weights, third order at critical points) on the paper's
  // characteristic variables. Measured against N = 2000: L1 orders rho 3.00, 3.00, 3.01 and s_xx
  // 3.00, 3.00, 3.01 for N = 50 -> 400 (as liu's: on this smooth solution both are at their ideal
  // weights), Linf >= 3.0; N = 400 errors rho 1.28e-7, s_xx 1.35e-6 (the paper: 2.25e-7,
  // 2.39e-6). Bounds: the table's L1 2.8 and Linf 2.5; the N = 400 errors no larger than the paper's.
  const json study = load("accuracy-characteristic-z4-2000.json");
  ASSERT_FALSE(study.is_null()) << "the ladder fixture did not run";
  ASSERT_EQ(study.at("normalisation"), "paper");
  const std::size_t last = level(study, 400);
  for (const Paper& p : paper_table()) {
    const auto l1 = study["fields"][p.field]["L1_order"].get<std::vector<double>>();
    const auto linf = study["fields"][p.field]["Linf_order"].get<std::vector<double>>();
    for (std::size_t k = 0; k < last; ++k) {
      EXPECT_GE(l1[k], 2.8) << p.field << " L1 order between levels " << k << " and " << k + 1;
      EXPECT_GE(linf[k], 2.5) << p.field << " Linf order between levels " << k << " and " << k + 1;
    }
    const double ours = study["fields"][p.field]["L1"][last].get<double>();
    EXPECT_LE(ours, p.l1_400) << p.field;
    RecordProperty(std::string("z4_L1_400_") + p.field, std::to_string(ours));
  }
}

TEST(Table51, CharacteristicLiuRelativeKeepsItsMeasuredOrders) {
  // scheme.weights=liu-relative (eps relative to the stencil; verification/suites/scheme/convergence_test.cpp
  // for why it was tried): it FAILS the required bounds here and is recorded, not proposed. Measured
  // L1 orders rho 2.48, 2.54, 1.85 and s_xx 2.48, 2.53, 1.85 for N = 50 -> 400, Linf 2.07, 2.78, 0.64
  // (rho and s_xx alike); N = 400 errors rho 2.90e-6, s_xx 3.09e-5 (the paper: 2.25e-7, 2.39e-6).
  // With the eps relative to the stencil the weights are fully nonlinear near the extrema of
  // every characteristic field. Bounds: measured minus ~0.1 (L1 1.7, Linf 0.5).
  const json study = load("accuracy-characteristic-liu-relative-2000.json");
  if (study.is_null()) GTEST_SKIP() << "the liu-relative ladder runs in the slow tier (ctest -L slow)";
  check_orders(study, 400, 1.7, 0.5);
}

TEST(Table51, ThirdOrderAgainstAFinerReference) {
  const json study = load("accuracy-primitive-8000.json");
  if (study.is_null()) GTEST_SKIP() << "the N = 8000 ladder runs in the slow tier (ctest -L slow)";
  check_orders(study, 400, 2.8, 2.0);
}

// ---- Every named choice at its design order on the smooth scene ---------------------------------
// Ladders N = 50 ... 800 against the same scheme at N = 3200 (CMakeLists.txt: an integer ratio, 4
// from the finest level, so that at third order the reference's own error is ~1/64 of the finest
// level's and shifts its order by < 0.02); the exact solver's choices N = 50 ... 200 against 800.
// Every field: rho, u, p, s_xx. Every choice of `ep1d list` is held here or by Table51 above
// (liu-relative), except scheme.time=euler with WENO3, which the scheme refuses (options_conflict).

constexpr const char* kSmoothFields[] = {"rho", "u", "p", "s_xx"};

struct Design {
  const char* study;  ///< accuracy-<study>.json
  double l1, linf;    ///< lower bounds on every level's L1 and Linf order, every field
  const char* s_l1;   ///< nullptr, or a note that s_xx has its own L1 bound (below)
  double s_min_l1;
  double first_l1 = -1.0, first_linf = -1.0;  ///< if >= 0: the first level's own bounds (50 -> 100)
};

void check_design(const Design& d) {
  const json study = load((std::string("accuracy-") + d.study + ".json").c_str());
  ASSERT_FALSE(study.is_null()) << d.study << ": the ladder fixture did not run";
  // The reference: the same scheme at four times the finest level (an integer ratio).
  const std::size_t finest = study.at("cells").back().get<std::size_t>();
  ASSERT_EQ(study.at("reference").at("detail").get<std::string>().rfind("N = " + std::to_string(4 * finest) + ",", 0), 0u)
      << d.study;
  for (const char* f : kSmoothFields) {
    const auto l1 = study["fields"][f]["L1_order"].get<std::vector<double>>();
    const auto linf = study["fields"][f]["Linf_order"].get<std::vector<double>>();
    const double min_l1 = d.s_l1 && std::string(f) == "s_xx" ? d.s_min_l1 : d.l1;
    for (std::size_t k = 0; k < l1.size(); ++k) {
      const bool own = k == 0 && d.first_l1 >= 0.0;
      EXPECT_GE(l1[k], own ? d.first_l1 : min_l1) << d.study << ": " << f << " L1 order between levels " << k << " and " << k + 1;
      EXPECT_GE(linf[k], own ? d.first_linf : d.linf) << d.study << ": " << f << " Linf order between levels " << k << " and " << k + 1;
    }
  }
}

TEST(SmoothOrders, ThirdOrderChoicesHoldThirdOrderInEveryField) {
  // The required goal: L1 >= 2.9 and Linf >= 2.5 at every level, rho, u, p and s_xx, with the
  // cell-width coefficients and the average-rate stress update (the defaults). Measured L1 orders
  // (N = 50 -> 800): z4 2.97-3.16, liu 2.95-3.10, js 2.95-4.66 (above three at the coarse levels),
  // z4 with characteristic-s 2.97-3.14, z4 with the HLLCE solver 2.97-3.16, z4 in primitive
  // variables (p of a cell the average of p, Step 1b) 2.93-3.03; Linf >= 2.79 for all (primitive's
  // u, 50 -> 100; the others >= 2.88). liu is the paper's weights: Table 5.1's configuration is
  // third order with the cell-width coefficients (the uniform ones: below).
  for (const char* study : {"smooth-z4-3200", "smooth-liu-3200", "smooth-js-3200", "smooth-z4-characteristic-s-3200",
                            "smooth-hllce-z4-3200", "smooth-z4-primitive-3200"})
    check_design({study, 2.9, 2.5, nullptr, 0.0});
}

TEST(SmoothOrders, EveryWaveSpeedStrategyAndTheExactSolverKeepThirdOrder) {
  // On smooth data the two face states of a node differ by O(h^3), so the solver and its wave-speed
  // estimate change the dissipation at that order only. Measured L1 orders (z4): plastic-aware
  // 2.97-3.16 (N = 50 -> 800, as paper: nothing yields here); riemann=exact and
  // wave_speeds=exact-shock 2.98-3.16 (N = 50 -> 400), Linf >= 2.97. Bounds: L1 2.9 and Linf 2.5,
  // as for the third-order choices above.
  for (const char* study : {"smooth-z4-plastic-aware-3200", "smooth-z4-exact-1600", "smooth-z4-exact-shock-1600"})
    check_design({study, 2.9, 2.5, nullptr, 0.0});
}

TEST(SmoothOrders, TheFirstOrderSchemeIsFirstOrder) {
  // scheme.reconstruction=first-order with scheme.time=euler (Godunov): measured L1 orders 0.88-1.20,
  // Linf 0.85-1.20 (N = 50 -> 800). Against a reference of the same first-order scheme at only 4 x
  // the finest level the last order reads high: e_800 - e_3200 = 3/4 e_800 against 7/8 e_400 (1.22
  // for an exactly first-order error). Bounds 0.8 (L1 and Linf): the design order less 0.2.
  check_design({"smooth-first-order-3200", 0.8, 0.8, nullptr, 0.0});
}

TEST(SmoothOrders, UniformMeshCoefficientsAreSecondOrderAsDeclared) {
  // scheme.mesh=uniform (the paper's): third order while the h^3 term dominates, then the O(h^2)
  // term of the non-uniform Lagrangian mesh. Measured L1 orders 3.1-3.6 to N = 400, then 1.44 (u)
  // to 2.12 between 400 and 800 (u dips below two where the two terms, of opposite sign, cross;
  // 1.75 from 800 to 1600). Bounds: L1 1.3 and Linf 1.4, i.e. at least the second-order term's
  // crossover, and the uniform ones must NOT reach third order at 800 (the mechanism).
  check_design({"smooth-z4-uniform-3200", 1.3, 1.4, nullptr, 0.0});
  const json study = load("accuracy-smooth-z4-uniform-3200.json");
  EXPECT_LT(study["fields"]["u"]["L1_order"].back().get<double>(), 2.5);
}

TEST(SmoothOrders, TheRateStressUpdateIsThirdOrderInRhoUAndP) {
  // scheme.stress_update=rate (the paper's (4.15)) drops the volume average's covariance term,
  // which is O(h^2) and quadratic in the amplitude: rho, u, p as average-rate (L1 >= 2.97), s_xx
  // measured 3.03-3.21 to N = 800, where the two error terms of s_xx still partly cancel; bounds
  // 2.9 (rho, u, p) and 1.9 for s_xx (its design order: second).
  check_design({"smooth-z4-rate-3200", 2.9, 2.5, "s_xx", 1.9});
}

TEST(SmoothOrders, PrimitiveVariablesWithTheEosOfTheAveragesAreSecondOrderAsDeclared) {
  // scheme.variables=primitive-eos: p of a cell is the EOS of its averages, not the average of p (an
  // O(h^2) difference quadratic in the amplitude), so the component-wise reconstruction of p is
  // second order asymptotically. Measured L1 orders falling from 2.94 (N = 50 -> 100) to 2.38 (u)
  // - 2.65 between 400 and 800; Linf >= 2.44. Bounds 2.2 and 2.2, and u's last order must stay
  // below 2.6 (the mechanism: primitive, which differs only in p, is 3.01 there).
  check_design({"smooth-z4-primitive-eos-3200", 2.2, 2.2, nullptr, 0.0});
  const json study = load("accuracy-smooth-z4-primitive-eos-3200.json");
  EXPECT_LT(study["fields"]["u"]["L1_order"].back().get<double>(), 2.6);
}

TEST(SmoothOrders, TheDefaultHybridWeightsAreThirdOrder) {
  // The default z-hybrid weights are z4's in a material without a jump that is strong for it
  // (reconstruction.hpp, ZHybrid). On this smooth problem the sensor's jumps are O(1/N) of the
  // fields' ranges, and its one blend covers the whole (periodic) material: part z-squared's factors
  // in every cell at N = 50 (J ~ pi/N = 0.06: b at or near its cap of 1/2), less at 100 and 200,
  // none from N = 400 on (z4's: L1 rho 1.29e-7 at N = 400, 1.59e-8 at 800). Measured L1 orders
  // 2.15-7.23, Linf 1.12-9.42 over N = 50 -> 800 (the coarse levels' orders are the blend switching
  // off, not an asymptote: u's 2.15 between 50 and 100 is the lowest, its N = 50 error 1.07e-3), and
  // 3.01-3.03 in every field and norm between 400 and 800. Bounds: every level L1 2.1 and Linf 1.0
  // (below the blend's switch-off); the last level L1 and Linf 2.9, so a sensor that fires on
  // resolved smooth data (z-squared's second order) fails.
  // The default's flattening at strong shocks acts at N = 50 too (MODEL.md 4.1: the wave's strain
  // changes by more than its onset 0.01 over two cells in the compressions) and not from N = 100 on
  // (ShockFlattening.ThePapersWeakShockScenesAndSmoothDataRunBitForBitAsWithout). Its first-order
  // faces there make N = 50 more accurate (u's L1 8.0e-4 against 1.07e-3 without), so the first
  // level's orders read lower: measured L1 1.73 (u) to 2.85, Linf 0.72 (u) to 2.15. Its own bounds:
  // L1 1.6 and Linf 0.6, the measured minima less ~0.1; the levels from N = 100 keep the bounds above.
  check_design({"smooth-default-3200", 2.1, 1.0, nullptr, 0.0, 1.6, 0.6});
  const json study = load("accuracy-smooth-default-3200.json");
  for (const char* f : kSmoothFields) {
    EXPECT_GE(study["fields"][f]["L1_order"].back().get<double>(), 2.9) << f;
    EXPECT_GE(study["fields"][f]["Linf_order"].back().get<double>(), 2.9) << f;
  }
}

TEST(SmoothOrders, TheZSquaredAndZWeightsAreSecondOrderInL1AsDeclared) {
  // The z-squared weights trade smooth accuracy for shock robustness (ep1d list): at a smooth
  // extremum the Z indicator leaves the ideal weights. Measured L1 orders 1.78-2.50 (N = 50 -> 800),
  // Linf 0.57-2.40 (falling at the extrema). Bounds L1 1.6, Linf 0.4: a regression to first order in
  // L1 fails.
  check_design({"smooth-z-squared-3200", 1.6, 0.4, nullptr, 0.0});
  // The WENO-Z weights (the same three-point indicator, power 1): measured L1 1.68-2.43, Linf
  // 0.93-2.27. Bounds L1 1.5, Linf 0.7.
  check_design({"smooth-z-3200", 1.5, 0.7, nullptr, 0.0});
}

}  // namespace
