// Conservation of the Lagrangian scheme (4.4)-(4.5): mass exactly (it is never updated);
// momentum and energy to round-off once the boundary ledger (impulse and work, advanced with the
// same Shu-Osher weights) is accounted for. Every boundary type that puts momentum or energy in:
// piston (piston.json), free (wilkins-early, impact-plastic), wall (all), periodic (accuracy).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "ep1d/core/options.hpp"
#include "ep1d/core/registry.hpp"
#include "ep1d_test.hpp"
#include "scheme_test_support.hpp"

namespace ep1d::scheme {
namespace {

struct Case {
  const char* scene;
  const char* riemann;
  const char* reconstruction;
  std::size_t cells;
  const char* weights = "liu";  ///< z4 reads a second ghost layer at boundaries and interfaces
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n = test::scene_case_name(info);
  if (std::string(info.param.weights) != "liu") n += std::string("_") + info.param.weights;
  return n;
}

class Conservation : public ::testing::TestWithParam<Case> {};

TEST_P(Conservation, MassExactMomentumAndEnergyToRoundOff) {
  const Case c = GetParam();
  const std::string recon = c.reconstruction;
  Scene sc = test::load_scene(c.scene,
                              {std::string("scheme.riemann=") + c.riemann, "scheme.reconstruction=" + recon,
                               recon == "first-order" ? "scheme.time=euler" : "scheme.time=ssprk3",
                               std::string("scheme.weights=") + c.weights},
                              c.cells);
  const RunResult r = run(sc);
  // Mass: the cell masses are never written, so the sum is the same sum.
  EXPECT_EQ(r.final.mass, r.initial.mass);
  // Momentum and energy: every step adds N flux differences, each rounded once; the ledger adds
  // the boundary terms with the same weights. Round-off grows like eps * steps * (largest term);
  // measured relative defects are ~1e-15 (piston: 8e-16 momentum, 1.7e-15 energy at N = 400).
  // 1e-12 of the scale leaves ~500x headroom, while one missing boundary term of one step
  // (dt sigma* / total ~ 1 / steps ~ 1e-3) fails by nine orders of magnitude.
  const double p_scale = std::max({std::abs(r.initial.momentum), std::abs(r.final.momentum),
                                   std::abs(r.boundary_work.momentum), r.final.mass * 1.0});
  const double e_scale = std::max({std::abs(r.initial.energy), std::abs(r.final.energy), std::abs(r.boundary_work.energy)});
  const double dp = r.final.momentum - r.initial.momentum - r.boundary_work.momentum;
  const double de = r.final.energy - r.initial.energy - r.boundary_work.energy;
  EXPECT_LE(std::abs(dp), 1e-12 * p_scale) << "momentum defect " << dp << " of scale " << p_scale;
  EXPECT_LE(std::abs(de), 1e-12 * e_scale) << "energy defect " << de << " of scale " << e_scale;
  RecordProperty("momentum_defect_rel", std::to_string(dp / p_scale));
  RecordProperty("energy_defect_rel", std::to_string(de / e_scale));
}

// The boundary ledger is not vacuous: the piston does work.
TEST(Conservation, PistonLedgerIsTheWorkDone) {
  const RunResult r = run(test::load_scene("piston", {}, 100));
  // Impulse I = (sigma*_wall - sigma*_piston) t, work W = -sigma*_piston u_p t; the wall is not
  // reached physically, so sigma*_wall ~ -p0 = -1e5 Pa and W ~ u_p (I + p0 t). The scheme's
  // numerical precursor (WENO stencils spread 3 cells per step) perturbs the wall stress by
  // ~2 Pa, measured relative mismatch 2.6e-9 at N = 100; 1e-6 bounds it, while a ledger missing the
  // wall or the piston term would be off by 1.4e-4 (wall) or 100 % (piston).
  ASSERT_GT(r.boundary_work.energy, 0.0);
  const double expected = 20.0 * (r.boundary_work.momentum + 1e5 * r.t);
  EXPECT_NEAR(r.boundary_work.energy, expected, 1e-6 * expected);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Conservation,
    ::testing::Values(Case{"piston", "mhllcep", "weno3", 100}, Case{"piston", "hllce", "weno3", 100},
                      Case{"piston", "mhllcep", "first-order", 100}, Case{"wilkins-early", "mhllcep", "weno3", 200},
                      Case{"wilkins-early", "hllce", "first-order", 200}, Case{"impact-plastic", "mhllcep", "weno3", 200},
                      Case{"impact-elastic", "mhllcep", "weno3", 200}, Case{"accuracy", "mhllcep", "weno3", 50},
                      Case{"accuracy", "hllce", "weno3", 50}, Case{"piston", "mhllcep", "weno3", 100, "z4"},
                      Case{"wilkins-early", "hllce", "weno3", 200, "z4"}, Case{"impact-plastic", "mhllcep", "weno3", 200, "z4"},
                      Case{"accuracy", "mhllcep", "weno3", 50, "z4"}),
    case_name);

}  // namespace
}  // namespace ep1d::scheme
