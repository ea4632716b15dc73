// Scene cards (harness/scene_card.hpp): the repository's cards parse and match their scenes; a card
// is strict data, so every malformed card is an InputError naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/golden.hpp"
#include "ep1d/harness/scene_card.hpp"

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
    ++scenes;
  }
  EXPECT_GE(scenes, 7u);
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

}  // namespace
