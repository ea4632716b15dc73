// Convergence of the scheme to the exact solution (slow): the order bands of the scene cards
// (verification/scenes/cards/SCENE.json, "orders.bands"; harness/scene_card.hpp). One test per band,
// named SCENE_VARIANT_LADDER: the variant's L1 errors against the exact solution on the band's
// ladder, the power law fitted per field, each field's order >= the band's minimum. What each bound
// is and why (the measured orders, the shortfalls against the acceptance band and their diagnosis)
// is the band's `why` on the card.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/convergence.hpp"
#include "ep1d/harness/scene_card.hpp"
#include "ep1d/harness/variants.hpp"
#include "ep1d/io/scene_json.hpp"
#include "exact_reference.hpp"
#include "scheme_test_support.hpp"

namespace ep1d::scheme {
namespace {

// ---- The cards' order bands (slow) ----------------------------------------------------------------
struct Band {
  std::string id;  ///< SCENE_VARIANT_LADDER (dashes as underscores), or "cards" when they fail to load
  std::string scene, variant, ladder;
  std::vector<std::size_t> cells;
  std::vector<harness::FieldValue> min_order;
  std::string error;  ///< the cards' InputError, when they fail to load
};

std::vector<Band> card_bands() {
  std::vector<Band> out;
  try {
    for (const auto& card : harness::load_scene_cards(EP1D_SCENES_DIR))
      for (const auto& b : card.bands)
        out.push_back({harness::band_id(card, b), card.scene, b.variant, b.ladder, card.ladder(b.ladder).cells,
                       b.min_order, {}});
  } catch (const InputError& e) {
    out = {{"cards", {}, {}, {}, {}, {}, e.what()}};  // scene_card_test names the defect too
  }
  return out;
}

std::string band_name(const ::testing::TestParamInfo<Band>& info) { return info.param.id; }

class Convergence : public ::testing::TestWithParam<Band> {};

TEST_P(Convergence, L1ErrorsDecreaseWithTheObservedOrder) {
  const Band& b = GetParam();
  ASSERT_TRUE(b.error.empty()) << b.error;
  const std::vector<std::string> sets = harness::variant_sets(b.variant, "variant");
  std::vector<double> h;
  std::array<std::vector<double>, 4> err;
  for (std::size_t n : b.cells) {
    const auto e = test::l1_errors_at(b.scene, n, sets);
    h.push_back(1.0 / double(n));
    for (int k = 0; k < 4; ++k) err[k].push_back(e.q[k]);
  }
  for (const auto& [field, min_order] : b.min_order) {
    const auto k = static_cast<std::size_t>(field);  // rho, u, p, s_xx: L1Errors' order
    const double order = harness::fit_power_law(err[k], h).order;
    std::string l1;
    for (double e : err[k]) {
      char buf[32];
      std::snprintf(buf, sizeof buf, " %.3e", e);
      l1 += buf;
    }
    std::printf("%s %s (%s) %s: L1%s, fitted order %.2f (band %.2f)\n", b.scene.c_str(), b.variant.c_str(),
                b.ladder.c_str(), test::kFieldNames[k], l1.c_str(), order, min_order);
    RecordProperty(std::string("order_") + test::kFieldNames[k], std::to_string(order));
    EXPECT_GE(order, min_order) << test::kFieldNames[k];
  }
}

INSTANTIATE_TEST_SUITE_P(Cards, Convergence, ::testing::ValuesIn(card_bands()), band_name);

// ---- The piston's precursor plateau (the diagnosis of the piston's s_xx order) -------------------
// Between the elastic precursor and the plastic shock the exact state is uniform and on the yield
// surface (s = -2 Y0 / 3). The characteristic reconstruction leaves a deficit there that does NOT
// shrink with N: the numerical plastic shock emits a slightly weaker precursor (an elastic wave
// with du = -0.037 m/s, ds = +4.8e5 Pa with liu-relative; -0.04 m/s, +5.8e5 Pa and still drifting
// at N = 3200 with liu), so the s_xx L1 error of the characteristic schemes has a floor of
// ~ (plateau length 0.11 m) x 5e5 Pa ~ 5e4 Pa m and its order falls with N (liu: pairwise 0.56,
// 0.58, 0.56, 0.46, 0.30 for N = 100 ... 3200). First order and primitive-variable WENO3 converge to
// the exact plateau: max |s - s_exact| over the middle half of the plateau, N = 400, 800, 1600, 3200:
//   primitive/liu                 1.3e5  2.0e4  1.0e3  9.7e2 Pa   (u: 1.4e-2 1.3e-3 7.8e-5 7.6e-5 m/s)
//   characteristic/liu-relative   4.76e5 at every N               (u: 3.74e-2 at every N)
//   characteristic-s/liu-relative 1.9e1  2.3    0      0   Pa
// The mechanism: recombined from the characteristic fields, the faces of a stencil that is uniform
// at the yield surface (but not in p, u) land on both sides of it; the radial return of the faces
// clips only those beyond, so the Riemann problems see faces biased towards elastic states, and the
// plastic shock emits a weaker precursor. Reconstructing s_xx component-wise (characteristic-s)
// removes it; so do WENO-Z weights (which fail Table 5.1 in characteristic variables, L1 order
// 2.26). Neither the plastic-system eigenvectors for yielded cells (tried: mu -> 0 in the projection
// of a cell at the yield surface; deficit 5.1e5 Pa) nor a logarithmic stress update (4.77e5 Pa) do.
struct PlateauError {
  double s = 0.0, u = 0.0;  ///< max |q - q_exact| over the middle half of the plateau
};

PlateauError piston_plateau_error(std::size_t n, const std::vector<std::string>& sets) {
  scheme::Scene sc = test::load_scene("piston", std::span<const std::string>(sets), n);
  const test::ExactReference ref = test::exact_reference(sc);
  const scheme::RunResult r = scheme::run(sc);
  // The two fastest waves: the precursor and the plastic shock (their speeds in xi = (x - x0) / t).
  std::vector<double> speeds;
  for (const auto& w : ref.solution.waves()) speeds.push_back(w.head);
  std::sort(speeds.begin(), speeds.end());
  const double fast = speeds[speeds.size() - 1], slow = speeds[speeds.size() - 2];
  const double lo = slow + 0.25 * (fast - slow), hi = slow + 0.75 * (fast - slow);
  PlateauError e;
  for (std::size_t i = 0; i < r.cells.x.size(); ++i) {
    const double xi = (r.cells.x[i] - ref.origin) / r.t;
    if (xi < lo || xi > hi) continue;
    const ThermoState w = ref.sample(xi);
    e.s = std::max(e.s, std::abs(r.cells.s[i] - w.s));
    e.u = std::max(e.u, std::abs(r.cells.u[i] - w.u));
  }
  return e;
}

TEST(PistonPlateau, PrimitiveAndCharacteristicSConvergeToTheExactPrecursorState) {
  // N = 1600. Measured (max over the middle half of the plateau), primitive/liu: s 1.0e3 Pa, u 7.8e-5
  // m/s; bound 1e4 Pa (1.7e-4 of the yield stress 6e7 Pa; the characteristic schemes sit at
  // 4.8e5 (liu-relative) to 8.0e5 (liu) Pa here) and 1e-3 m/s (the plateau's u is 4.72 m/s).
  const auto with = [](const char* variant) { return harness::variant_sets(variant, "variant"); };
  const PlateauError prim = piston_plateau_error(1600, with("mhllcep-primitive-liu"));
  const PlateauError chr = piston_plateau_error(1600, with("mhllcep-liu"));
  const PlateauError chs = piston_plateau_error(1600, with("mhllcep-characteristic-s-liu-relative"));
  std::printf("piston plateau N = 1600: characteristic-s/liu-relative s %.3e u %.3e\n", chs.s, chs.u);
  EXPECT_LE(chs.s, 1e4);  // measured 0 (every cell of the middle half exactly on the yield surface)
  EXPECT_LE(chs.u, 1e-3);  // measured 6.8e-6
  std::printf("piston plateau N = 1600: primitive s %.3e u %.3e, characteristic s %.3e u %.3e\n", prim.s, prim.u,
              chr.s, chr.u);
  RecordProperty("characteristic_plateau_s_error", std::to_string(chr.s));
  EXPECT_LE(prim.s, 1e4);
  EXPECT_LE(prim.u, 1e-3);
}

}  // namespace
}  // namespace ep1d::scheme
