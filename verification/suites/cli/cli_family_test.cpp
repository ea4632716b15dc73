// `ep1d family check` and its stale-shortfall rule (cmd_family.cpp; harness/families.hpp,
// stale_shortfalls), through the real executable: a recorded shortfall that concerns no miss fails a
// run over the whole tier with the default scheme, and only such a run, since a run narrowed by
// --member, --sample, --cells or --set does not see every miss a shortfall may concern.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace ep1d {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::run_cli;

// One member that meets every criterion of the fast tier (400, 800, 1600 cells; about a second),
// the whole of the tier in the family written below.
constexpr const char* kMember = "impact/aluminium-beryllium/elastic";

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

class FamilyStale : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ep1d-family-stale-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ifstream in(std::string(EP1D_FAMILIES_DIR) + "/impacts.json");
    ASSERT_TRUE(in) << "impacts.json";
    nlohmann::ordered_json fam = nlohmann::ordered_json::parse(in);
    // The fast tier is the one passing member, and its only shortfall a plateau one for region 0,
    // which excuses nothing (the other members' fast shortfalls go with them).
    fam["tiers"]["fast"].erase("sample");
    fam["tiers"]["fast"]["members"] = {kMember};
    nlohmann::ordered_json kept = nlohmann::ordered_json::array();
    for (const auto& s : fam["shortfalls"])
      if (s.at("tier") != "fast") kept.push_back(s);
    fam["shortfalls"] = kept;
    fam["shortfalls"].push_back({{"tier", "fast"}, {"member", kMember}, {"criterion", "plateau"}, {"region", 0},
                                 {"bound", 1e-3}, {"measured", 1e-3}, {"reason", "planted by cli_family_test"}});
    std::ofstream(dir_ / "family.json") << fam.dump(1) << "\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliResult check(std::vector<std::string> extra) const {
    std::vector<std::string> args = {"family", "check", (dir_ / "family.json").string(), "--tier", "fast",
                                     "--out", (dir_ / "check.json").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args, dir_);
  }
  nlohmann::json result() const {
    std::ifstream in(dir_ / "check.json");
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
};

TEST_F(FamilyStale, TheWholeTierFailsOnAShortfallThatConcernsNoMiss) {
  const CliResult r = check({});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "1 passed, 0 failed")) << r.out;
  EXPECT_TRUE(contains(r.out, "1 stale shortfall")) << r.out;
  EXPECT_TRUE(contains(r.out, std::string("fast, `") + kMember + "`, plateau, region 0 (bound 0.001)")) << r.out;
  const nlohmann::json stale = result().at("stale_shortfalls");
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0].at("member"), kMember);
  EXPECT_EQ(stale[0].at("region"), 0);
  EXPECT_EQ(stale[0].at("reason"), "planted by cli_family_test");
}

TEST_F(FamilyStale, ANarrowedRunDoesNotJudgeStaleness) {
  // The member selected by prefix, and the default scheme set explicitly: neither run is the whole
  // tier with the default scheme, so the same shortfall is not judged and the passing member passes.
  for (const std::vector<std::string>& narrowed :
       {std::vector<std::string>{"--member", kMember}, std::vector<std::string>{"--set", "scheme.cfl=0.5"}}) {
    const CliResult r = check(narrowed);
    EXPECT_EQ(r.exit_code, 0) << narrowed[0] << "\n" << r.out << r.err;
    EXPECT_FALSE(contains(r.out, "stale")) << r.out;
    EXPECT_TRUE(result().at("stale_shortfalls").empty()) << narrowed[0];
  }
}

}  // namespace
}  // namespace ep1d
