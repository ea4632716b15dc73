// The `ep1d riemann` and `ep1d list` contracts (README, CONVENTIONS.md): the real executable is
// run and its output parsed, in single and batch mode, with bad inputs.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "ep1d/core/options.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/riemann/solvers.hpp"

#include "cli_runner.hpp"

namespace ep1d {
namespace {

using test::CliResult;

CliResult run(const std::vector<std::string>& args) { return test::run_cli(args); }

const std::string kCuLeft = R"({"rho": 8930, "u": 20, "p": 1e5, "s_xx": 0, "material": "copper"})";
const std::string kCuRight = R"({"rho": 8930, "u": -20, "p": 1e5, "s_xx": 0, "material": "copper"})";

TEST(CliRiemann, SingleProblemFollowsTheContract) {
  for (const char* solver : {"mhllcep", "hllce"}) {
    const CliResult r = run({"riemann", "--solver", solver, "--left", kCuLeft, "--right", kCuRight});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"solver", "wave_speeds", "u_star", "sigma_star", "left_star", "right_star", "lambda_left",
                            "lambda_right", "plastic_left", "plastic_right"})
      EXPECT_TRUE(j.contains(key)) << key;
    for (const char* key : {"rho", "u", "p", "s_xx", "e"}) {
      EXPECT_TRUE(j["left_star"].contains(key)) << key;
      EXPECT_TRUE(j["right_star"].contains(key)) << key;
    }
    EXPECT_EQ(j["solver"], solver);
    EXPECT_EQ(j["wave_speeds"], "paper");
    EXPECT_EQ(j.contains("sigma_star_right"), std::string(solver) == "hllce");
    // The CLI prints what the library computes, to the last bit (shortest round-trip digits).
    const RiemannResult lib = solve_riemann(parse_choice<RiemannSolverKind>(solver, "solver"), WaveSpeeds::paper,
                                            {8930, 20, 1e5, 0}, {8930, -20, 1e5, 0}, builtin_material("copper"),
                                            builtin_material("copper"));
    EXPECT_EQ(j["u_star"].get<double>(), lib.u_star);
    EXPECT_EQ(j["sigma_star"].get<double>(), lib.sigma_star);
    EXPECT_EQ(j["left_star"]["rho"].get<double>(), lib.left_star.rho);
  }
}

TEST(CliRiemann, BatchModeKeepsOrderAndReportsFailuresPerLine) {
  namespace fs = std::filesystem;
  const fs::path batch = fs::temp_directory_path() / ("ep1d_batch_" + std::to_string(::getpid()) + ".jsonl");
  {
    std::ofstream f(batch);
    f << R"({"left": )" << kCuLeft << R"(, "right": )" << kCuRight << "}\n";
    f << R"({"left": {"rho": -1, "u": 0, "p": 0, "material": "copper"}, "right": )" << kCuRight << "}\n";
    f << "\n";
    f << R"({"left": )" << kCuRight << R"(, "right": )" << kCuLeft << "}\n";
    f << "not json\n";
  }
  const CliResult r = run({"riemann", "--solver", "mhllcep", "--wave-speeds", "plastic-aware", "--batch", batch.string()});
  fs::remove(batch);
  EXPECT_NE(r.exit_code, 0);
  std::istringstream lines(r.out);
  std::vector<nlohmann::json> out;
  for (std::string line; std::getline(lines, line);) out.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(out.size(), 4u);  // the blank line carries no problem
  EXPECT_EQ(out[0]["wave_speeds"], "plastic-aware");
  EXPECT_TRUE(out[1].contains("error"));
  EXPECT_NE(out[1]["error"].get<std::string>().find(":2: left.rho"), std::string::npos) << out[1];
  EXPECT_TRUE(out[2].contains("u_star"));
  EXPECT_GT(out[2]["sigma_star"].get<double>(), 0.0);  // the separating problem (tension): order kept
  EXPECT_LT(out[0]["sigma_star"].get<double>(), 0.0);
  EXPECT_TRUE(out[3].contains("error"));
}

