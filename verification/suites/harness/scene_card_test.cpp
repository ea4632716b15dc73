// Scene cards (harness/scene_card.hpp): the repository's cards parse and match their scenes; a card
// is strict data, so every malformed card is an InputError naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/golden.hpp"
#include "ep1d/harness/scene_card.hpp"
#include "ep1d/harness/variants.hpp"

namespace {

namespace fs = std::filesystem;
using ep1d::InputError;
using ep1d::harness::load_scene_card;

TEST(SceneCards, EverySceneOfTheRepositoryHasAValidCard) {
  std::size_t scenes = 0;
  for (const auto& e : fs::directory_iterator(EP1D_SCENES_DIR)) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    const std::string scene = e.path().stem().string();
    ASSERT_TRUE(fs::exists(ep1d::harness::scene_card_path(EP1D_SCENES_DIR, scene))) << scene;
    const auto card = load_scene_card(EP1D_SCENES_DIR, scene);
    EXPECT_EQ(card.scene, scene);
    EXPECT_FALSE(card.golden_fast.empty()) << scene << ": every scene has fast-tier goldens";
    for (const auto& b : card.bands) EXPECT_FALSE(b.why.empty()) << scene << " " << b.variant;
    for (const auto& b : card.exact_bounds) EXPECT_FALSE(b.why.empty()) << scene << " " << b.name;
    ++scenes;
  }
  EXPECT_GE(scenes, 7u);
}

TEST(SceneCards, TheRepositorysCardsCarryTheirPromises) {
  // The order bands and bounds the scheme suites generate their tests from (convergence_test.cpp,
  // exact_comparison_test.cpp): 43 bands on the four shock scenes with exact solutions, 1 bound, and
  // the authors' tables of piston and impact-plastic (every measured field, N = 200 ... 1600), each
  // holding the default and z4.
  std::size_t bands = 0, bounds = 0;
  std::vector<std::string> tabled;
  for (const auto& card : ep1d::harness::load_scene_cards(EP1D_SCENES_DIR)) {
    bands += card.bands.size();
    bounds += card.exact_bounds.size();
    if (card.authors) {
      tabled.push_back(card.scene);
      EXPECT_EQ(card.authors->cells, (std::vector<std::size_t>{200, 400, 800, 1600})) << card.scene;
      EXPECT_EQ(card.authors->l1.size(), 4u) << card.scene;
      ASSERT_EQ(card.authors->bounds.size(), 2u) << card.scene;
      EXPECT_EQ(card.authors->bounds[0].variant, "default") << card.scene;
      EXPECT_EQ(card.authors->bounds[0].times, 1.0) << card.scene << ": the default is never behind the authors";
      for (const auto& b : card.authors->bounds) EXPECT_FALSE(b.why.empty()) << card.scene << " " << b.variant;
    }
    for (const auto& b : card.bands) {
      EXPECT_EQ(card.ladder(b.ladder).reference.kind, ep1d::harness::ReferenceKind::exact) << card.scene;
      EXPECT_EQ(b.min_order.size(), 4u) << card.scene << " " << b.variant << ": every band holds rho, u, p, s_xx";
    }
  }
  EXPECT_EQ(bands, 43u);
  EXPECT_EQ(bounds, 1u);
  EXPECT_EQ(tabled, (std::vector<std::string>{"impact-plastic", "piston"}));
  const auto piston = load_scene_card(EP1D_SCENES_DIR, "piston");
  ASSERT_TRUE(piston.acceptance.has_value());
  EXPECT_EQ(piston.acceptance->for_reconstruction(ep1d::Reconstruction::weno3), 0.8);
  EXPECT_EQ(piston.acceptance->for_reconstruction(ep1d::Reconstruction::first_order), 0.4);
  EXPECT_EQ(piston.ladder("required").cells, (std::vector<std::size_t>{100, 200, 400, 800}));
  ASSERT_TRUE(piston.report.has_value());
  EXPECT_TRUE(piston.report->covers("work-precision"));
  const auto wilkins = load_scene_card(EP1D_SCENES_DIR, "wilkins");
  EXPECT_EQ(wilkins.ladder("required").reference.kind, ep1d::harness::ReferenceKind::file);
  EXPECT_EQ(wilkins.ladder("required").reference.golden, "reference");
  const auto accuracy = load_scene_card(EP1D_SCENES_DIR, "accuracy");
  EXPECT_EQ(accuracy.ladder("table").reference.cells, 2000u);
  EXPECT_EQ(accuracy.ladder("smooth").cells, (std::vector<std::size_t>{50, 100, 200, 400, 800}));
}

