// `ep1d verify riemann` through the real executable: the built-in solvers' cards, the worked
// external example (verification/examples/python-hll, Python speaking the Riemann protocol) with
// the card it must get, ep1d itself as an external command, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "ep1d/harness/riemann_checks.hpp"
#include "ep1d/harness/riemann_protocol.hpp"

namespace ep1d {
namespace {

namespace fs = std::filesystem;
using test::CliResult;
using test::run_cli;

const std::string kExample = fs::path(EP1D_SCENES_DIR).parent_path() / "examples" / "python-hll";
const std::string kPythonCommand = "/usr/bin/python3 " + test::shell_quote(kExample + "/hll_riemann.py");
const std::string kSchemeExample = fs::path(EP1D_SCENES_DIR).parent_path() / "examples" / "python-godunov";
const std::string kSchemeCommand =
    "/usr/bin/python3 " + test::shell_quote(kSchemeExample + "/godunov_scheme.py") + " {scene} {cells} {out}";
const std::string kScenes = EP1D_SCENES_DIR;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ep1d-verify-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

nlohmann::json read(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

/// check name -> {claimed, passed}
std::map<std::string, std::pair<bool, bool>> verdicts(const nlohmann::json& card) {
  std::map<std::string, std::pair<bool, bool>> m;
  for (const auto& c : card.at("checks")) m[c.at("check")] = {c.at("claimed"), c.at("passed")};
  return m;
}

TEST(CliVerify, BuiltinSolverWritesItsCardAndPassesItsClaims) {
  const fs::path d = temp_dir("builtin");
  const CliResult r = run_cli({"verify", "riemann", "--solver", "mhllcep", "--scale", "0.2", "--out", (d / "card.json").string(),
                               "--markdown", (d / "card.md").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("every claimed check passes"), std::string::npos) << r.out;
  const auto card = read(d / "card.json");
  EXPECT_FALSE(card.at("broken").get<bool>());
  EXPECT_EQ(card.at("checks").size(), 12u);
  EXPECT_EQ(card.at("accuracy").size(), 10u);  // seven classes, and the impacts in three speed ranges
  EXPECT_TRUE(card.contains("provenance"));
  const auto v = verdicts(card);
  EXPECT_EQ(v.at("stress-continuity"), std::make_pair(true, true));
  EXPECT_EQ(v.at("exact-shock-only"), std::make_pair(false, false));  // with the paper's speeds
  std::ifstream md(d / "card.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("# Riemann report card: mhllcep (paper)"), std::string::npos);
  EXPECT_NE(text.find("| stress-continuity | yes |"), std::string::npos) << text;
  fs::remove_all(d);
}

TEST(CliVerify, AClaimThatFailsExitsOneAndNamesTheCheck) {
  // HLLCE carries p* continuous, so its sigma* jumps at a contact between two yielded metals.
  const CliResult r = run_cli({"verify", "riemann", "--solver", "hllce", "--claims", "stress-continuity", "--scale", "0.2"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("stress-continuity: FAIL (claimed)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("worst at stress-continuity/"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a claimed check fails"), std::string::npos) << r.out;
}

TEST(CliVerify, ThePythonExampleGetsTheCardItMust) {
  const fs::path d = temp_dir("python");
  const CliResult r = run_cli({"verify", "riemann", "--command", kPythonCommand, "--capabilities", kExample + "/capabilities.json",
                               "--out", (d / "card.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto v = verdicts(read(d / "card.json"));
  for (const char* claimed : {"fixed-point", "mirror-symmetry", "galilean-invariance", "velocity-continuity",
                              "stress-continuity", "rankine-hugoniot-momentum", "star-eos", "yield-surface"})
    EXPECT_EQ(v.at(claimed), std::make_pair(true, true)) << claimed;
  // What a two-wave solver without a contact wave must fail: one density for both materials breaks
  // the mass jump across each wave; it is not HLLC in the fluid limit, nor exact on shocks; and the
  // acoustic waves do not bound the contact in strong gas rarefactions.
  for (const char* fails : {"rankine-hugoniot-mass", "fluid-hllc", "exact-shock-only", "wave-ordering"})
    EXPECT_EQ(v.at(fails), std::make_pair(false, false)) << fails;
  // Claiming one of them makes the verification fail.
  const CliResult claimed = run_cli({"verify", "riemann", "--command", kPythonCommand, "--claims", "rankine-hugoniot-mass",
                                     "--checks", "rankine-hugoniot-mass", "--scale", "0.2"});
  EXPECT_EQ(claimed.exit_code, 1) << claimed.out << claimed.err;
  EXPECT_NE(claimed.out.find("rankine-hugoniot-mass: FAIL (claimed)"), std::string::npos) << claimed.out;
  fs::remove_all(d);
}

TEST(CliVerify, Ep1dAsAnExternalCommandGetsTheBuiltinCard) {
  const fs::path d = temp_dir("self");
  const std::string self = test::shell_quote(EP1D_CLI) + " riemann --solver mhllcep --batch /dev/stdin";
  const CliResult a = run_cli({"verify", "riemann", "--solver", "mhllcep", "--scale", "0.1", "--out", (d / "a.json").string()});
  const CliResult b = run_cli({"verify", "riemann", "--command", self, "--scale", "0.1", "--out", (d / "b.json").string()});
  ASSERT_EQ(a.exit_code, 0) << a.out << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.out << b.err;  // no claims for a command: nothing to break
  const auto ca = read(d / "a.json"), cb = read(d / "b.json");
  for (std::size_t i = 0; i < ca.at("checks").size(); ++i) {
    EXPECT_EQ(ca["checks"][i]["worst"], cb["checks"][i]["worst"]) << ca["checks"][i]["check"];
    EXPECT_EQ(ca["checks"][i]["passed"], cb["checks"][i]["passed"]) << ca["checks"][i]["check"];
  }
  fs::remove_all(d);
}

TEST(CliVerify, ThePythonSchemeGetsTheCardItMust) {
  // A first-order Lagrangian Godunov scheme (verification/examples/python-godunov): L1 orders ~0.5 on
  // discontinuous solutions, as ep1d's own first-order scheme (the band 0.4 of its convergence
  // tests; measured 0.50 .. 0.61 on the four Riemann scenes, N = 100 .. 1600), mass to round-off.
  const fs::path d = temp_dir("scheme");
  const CliResult r = run_cli({"verify", "scheme", "--command", kSchemeCommand, kScenes + "/impact-elastic.json",
                               kScenes + "/impact-plastic.json", "--cells", "100,200,400", "--min-order", "0.4", "--threads",
                               "2", "--out", (d / "card.json").string(), "--markdown", (d / "card.md").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto card = read(d / "card.json");
  ASSERT_EQ(card.at("studies").size(), 2u);
  for (const auto& st : card.at("studies")) {
    for (const char* f : {"u", "sigma"}) {
      const auto& l1 = st.at("fields").at(f).at("L1");
      EXPECT_LT(l1[2].get<double>(), l1[0].get<double>()) << st.at("scene") << " " << f;
      EXPECT_GE(st.at("fields").at(f).at("fit_order").get<double>(), 0.4) << st.at("scene") << " " << f;
    }
    for (const auto& m : st.at("mass_error")) EXPECT_LT(std::abs(m.get<double>()), 1e-13);  // a Lagrangian scheme keeps mass
    EXPECT_GE(st.at("plateaus").size(), 4u);
    EXPECT_TRUE(st.at("options").is_null());  // an external code's options are its own
  }
  // It is not a second-order scheme: asking for 0.9 fails.
  const CliResult strict = run_cli({"verify", "scheme", "--command", kSchemeCommand, kScenes + "/impact-elastic.json",
                                    "--cells", "100,200", "--min-order", "0.9"});
  EXPECT_EQ(strict.exit_code, 1) << strict.out << strict.err;
  EXPECT_NE(strict.out.find("below the minimum"), std::string::npos) << strict.out;
  fs::remove_all(d);
}

TEST(CliVerify, TheSchemeProtocolRunsOnTheFamilies) {
  // Family members are generated in memory and handed to the code as scene files like any other:
  // a metal-fluid member (stiffened-gas water) and impacts with transmissive ends.
  const fs::path d = temp_dir("family");
  const CliResult r = run_cli({"verify", "scheme", "--command", kSchemeCommand, "--family",
                               std::string(EP1D_FAMILIES_DIR) + "/impacts.json", "--member", "metal-fluid/", "--member",
                               "impact/tantalum", "--sample", "2", "--cells", "100,200,400", "--min-order", "0.4", "--out",
                               (d / "card.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto card = read(d / "card.json");
  ASSERT_EQ(card.at("studies").size(), 2u);
  for (const auto& st : card.at("studies")) {
    const std::string name = st.at("scene_file");
    EXPECT_TRUE(name.rfind("metal-fluid/", 0) == 0 || name.rfind("impact/tantalum", 0) == 0) << name;
    EXPECT_GE(st.at("plateaus").size(), 3u) << name;
  }
  fs::remove_all(d);
  const CliResult bad = run_cli({"verify", "scheme", "--command", kSchemeCommand, "--family",
                                 std::string(EP1D_FAMILIES_DIR) + "/impacts.json", "--member", "no-such-member"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no member"), std::string::npos) << bad.err;
}

TEST(CliVerify, ASchemeThatFailsIsReportedWithSceneAndResolution) {
  const std::string scene = kScenes + "/impact-elastic.json";
  struct Case {
    std::string command, needle;
  };
  const Case cases[] = {
      // (levels run finest first: the message names the first level to fail)
      {"exit 3; : {scene} {cells} {out}", ": the command ended with exit status 3"},
      {"true {scene} {cells} {out}", "the command wrote no"},
      {R"(echo '{"cells": {"x": [0], "dx": [1, 2], "rho": [1], "u": [0], "p": [0], "s_xx": [0]}}' > {out}; : {scene} {cells})",
       "cells.dx: 2 values for 1 cells"},
      {"echo broken > {out}; : {scene} {cells}", "malformed JSON"},
      {"sleep 30; : {scene} {cells} {out}", "did not finish within"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_cli({"verify", "scheme", "--command", c.command, scene, "--cells", "100,200", "--timeout", "1"});
    EXPECT_EQ(r.exit_code, 1) << c.command << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find(c.needle), std::string::npos) << c.command << "\n" << r.out;
    EXPECT_NE(r.out.find("the code failed on a scene"), std::string::npos) << r.out;
  }
}

/// A built-in configuration's row in the league table as the library predicts it: it holds the
/// checks it claims and fails every other (builtin_claims, held to the measurement both ways by
/// riemann_family_test.cpp), none of them a claimed failure.
std::string predicted_league_row(RiemannSolverKind solver, WaveSpeeds ws) {
  const std::vector<std::string> claims = harness::builtin_claims(solver, ws);
  std::string fails;
  for (const harness::Check& c : harness::riemann_checks())
    if (std::find(claims.begin(), claims.end(), c.name) == claims.end())
      fails += (fails.empty() ? "" : ", ") + std::string(c.name);
  return "| " + harness::builtin_subject(solver, ws)->name() + " | " + std::to_string(claims.size()) + " / " +
         std::to_string(harness::riemann_checks().size()) + " | " + (fails.empty() ? "–" : fails) + " |";
}

TEST(CliVerify, TheLeagueTablePutsBuiltinAndExternalSolversSideBySide) {
  const fs::path d = temp_dir("league");
  const CliResult r = run_cli({"verify", "league", "--solvers", "mhllcep,hllce/plastic-aware", "--external",
                               "python-hll=" + kPythonCommand, "--scale", "0.1", "--out", (d / "league.json").string(),
                               "--markdown", (d / "league.md").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;  // no claim of any of them fails
  const auto j = read(d / "league.json");
  ASSERT_EQ(j.at("league").size(), 3u);
  EXPECT_EQ(j["league"][1]["solver"], harness::builtin_subject(RiemannSolverKind::hllce, WaveSpeeds::plastic_aware)->name());
  EXPECT_EQ(j["league"][2]["solver"], "python-hll (external)");
  std::ifstream md(d / "league.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find(predicted_league_row(RiemannSolverKind::mhllcep, WaveSpeeds::paper)), std::string::npos) << text;
  EXPECT_NE(text.find(predicted_league_row(RiemannSolverKind::hllce, WaveSpeeds::plastic_aware)), std::string::npos) << text;
  EXPECT_NE(text.find("| python-hll (external) |"), std::string::npos) << text;
  EXPECT_NE(text.find("σ* impact 800–1500 m/s"), std::string::npos) << text;
  fs::remove_all(d);
  const CliResult bad = run_cli({"verify", "league", "--external", "no-command-here"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("expected LABEL=CMD"), std::string::npos) << bad.err;
}

TEST(CliVerify, BadInputIsExitTwoAndWritesNothing) {
  const fs::path d = temp_dir("bad");
  const std::string out = (d / "card.json").string();
  struct Case {
    std::vector<std::string> args;
    std::string needle;
  };
  const Case cases[] = {
      {{"verify", "riemann", "--out", out}, "--solver NAME or --command"},
      {{"verify", "riemann", "--solver", "mhllcep", "--command", "cat", "--out", out}, "--command"},
      {{"verify", "riemann", "--solver", "mhlcep", "--out", out}, "did you mean \"mhllcep\""},
      {{"verify", "riemann", "--solver", "mhllcep", "--checks", "mirror-symetry", "--out", out}, "did you mean \"mirror-symmetry\""},
      {{"verify", "riemann", "--solver", "mhllcep", "--scale", "-1", "--out", out}, "--scale"},
      {{"verify", "riemann", "--command", "cat", "--wave-speeds", "paper", "--out", out}, "--wave-speeds"},
      {{"verify", "riemann", "--command", "cat", "--capabilities", (d / "missing.json").string(), "--out", out}, "missing.json"},
      {{"verify", "scheme", "--solver", "mhllcep"}, "--solver"},
      {{"verify", "scheme", "--command", "x {scene} {cells}", kScenes + "/piston.json", "--out", out}, "{out}"},
      {{"verify", "scheme", "--command", "x {scene} {cells} {out}", "--out", out}, "at least one"},
      {{"verify", "scheme", "--command", "x {scene} {cells} {out}", kScenes + "/accuracy.json", "--out", out}, "periodic"},
      {{"verify", "rieman", "--solver", "mhllcep"}, "did you mean \"riemann\""},
  };
  for (const Case& c : cases) {
    const CliResult r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.needle << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.needle;
  }
  std::ofstream(d / "caps.json") << R"({"claims": ["fixed-point", "mirror-symetry"]})";
  const CliResult r = run_cli({"verify", "riemann", "--command", "cat", "--capabilities", (d / "caps.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("caps.json: claims[1]"), std::string::npos) << r.err;
  fs::remove_all(d);
}

}  // namespace
}  // namespace ep1d