/// The "waves" array of `--solver exact` against the library's ExactSolution: x order (left side
/// outermost first, the contact, right side innermost first), sides, kinds, speeds (a jump's "speed", a
/// fan's "head"/"tail") and the state behind each wave, to the last bit (shortest round-trip digits).
void expect_waves_match(const nlohmann::json& waves, const exact::ExactSolution& x) {
  ASSERT_TRUE(waves.is_array());
  ASSERT_EQ(waves.size(), x.waves().size());
  const std::size_t nl = x.left_waves().size();
  double prev = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < waves.size(); ++i) {
    const auto& j = waves[i];
    const exact::Wave& w = x.waves()[i];
    SCOPED_TRACE("wave " + std::to_string(i) + ": " + j.dump());
    EXPECT_EQ(j["side"], i < nl ? "left" : (i == nl ? "contact" : "right"));
    EXPECT_EQ(j["kind"], std::string(name_of(w.kind)));
    const ThermoState& behind = w.kind == exact::WaveKind::contact ? x.left_star : w.behind;
    EXPECT_EQ(j["state"]["rho"].get<double>(), behind.rho);
    EXPECT_EQ(j["state"]["u"].get<double>(), behind.u);
    EXPECT_EQ(j["state"]["p"].get<double>(), behind.p);
    if (exact::is_fan(w.kind)) {
      EXPECT_FALSE(j.contains("speed"));
      EXPECT_EQ(j["head"].get<double>(), w.head);
      EXPECT_EQ(j["tail"].get<double>(), w.tail);
    } else {
      EXPECT_FALSE(j.contains("head"));
      EXPECT_EQ(j["speed"].get<double>(), w.speed());
    }
    // x order: every wave edge is at or right of the previous one
    const double left_edge = exact::is_fan(w.kind) ? std::fmin(w.head, w.tail) : w.speed();
    const double right_edge = exact::is_fan(w.kind) ? std::fmax(w.head, w.tail) : w.speed();
    EXPECT_GE(left_edge, prev);
    prev = right_edge;
  }
}

TEST(CliRiemann, ExactSolverPrintsTheWaveListInXOrder) {
  // Cu 20 m/s on Cu at -20 m/s: an elastic precursor and a plastic shock on each side.
  const CliResult r = run({"riemann", "--solver", "exact", "--left", kCuLeft, "--right", kCuRight});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("waves")) << r.out;
  const Material& cu = builtin_material("copper");
  const exact::ExactSolution x = exact::solve_exact({8930, 20, 1e5, 0}, {8930, -20, 1e5, 0}, cu, cu);
  expect_waves_match(j["waves"], x);
  ASSERT_EQ(j["waves"].size(), 5u);
  const char* kinds[] = {"elastic-shock", "plastic-shock", "contact", "plastic-shock", "elastic-shock"};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(j["waves"][i]["kind"], kinds[i]) << i;
  EXPECT_EQ(j["plastic_left"], true);
  EXPECT_EQ(j["plastic_right"], true);
  // the other solvers print no wave list
  const CliResult m = run({"riemann", "--solver", "mhllcep", "--left", kCuLeft, "--right", kCuRight});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_FALSE(nlohmann::json::parse(m.out).contains("waves"));
}

TEST(CliRiemann, ExactSolverBatchPrintsAWaveListPerLine) {
  // line 1: the shock pair; line 2: the release (elastic fan + plastic fan on each side); line 3: bad input
  namespace fs = std::filesystem;
  const fs::path batch = fs::temp_directory_path() / ("ep1d_batch_exact_" + std::to_string(::getpid()) + ".jsonl");
  {
    std::ofstream f(batch);
    f << R"({"left": )" << kCuLeft << R"(, "right": )" << kCuRight << "}\n";
    f << R"({"left": )" << kCuRight << R"(, "right": )" << kCuLeft << "}\n";
    f << R"({"left": {"rho": -1, "u": 0, "p": 0, "material": "copper"}, "right": )" << kCuRight << "}\n";
  }
  const CliResult r = run({"riemann", "--solver", "exact", "--batch", batch.string()});
  fs::remove(batch);
  EXPECT_NE(r.exit_code, 0);  // line 3
  std::istringstream lines(r.out);
  std::vector<nlohmann::json> out;
  for (std::string line; std::getline(lines, line);) out.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(out.size(), 3u);
  const Material& cu = builtin_material("copper");
  expect_waves_match(out[0]["waves"], exact::solve_exact({8930, 20, 1e5, 0}, {8930, -20, 1e5, 0}, cu, cu));
  const exact::ExactSolution rel = exact::solve_exact({8930, -20, 1e5, 0}, {8930, 20, 1e5, 0}, cu, cu);
  expect_waves_match(out[1]["waves"], rel);
  ASSERT_EQ(out[1]["waves"].size(), 5u);
  const char* kinds[] = {"elastic-rarefaction", "plastic-rarefaction", "contact", "plastic-rarefaction",
                         "elastic-rarefaction"};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(out[1]["waves"][i]["kind"], kinds[i]) << i;
  EXPECT_TRUE(out[2].contains("error"));
  EXPECT_FALSE(out[2].contains("waves"));
}