TEST(Variants, OneTableNamesEverySetList) {
  using ep1d::harness::find_variant;
  EXPECT_EQ(ep1d::harness::variant_sets(find_variant("mhllcep-z4", "v")),
            (std::vector<std::string>{"scheme.riemann=mhllcep", "scheme.weights=z4"}));
  EXPECT_EQ(find_variant("reference", "v").cells, 8000u);
  std::string msg;
  try {
    (void)find_variant("mhllcep-z5", "orders.bands[0].variant");
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("orders.bands[0].variant"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown variant \"mhllcep-z5\"; expected \"mhllcep\", \"hllce\", "), std::string::npos) << msg;
  EXPECT_NE(msg.find(" or \""), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean \"mhllcep-z4\"?"), std::string::npos) << msg;
  for (std::size_t i = 0; i < ep1d::harness::variants().size(); ++i)
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(ep1d::harness::variants()[i].name, ep1d::harness::variants()[j].name);
}

class BadCard : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ep1d-card-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "cards");
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Writes cards/demo.json and returns the InputError's message ("" when the card loads).
  std::string load(const std::string& text) {
    std::ofstream(dir_ / "cards" / "demo.json") << text;
    try {
      (void)load_scene_card(dir_.string(), "demo");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

constexpr const char* kPublished =
    R"("published": {"source": "s", "normalisation": "paper", "cells": [50, 100],)"
    R"( "fields": {"rho": {"L1": [1e-5, 2e-6], "Linf": [3e-5, 4e-6]}}})";

TEST_F(BadCard, AValidCardLoadsAndAMissingCardIsTheDefault) {
  EXPECT_EQ(load(std::string(R"({"scene": "demo", "golden": {"fast": ["mhllcep"], "slow": ["reference"]}, )") +
                 kPublished + "}"),
            "");
  const auto card = load_scene_card(dir_.string(), "demo");
  ASSERT_TRUE(card.published.has_value());
  EXPECT_EQ(card.published->at(ep1d::harness::Field::rho).L1[1], 2e-6);
  EXPECT_EQ(card.published->find_level(400), std::nullopt);
  EXPECT_EQ(card.published->level(100), 1u);
  fs::remove(dir_ / "cards" / "demo.json");
  const auto fallback = load_scene_card(dir_.string(), "demo");
  EXPECT_EQ(fallback.golden_fast, (std::vector<std::string>{"mhllcep", "hllce"}));
  EXPECT_FALSE(fallback.published.has_value());
}

TEST_F(BadCard, EveryDefectNamesTheFileAndTheField) {
  const std::string file = (dir_ / "cards" / "demo.json").string();
  const auto expect = [&](const std::string& text, const std::string& fragment) {
    const std::string msg = load(text);
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << "expected \"" << fragment << "\" in: " << msg;
  };
  expect(R"({"scene": "other", "golden": {"fast": ["mhllcep"]}})", "scene");
  expect(R"({"scene": "demo", "golden": {"fast": ["mhlcep"]}})", "golden.fast[0]");
  expect(R"({"scene": "demo", "golden": {"fast": ["mhlcep"]}})", "did you mean \"mhllcep\"");
  expect(R"({"scene": "demo", "golden": {"fast": ["mhllcep"]}, "gold": 1})", "gold");
  expect(R"({"scene": "demo", "golden": {"fast": ["mhllcep", "mhllcep"]}})", "listed twice");
  expect(R"({"scene": "demo", "golden": {"fast": ["mhllcep"], "slow": ["mhllcep"]}})", "both tiers");
  expect(R"({"scene": "demo"})", "golden");
  expect(std::string(R"({"scene": "demo", "golden": {"fast": ["hllce"]}, )") +
             R"("published": {"source": "s", "normalisation": "paper", "cells": [100, 50], "fields": {}}})",
         "published.cells[1]");
  expect(std::string(R"({"scene": "demo", "golden": {"fast": ["hllce"]}, )") +
             R"("published": {"source": "s", "normalisation": "paper", "cells": [50, 100],)"
             R"( "fields": {"rho": {"L1": [1e-5], "Linf": [3e-5, 4e-6]}}}})",
         "published.fields.rho.L1");
  expect(std::string(R"({"scene": "demo", "golden": {"fast": ["hllce"]}, )") +
             R"("published": {"source": "s", "normalisation": "paper", "cells": [50, 100],)"
             R"( "fields": {"density": {"L1": [1e-5, 1e-6], "Linf": [3e-5, 4e-6]}}}})",
         "published.fields.density");
  expect(std::string(R"({"scene": "demo", "golden": {"fast": ["hllce"]}, )") +
             R"("published": {"source": "s", "normalisation": "relative", "cells": [50, 100], "fields": {}}})",
         "published.normalisation");
}

TEST_F(BadCard, LaddersBandsBoundsAndReportsAreStrictToo) {
  const std::string file = (dir_ / "cards" / "demo.json").string();
  const auto expect = [&](const std::string& body, const std::string& fragment) {
    const std::string msg = load(R"({"scene": "demo", "golden": {"fast": ["mhllcep"], "slow": ["reference"]}, )" + body + "}");
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << "expected \"" << fragment << "\" in: " << msg;
  };
  const std::string ladders = R"("reference": {"kind": "exact"}, "ladders": {"required": [100, 200, 400]})";
  const auto band = [&](const std::string& fields) { return ladders + R"(, "orders": {"bands": [{)" + fields + "}]}"; };
  // A valid card with every section loads.
  EXPECT_EQ(load(R"({"scene": "demo", "golden": {"fast": ["mhllcep"]}, )" + ladders +
                 R"(, "orders": {"acceptance": {"ladder": "required", "min_order": {"weno3": 0.8}, "why": "w"},)"
                 R"( "bands": [{"variant": "hllce-z4", "ladder": "required", "min_order": {"u": 0.7}, "why": "w"}]},)"
                 R"( "exact_bounds": [{"name": "b", "variant": "hllce", "cells": 400, "min_l1": 2, "of": "mhllcep", "why": "w"}],)"
                 R"( "report": {"rank": 1, "ladder": "required", "sections": ["scheme-level"]}})"),
            "");
  const auto card = load_scene_card(dir_.string(), "demo");
  ASSERT_EQ(card.bands.size(), 1u);
  ASSERT_EQ(card.bands[0].min_order.size(), 1u);
  EXPECT_EQ(card.bands[0].min_order[0].field, ep1d::harness::Field::u);
  EXPECT_EQ(ep1d::harness::band_id(card, card.bands[0]), "demo_hllce_z4_required");
  ASSERT_EQ(card.exact_bounds.size(), 1u);
  EXPECT_EQ(card.exact_bounds[0].l1.size(), 4u);  // a number: every measured field
  EXPECT_FALSE(card.exact_bounds[0].at_most);

  expect(R"("reference": {"kind": "exact"}, "ladders": {"required": [100, 100, 400]})", "ladders.required[1]");
  expect(R"("reference": {"kind": "exact"}, "ladders": {"required": [100]})", "ladders.required");
  expect(R"("reference": {"kind": "exact"}, "ladders": {"required": [100, -200]})", "ladders.required[1]");
  expect(R"("ladders": {"required": [100, 200]})", "needs the card's \"reference\"");
  expect(R"("reference": {"kind": "exakt"})", "did you mean \"exact\"");
  expect(R"("reference": {"kind": "fine-mesh"})", "reference.cells");
  expect(R"("ladders": {"fine": {"cells": [50, 100], "reference": {"kind": "fine-mesh", "cells": 100}}})", "ladders.fine");
  expect(R"("ladders": {"fine": {"cells": [50, 100], "reference": {"kind": "file", "golden": "hllce"}}})",
         "not one of the card's golden variants");
  expect(R"("ladders": {"fine": {"cells": [50, 100], "referense": {"kind": "exact"}}})", "ladders.fine.referense");
  expect(band(R"("variant": "mhllcep-z5", "ladder": "required", "min_order": 0.8, "why": "w")"),
         "orders.bands[0].variant: unknown variant \"mhllcep-z5\"");
  expect(band(R"("variant": "mhllcep-z5", "ladder": "required", "min_order": 0.8, "why": "w")"), "did you mean \"mhllcep-z4\"");
  expect(band(R"("variant": "mhllcep", "ladder": "requried", "min_order": 0.8, "why": "w")"), "orders.bands[0].ladder");
  expect(band(R"("variant": "mhllcep", "ladder": "requried", "min_order": 0.8, "why": "w")"), "did you mean \"required\"");
  expect(band(R"("variant": "mhllcep", "ladder": "required", "min_order": "0.8", "why": "w")"), "orders.bands[0].min_order");
  expect(band(R"("variant": "mhllcep", "ladder": "required", "min_order": {"sigma": 0.8}, "why": "w")"),
         "orders.bands[0].min_order.sigma: not a measured field");
  expect(band(R"("variant": "mhllcep", "ladder": "required", "min_order": {"rh": 0.8}, "why": "w")"), "did you mean \"rho\"");
  expect(band(R"("variant": "mhllcep", "ladder": "required", "min_order": -0.8, "why": "w")"), "orders.bands[0].min_order");
  expect(band(R"("variant": "mhllcep", "ladder": "required", "min_order": 0.8)"), "orders.bands[0].why");
  expect(band(R"("variant": "mhllcep", "ladder": "required", "min_order": 0.8, "why": "w", "wy": 1)"), "orders.bands[0].wy");
  expect(ladders + R"(, "orders": {"bands": [{"variant": "mhllcep", "ladder": "required", "min_order": 0.8, "why": "w"},)"
                   R"( {"variant": "mhllcep", "ladder": "required", "min_order": 0.7, "why": "w"}]})",
         "orders.bands[1].variant: a second band");
  expect(R"("ladders": {"fine": {"cells": [50, 100], "reference": {"kind": "fine-mesh", "cells": 400}}},)"
         R"( "orders": {"bands": [{"variant": "mhllcep", "ladder": "fine", "min_order": 0.8, "why": "w"}]})",
         "measured against the exact solution");
  expect(ladders + R"(, "orders": {"acceptance": {"ladder": "required", "min_order": {"weno": 0.8}, "why": "w"}})",
         "orders.acceptance.min_order.weno");
  expect(ladders + R"(, "orders": {"bandz": []})", "orders.bandz");
  expect(R"("exact_bounds": [{"name": "b", "variant": "mhllcep", "cells": 400, "max_l1": 1, "min_l1": 1, "why": "w"}])",
         "exact_bounds[0]: expected exactly one of");
  expect(R"("exact_bounds": [{"name": "B b", "variant": "mhllcep", "cells": 400, "max_l1": 1, "why": "w"}])",
         "exact_bounds[0].name");
  expect(R"("exact_bounds": [{"name": "b", "variant": "mhllcep", "cells": 0, "max_l1": 1, "why": "w"}])",
         "exact_bounds[0].cells");
  expect(R"("exact_bounds": [{"name": "b", "variant": "mhllcep", "cells": 400, "max_l1": 1, "of": "hlce", "why": "w"}])",
         "exact_bounds[0].of");
  expect(R"("exact_bounds": [{"name": "b", "variant": "mhllcep", "cells": 400, "max_l1": 1, "why": "w"},)"
         R"( {"name": "b", "variant": "hllce", "cells": 400, "max_l1": 1, "why": "w"}])",
         "exact_bounds[1].name");
  const auto authors = [](const std::string& table, const std::string& bounds) {
    return R"("authors": {"source": "s", "cells": [200, 400], )" + table + R"(, "bounds": )" + bounds + "}";
  };
  const std::string table = R"("l1": {"rho": [0.4, 0.2], "u": [0.2, 0.1]})";
  const std::string bound = R"([{"variant": "default", "why": "w"}])";
  EXPECT_EQ(load(R"({"scene": "demo", "golden": {"fast": ["mhllcep"]}, )" + authors(table, bound) + "}"), "");
  {
    const auto c = load_scene_card(dir_.string(), "demo");
    ASSERT_TRUE(c.authors.has_value());
    ASSERT_EQ(c.authors->l1.size(), 2u);
    EXPECT_EQ(c.authors->l1[1].field, ep1d::harness::Field::u);
    EXPECT_EQ(c.authors->l1[1].values, (std::vector<double>{0.2, 0.1}));
    EXPECT_EQ(c.authors->bounds[0].times, 1.0);
  }
  expect(authors(R"("l1": {"rho": [0.4]})", bound), "authors.l1.rho: expected 2 values");
  expect(authors(R"("l1": {"rho": [0.4, -0.2]})", bound), "authors.l1.rho[1]");
  expect(authors(R"("l1": {"sigma": [0.4, 0.2]})", bound), "authors.l1.sigma: not a measured field");
  expect(authors(R"("l1": {"rhoo": [0.4, 0.2]})", bound), "did you mean \"rho\"");
  expect(authors(R"("l1": {})", bound), "authors.l1");
  expect(authors(table, "[]"), "authors.bounds");
  expect(authors(table, R"([{"variant": "defualt", "why": "w"}])"), "authors.bounds[0].variant");
  expect(authors(table, R"([{"variant": "default", "why": "w"}, {"variant": "default", "why": "v"}])"),
         "authors.bounds[1].variant: variant \"default\" bounded twice");
  expect(authors(table, R"([{"variant": "default", "times": 0, "why": "w"}])"), "authors.bounds[0].times");
  expect(authors(table, R"([{"variant": "default"}])"), "authors.bounds[0].why");
  expect(R"("authors": {"source": "", "cells": [200, 400], )" + table + R"(, "bounds": )" + bound + "}", "authors.source");
  expect(R"("authors": {"source": "s", "cells": [400, 200], )" + table + R"(, "bounds": )" + bound + "}", "authors.cells");
  expect(ladders + R"(, "report": {"rank": 1, "ladder": "required", "sections": ["scheme-levle"]})",
         "report.sections[0]: unknown report section \"scheme-levle\"; expected \"scheme-level\" or \"work-precision\"");
  expect(ladders + R"(, "report": {"rank": 1.5, "ladder": "required", "sections": ["scheme-level"]})", "report.rank");
  expect(ladders + R"(, "report": {"rank": 1, "ladder": "fine", "sections": ["scheme-level"]})", "report.ladder");
}

}  // namespace
