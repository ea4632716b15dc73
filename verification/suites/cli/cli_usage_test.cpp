// `ep1d help` and the usage generated from the command table (verification/cli), and the nearest
// known name offered for an unknown option, command, sub-command or value, through the real
// executable: bad input still exits 2 and names the option.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "cli_runner.hpp"

namespace ep1d {
namespace {

using test::CliResult;

CliResult run(const std::vector<std::string>& args) { return test::run_cli(args); }

const std::vector<std::string> kCommands = {"riemann", "run",    "exact",  "converge", "family", "compare",
                                            "golden",  "report", "bench",  "list",     "help"};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(CliHelp, OverviewListsEveryCommand) {
  for (const std::string flag : {"--help", "-h", "help"}) {
    const std::vector<std::string> args{flag};
    const CliResult r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (const auto& c : kCommands) EXPECT_TRUE(contains(r.out, "\n  " + c + " ")) << c << " in:\n" << r.out;
  }
  const CliResult none = run({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(contains(none.err, "usage: ep1d COMMAND")) << none.err;
}

TEST(CliHelp, EveryWayOfAskingPrintsTheSameText) {
  for (const auto& c : kCommands) {
    const CliResult help = run({"help", c});
    ASSERT_EQ(help.exit_code, 0) << c << ": " << help.err;
    EXPECT_EQ(help.out.rfind("ep1d " + c + " — ", 0), 0u) << help.out;
    EXPECT_TRUE(contains(help.out, "\nusage:\n  ep1d " + c)) << help.out;
    for (const char* flag : {"--help", "-h"}) {
      const CliResult r = run({c, flag});
      EXPECT_EQ(r.exit_code, 0) << c << " " << flag << ": " << r.err;
      EXPECT_EQ(r.out, help.out) << c << " " << flag;
    }
  }
  // After a sub-command too.
  const CliResult golden = run({"help", "golden"});
  EXPECT_EQ(run({"golden", "check", "--help"}).out, golden.out);
  EXPECT_EQ(run({"family", "write", "-h"}).out, run({"help", "family"}).out);
}

TEST(CliHelp, UsageAndOptionsComeFromTheTable) {
  const CliResult converge = run({"help", "converge"});
  // A required option, an exclusive group, a repeatable option, the help strings.
  EXPECT_TRUE(contains(converge.out, "ep1d converge SCENE.json --cells N,..."));
  EXPECT_TRUE(contains(converge.out, "[--reference exact | --reference-cells N | --reference-file FILE]"));
  EXPECT_TRUE(contains(converge.out, "[--set PATH=VALUE]..."));
  EXPECT_TRUE(contains(converge.out, "[--threads N]"));
  EXPECT_TRUE(contains(converge.out, "\n  --cells N,...  "));
  EXPECT_TRUE(contains(converge.out, "comma-separated resolutions, coarse to fine\n"));
  // An option printed inside its host's brackets.
  EXPECT_TRUE(contains(run({"help", "bench"}).out, "[--report FILE [--callgrind FILE]]"));
  // One usage line per form; an option of some sub-commands says which.
  const CliResult golden = run({"help", "golden"});
  EXPECT_TRUE(contains(golden.out, "  ep1d golden check [ID|SCENE...] [--golden-dir DIR]"));
  EXPECT_TRUE(contains(golden.out, "  ep1d golden approve ID|SCENE... --reason \"...\" [--golden-dir DIR]"));
  EXPECT_TRUE(contains(golden.out, "  ep1d golden list [--golden-dir DIR] [--scenes-dir DIR]\n"));
  EXPECT_TRUE(contains(golden.out, "check, approve: only these variants"));
  const CliResult riemann = run({"help", "riemann"});
  EXPECT_TRUE(contains(riemann.out, "ep1d riemann --solver NAME [--wave-speeds NAME] --left STATE --right STATE\n"));
  EXPECT_TRUE(contains(riemann.out, "ep1d riemann --solver NAME [--wave-speeds NAME] --batch FILE\n"));
  EXPECT_TRUE(contains(riemann.out, "\nSTATE: {"));
}

TEST(CliHelp, AllAndMarkdownCoverEveryCommand) {
  const CliResult all = run({"help", "--all"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  for (const auto& c : kCommands) EXPECT_TRUE(contains(all.out, "ep1d " + c + " — ")) << c;
  const CliResult md = run({"help", "--markdown"});
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_EQ(md.out.rfind("```\n", 0), 0u);
  EXPECT_TRUE(md.out.ends_with("\n```\n"));
  for (const auto& c : kCommands) EXPECT_TRUE(contains(md.out, "\nep1d " + c + " ")) << c;
  // Aligned: every command's operands start in one column.
  EXPECT_TRUE(contains(md.out, "\nep1d run      SCENE.json"));
  EXPECT_TRUE(contains(md.out, "\nep1d converge SCENE.json"));
  EXPECT_EQ(run({"help", "--all", "--markdown"}).exit_code, 2);
}

// ---- Bad input: exit 2, the option named, the nearest name offered -------------------------------

struct BadCase {
  std::vector<std::string> args;
  std::string expect;  ///< a fragment of stderr
};

void expect_bad(const std::vector<BadCase>& cases) {
  for (const auto& c : cases) {
    const CliResult r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.expect << "\nstderr: " << r.err;
    EXPECT_TRUE(contains(r.err, c.expect)) << "expected: " << c.expect << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

const std::string kState = R"({"rho": 8930, "u": 0, "p": 1e5, "material": "copper"})";

TEST(CliSuggestions, UnknownOptions) {
  expect_bad({
      {{"riemann", "--sovler", "mhllcep", "--left", kState, "--right", kState},
       "ep1d riemann: error: --sovler: unknown option; expected one of --solver, --wave-speeds, --left, --right, "
       "--batch; did you mean \"--solver\"?\n"},
      {{"run", "piston.json", "--cels", "40"},
       "--cels: unknown option; expected one of --cells, --set, --out; did you mean \"--cells\"?"},
      {{"converge", "piston.json", "--cells", "50,100", "--thread", "2"}, "did you mean \"--threads\"?"},
      {{"golden", "check", "--golden-dri", "x"}, "did you mean \"--golden-dir\"?"},
      // Nonsense: the list alone.
      {{"run", "piston.json", "--frobnicate"}, "--frobnicate: unknown option; expected one of --cells, --set, --out\n"},
  });
}

TEST(CliSuggestions, UnknownCommandsAndSubcommands) {
  expect_bad({
      {{"rn", "piston.json"}, "ep1d: unknown command \"rn\"; expected \"riemann\", \"run\""},
      {{"rn", "piston.json"}, "; did you mean \"run\"?\n"},
      {{"converg"}, "did you mean \"converge\"?"},
      {{"help", "goldne"}, "ep1d help: error: unknown command \"goldne\"; expected \"riemann\", "},
      {{"help", "goldne"}, "; did you mean \"golden\"?\n"},
      {{"golden", "chekc"},
       "ep1d golden: error: unknown golden subcommand \"chekc\"; expected \"check\", \"approve\" or \"list\"; "
       "did you mean \"check\"?"},
      {{"family", "lsit", "f.json"},
       "unknown family subcommand \"lsit\"; expected \"list\", \"write\" or \"check\"; did you mean \"list\"?"},
      {{"golden"}, "expected a golden subcommand: \"check\", \"approve\" or \"list\""},
  });
  const CliResult r = run({"frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(contains(r.err, "did you mean")) << r.err;
}

TEST(CliSuggestions, UnknownValues) {
  const std::string piston = std::string(EP1D_SCENES_DIR) + "/piston.json";
  const std::string family = std::string(EP1D_FAMILIES_DIR) + "/impacts.json";
  const std::string aluminum = R"({"rho": 2700, "u": 0, "p": 1e5, "material": "aluminum"})";
  const std::vector<std::string> golden = {"golden", "check", "--golden-dir", EP1D_GOLDEN_DIR, "--scenes-dir",
                                           EP1D_SCENES_DIR, "--variants", "mhllcep-first-ordre", "piston"};
  expect_bad({
      {{"riemann", "--solver", "hllc", "--left", kState, "--right", kState},
       "--solver: unknown riemann solver \"hllc\"; expected \"mhllcep\", \"hllce\", \"exact\", \"hll\" or \"rusanov\"; did you mean \"hllce\"?"},
      {{"riemann", "--solver", "mhllcep", "--left", aluminum, "--right", kState}, "left.material: unknown material \"aluminum\""},
      {{"riemann", "--solver", "mhllcep", "--left", aluminum, "--right", kState}, "; did you mean \"aluminium\"?"},
      {{"run", piston, "--set", "scheme.wieghts=liu"}, "scheme.wieghts: unknown key (known here: "},
      {{"run", piston, "--set", "scheme.wieghts=liu"}, "; did you mean \"weights\"?"},
      {{"run", piston, "--set", "scheme.weights=z-sqaured"}, "scheme.weights: unknown WENO weights \"z-sqaured\""},
      {{"run", piston, "--set", "scheme.weights=z-sqaured"}, "did you mean \"z-squared\"?"},
      {{"converge", piston, "--cells", "50,100", "--normalisation", "papre"}, "did you mean \"paper\"?"},
      {golden, "--variants: unknown golden variant \"mhllcep-first-ordre\"; expected \"mhllcep\""},
      {golden, "did you mean \"mhllcep-first-order\"?"},
  });
  ASSERT_TRUE(std::filesystem::exists(family)) << family;
  expect_bad({{{"family", "check", family, "--tier", "fsat"},
               "--tier: family \"impacts\" has no tier \"fsat\"; expected \"full\", \"fast\" or \"deep\"; did you mean \"fast\"?"}});
}

TEST(CliArgs, TheTableDecidesWhatAFormTakes) {
  const std::string piston = std::string(EP1D_SCENES_DIR) + "/piston.json";
  expect_bad({
      {{"golden", "list", "--variants", "mhllcep"},
       "--variants: not an option of \"golden list\" (only of \"golden check\" and \"golden approve\")"},
      {{"golden", "list", "piston"}, "unexpected argument \"piston\""},
      {{"golden", "approve", "piston/mhllcep", "--golden-dir", "/nonexistent"}, "--reason: missing required option"},
      {{"converge", piston, "--cells", "50,100", "--reference", "exact", "--reference-file", "f.json"},
       "--reference: give only one of --reference exact, --reference-cells N, --reference-file FILE"},
      {{"converge", piston}, "--cells: missing required option"},
      {{"bench", "--callgrind", "c.json"}, "--callgrind: only with --report"},
      {{"run", piston, "--cells"}, "--cells: missing value (--cells N)"},
      {{"list", "--json=yes"}, "--json: takes no value"},
      {{"run", piston, "--out", "a.json", "--out", "b.json"}, "--out: given more than once"},
      {{"help", "run", "--all"}, "--all: not with a COMMAND"},
  });
}

TEST(CliArgs, GoldenValuesAndFilesAreBadInputNamedOnce) {
  // A non-number for a count is bad input naming the option (exit 2), not an internal error.
  const CliResult bad = run({"golden", "check", "piston/mhllcep", "--max-violations", "abc"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--max-violations"), std::string::npos) << bad.err;
  // A golden folder without tolerances.json: the message names the file once.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ep1d-no-tolerances-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const CliResult missing = run({"golden", "check", "piston/mhllcep", "--golden-dir", dir.string()});
  std::filesystem::remove_all(dir);
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  const std::string file = (dir / "tolerances.json").string();
  const auto first = missing.err.find(file);
  ASSERT_NE(first, std::string::npos) << missing.err;
  EXPECT_EQ(missing.err.find(file, first + file.size()), std::string::npos) << missing.err;
}

TEST(CliArgs, ReportChecksItsCallgrindFileBeforeWritingAnything) {
  // A missing file, and JSON that is not callgrind counts: exit 2 naming the file, and no reports
  // folder (the counts are read before the campaign starts).
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ep1d-report-callgrind-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "not-counts.json") << "{\"cells\": 400}\n";
  for (const std::string name : {"missing.json", "not-counts.json"}) {
    const std::string file = (dir / name).string();
    const CliResult r = run({"report", "--out-dir", (dir / "reports").string(), "--callgrind", file});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, file)) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "reports")) << name;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ep1d