TEST(CliRiemann, BadInputExitsWithTwoAndNamesTheField) {
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{"riemann", "--solver", "roe", "--left", kCuLeft, "--right", kCuRight}, "--solver: unknown riemann solver \"roe\""},
      {{"riemann", "--solver", "mhllcep", "--wave-speeds", "fast", "--left", kCuLeft, "--right", kCuRight}, "--wave-speeds: unknown wave-speed strategy"},
      {{"riemann", "--solver", "mhllcep", "--left", kCuLeft}, "--right: missing required option"},
      {{"riemann", "--solver", "mhllcep", "--left", R"({"rho": 0, "u": 0, "p": 0, "material": "copper"})", "--right", kCuRight}, "left.rho"},
      {{"riemann", "--solver", "mhllcep", "--left", R"({"rho": 8930, "u": 0, "p": 1e5, "material": "gold"})", "--right", kCuRight}, "left.material: unknown material \"gold\""},
      {{"riemann", "--solver", "mhllcep", "--left", "{", "--right", kCuRight}, "--left: malformed JSON"},
      {{"riemann", "--solver", "mhllcep", "--left", kCuLeft, "--right", kCuRight, "--frobnicate"}, "--frobnicate: unknown option"},
      {{"riemann", "--solver", "mhllcep", "--batch", "/nonexistent/batch.jsonl"}, "cannot open file"},
  };
  for (const auto& c : cases) {
    const CliResult r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.expect;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << "stderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // Numbers JSON cannot hold are rejected by the parser, so a non-finite state cannot enter.
  EXPECT_EQ(run({"riemann", "--solver", "mhllcep", "--left", R"({"rho": NaN, "u": 0, "p": 0, "material": "copper"})", "--right", kCuRight}).exit_code, 2);
}

TEST(CliList, ListsEveryRegistryTable) {
  const CliResult r = run({"list", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["solvers"].size(), kRiemannSolvers.size());
  EXPECT_EQ(j["wave_speeds"].size(), kWaveSpeeds.size());
  EXPECT_EQ(j["materials"].size(), builtin_material_names().size());
  EXPECT_EQ(j["eos_types"].size(), 3u);
  EXPECT_EQ(j["solvers"][0]["name"], "mhllcep");
}

// Every table marks exactly one choice as the default and one as the paper's, and they are the
// choices Options{} and kPaperOptions make (read back from the options JSON every output records).
TEST(CliList, MarksTheDefaultAndThePapersChoiceInEveryTable) {
  const CliResult r = run({"list", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto def = nlohmann::json::parse(io::to_json(Options{}).dump());
  const auto paper = nlohmann::json::parse(io::to_json(kPaperOptions).dump());
  const std::pair<const char*, const char*> tables[] = {
      {"solvers", "riemann"}, {"wave_speeds", "wave_speeds"}, {"reconstructions", "reconstruction"},
      {"weights", "weights"}, {"variables", "variables"},     {"meshes", "mesh"},
      {"flattenings", "flattening"}, {"time", "time"},        {"stress_updates", "stress_update"}};
  for (const auto& [table, key] : tables) {
    int defaults = 0, papers = 0;
    for (const auto& c : j[table]) {
      if (c["default"].get<bool>()) {
        ++defaults;
        EXPECT_EQ(c["name"], def[key]) << table;
      }
      if (c["paper"].get<bool>()) {
        ++papers;
        EXPECT_EQ(c["name"], paper[key]) << table;
      }
    }
    EXPECT_EQ(defaults, 1) << table;
    EXPECT_EQ(papers, 1) << table;
  }
  // The scheme's one departure this table most needs to show: the default flattens, the paper does not.
  const CliResult text = run({"list"});
  EXPECT_NE(text.out.find("strong-shocks   [default] "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("none            [paper] "), std::string::npos) << text.out;
}

}  // namespace
}  // namespace ep1d
