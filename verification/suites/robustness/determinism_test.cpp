// Determinism and atomic outputs.
// - Two runs of a scene give byte-identical output JSON apart from the timing fields: two `ep1d run`
//   processes, and two in-process runs on concurrent threads (no hidden shared state).
// - Outputs are written atomically (io::write_file_atomic: temporary file in the target's folder,
//   then rename): a run that blows up, or is killed while it computes, leaves no output and no
//   temporary file, and an existing output file is left as it was. (A kill during the final write
//   itself - microseconds - can leave the temporary "FILE.tmp.PID", never a partial FILE.)
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/parallel.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"
#include "robustness_support.hpp"

namespace ep1d {
namespace {

std::string slurp(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The output text up to the timing object (the last key of `ep1d run`'s output), and the check
/// that nothing but timing follows it.
std::string without_timing(const std::string& text) {
  const auto k = text.rfind(",\"timing\":{");
  EXPECT_NE(k, std::string::npos) << "no timing object";
  EXPECT_EQ(text.find('}', text.find('}', k) + 1) + 2, text.size()) << "timing is not the last key";
  return text.substr(0, k);
}

struct DeterminismCase {
  std::string scene;  // path relative to the scenes folder
  std::vector<std::string> extra;
};

class Determinism : public ::testing::TestWithParam<DeterminismCase> {};

TEST_P(Determinism, TwoProcessesWriteByteIdenticalOutputsApartFromTiming) {
  const auto& c = GetParam();
  test::ScratchDir dir;
  std::vector<std::string> texts;
  for (const char* out : {"a.json", "b.json"}) {
    std::vector<std::string> args{"run", std::string(EP1D_SCENES_DIR) + "/" + c.scene, "--out", dir.file(out)};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const auto r = test::run_cli(args, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    texts.push_back(slurp(dir.file(out)));
  }
  ASSERT_GT(texts[0].size(), 1000u);
  EXPECT_EQ(without_timing(texts[0]), without_timing(texts[1]));
  // The timing fields are the only ones allowed to differ: parsed, with them removed, equal.
  auto a = io::OrderedJson::parse(texts[0]), b = io::OrderedJson::parse(texts[1]);
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a, b);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Determinism,
    ::testing::Values(DeterminismCase{"impact-plastic.json", {"--cells", "200"}},
                      DeterminismCase{"hard/gas-drives-copper.json", {}},
                      DeterminismCase{"hard/toro-3.json", {"--set", "scheme.riemann=hllce"}},
                      DeterminismCase{"accuracy.json", {"--cells", "50", "--set", "t_end=2e-5"}}),
    [](const ::testing::TestParamInfo<DeterminismCase>& p) { return "case" + std::to_string(p.index); });

TEST(Determinism, ConcurrentInProcessRunsAreIdentical) {
  // Four runs of one scene on two threads (the report runs scenes this way): identical documents.
  const scheme::Scene sc = test::load_hard_scene("overdriven-cu-al", {}, 200);
  std::vector<std::string> docs(4);
  std::vector<std::function<void()>> jobs;
  for (std::size_t k = 0; k < docs.size(); ++k)
    jobs.emplace_back([&, k] {
      auto j = io::run_to_json(scheme::run(sc));
      j.erase("timing");
      docs[k] = j.dump();
    });
  harness::run_parallel(jobs, 2);
  for (std::size_t k = 1; k < docs.size(); ++k) EXPECT_EQ(docs[k], docs[0]) << "run " << k;
}

TEST(Determinism, ExactOutputsAreByteIdentical) {
  test::ScratchDir dir;
  for (const char* out : {"a.json", "b.json"}) {
    const auto r = test::run_cli({"exact", test::hard_scene_path("overdriven-al-al"), "--out", dir.file(out)}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(slurp(dir.file("a.json")), slurp(dir.file("b.json")));
}

// ---- Atomic outputs ----

TEST(AtomicOutput, ABlowUpLeavesNoOutputAndNoTemporaryFile) {
  test::ScratchDir dir;
  const auto r = test::run_cli({"run", test::hard_scene_path("tension-beyond-eos"), "--out", dir.file("out.json")}, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  // The node form of the diagnostic (CONVENTIONS "Errors"): the first node with no finite solution.
  EXPECT_NE(r.err.find("ep1d run: blow-up: blow-up at node "), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(dir.entries().empty()) << dir.entries().front();
}

TEST(AtomicOutput, ABlowUpLeavesAnExistingOutputUntouched) {
  test::ScratchDir dir;
  dir.write("out.json", "previous result\n");
  const auto r = test::run_cli({"run", test::hard_scene_path("tension-beyond-eos"), "--set", "layers[0].initial.u=-2000",
                                "--set", "layers[1].initial.u=2000", "--out", dir.file("out.json")},
                               dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.json"});
  EXPECT_EQ(slurp(dir.file("out.json")), "previous result\n");
}

/// Starts `ep1d ARGS...` (stdout/stderr to /dev/null) and returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string cli = EP1D_CLI;
    argv.push_back(cli.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

TEST(AtomicOutput, AKilledRunLeavesNoOutputAndNoTemporaryFile) {
  // The N = 20000 piston runs for minutes; killed after 0.3 s and 1 s (SIGKILL: no clean-up code
  // runs) and after 0.5 s (SIGTERM), it must leave the folder as it was: empty, or the previous
  // output untouched.
  for (const auto& [delay_ms, sig, previous] :
       {std::tuple{300, SIGKILL, false}, std::tuple{1000, SIGKILL, true}, std::tuple{500, SIGTERM, true}}) {
    test::ScratchDir dir;
    if (previous) dir.write("out.json", "previous result\n");
    const pid_t pid = spawn({"run", test::hard_scene_path("piston-fine"), "--out", dir.file("out.json")});
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ASSERT_EQ(::kill(pid, sig), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed (status " << status << ")";
    EXPECT_EQ(WTERMSIG(status), sig);
    if (previous) {
      EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.json"});
      EXPECT_EQ(slurp(dir.file("out.json")), "previous result\n");
    } else {
      EXPECT_TRUE(dir.entries().empty()) << dir.entries().front();
    }
  }
}

TEST(AtomicOutput, AnUnwritableTargetIsABadInputAndLeavesNothing) {
  test::ScratchDir dir;
  const std::string target = dir.file("missing-folder/out.json");
  const auto r = test::run_cli({"run", test::hard_scene_path("sod"), "--cells", "20", "--out", target}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_TRUE(dir.entries().empty());
  // And in process: write_file_atomic replaces a file whole.
  io::write_file_atomic(dir.file("f.txt"), "one\n");
  io::write_file_atomic(dir.file("f.txt"), "two\n");
  EXPECT_EQ(slurp(dir.file("f.txt")), "two\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"f.txt"});
}

}  // namespace
}  // namespace ep1d
