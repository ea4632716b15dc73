// The check library catches what it claims to (harness/riemann_checks.hpp): for every check, a test
// double that breaks exactly that invariant is caught with a message naming the check, the worst
// problem and the residual against the bound; and the Riemann protocol (riemann_protocol.hpp)
// turns every kind of bad external output into bad answers, never a pass.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "ep1d/harness/riemann_checks.hpp"
#include "ep1d/harness/riemann_protocol.hpp"

namespace ep1d::harness {
namespace {

using Mutation = std::function<void(const RiemannProblem&, RiemannAnswer&)>;

/// A built-in solver whose answers pass through a mutation: the test double of a broken solver.
class Mutant final : public RiemannSubject {
 public:
  Mutant(RiemannSolverKind s, WaveSpeeds w, Mutation m) : inner_(builtin_subject(s, w)), mutate_(std::move(m)) {}
  std::string name() const override { return "mutant of " + inner_->name(); }
  std::vector<RiemannAnswer> solve(std::span<const RiemannProblem> ps) override {
    auto answers = inner_->solve(ps);
    for (std::size_t i = 0; i < ps.size(); ++i) mutate_(ps[i], answers[i]);
    return answers;
  }

 private:
  std::unique_ptr<RiemannSubject> inner_;
  Mutation mutate_;
};

double s_yield(const Material& m) { return m.has_strength() ? 2.0 * m.yield_strength() / 3.0 : 0.0; }

// One mutation per check, each well above the check's bound and aimed at its invariant alone.
const std::map<std::string, Mutation>& mutations() {
  static const std::map<std::string, Mutation> m{
      {"fixed-point", [](const RiemannProblem& p, RiemannAnswer& a) { a.u_star += 1e-9 * (std::abs(p.left.u) + 1.0); }},
      // A bias in the direction of +x: not negated by the mirror image.
      {"mirror-symmetry", [](const RiemannProblem&, RiemannAnswer& a) { a.u_star += 1e-6; }},
      // A drag proportional to the absolute velocity: not invariant under a shift.
      {"galilean-invariance", [](const RiemannProblem& p, RiemannAnswer& a) { a.u_star += 1e-8 * (p.left.u + p.right.u); }},
      {"velocity-continuity", [](const RiemannProblem&, RiemannAnswer& a) { a.right_star->u += 1e-6; }},
      {"stress-continuity", [](const RiemannProblem&, RiemannAnswer& a) { a.sigma_star_right = a.sigma_star * (1 + 1e-9) + 1.0; }},
      {"wave-ordering", [](const RiemannProblem&, RiemannAnswer& a) { a.lambda_left = a.u_star + 1.0; }},
      {"rankine-hugoniot-mass", [](const RiemannProblem&, RiemannAnswer& a) { a.left_star->rho *= 1 + 1e-9; }},
      {"rankine-hugoniot-momentum",
       [](const RiemannProblem&, RiemannAnswer& a) {
         const double d = 1e-6 * std::abs(a.sigma_star) + 1.0;  // both sides alike: sigma stays continuous
         a.sigma_star += d;
         a.sigma_star_right = a.sigma_right() + d;
       }},
      {"star-eos", [](const RiemannProblem&, RiemannAnswer& a) { *a.left_star->e *= 1 + 1e-9; }},
      {"yield-surface", [](const RiemannProblem& p, RiemannAnswer& a) { a.left_star->s = 1.01 * s_yield(p.left_material) + 1.0; }},
      {"fluid-hllc", [](const RiemannProblem& p, RiemannAnswer& a) { a.u_star += 1e-9 * (std::abs(p.left.u) + 1.0); }},
      {"exact-shock-only", [](const RiemannProblem& p, RiemannAnswer& a) { a.u_star += 1e-7 * (std::abs(p.left.u - p.right.u) + 1.0); }},
  };
  return m;
}

/// A configuration that claims the check (so the unmutated solver passes it).
std::pair<RiemannSolverKind, WaveSpeeds> claimant(std::string_view check) {
  for (auto ws : {WaveSpeeds::paper, WaveSpeeds::exact_shock}) {
    const auto c = builtin_claims(RiemannSolverKind::mhllcep, ws);
    if (std::find(c.begin(), c.end(), check) != c.end()) return {RiemannSolverKind::mhllcep, ws};
  }
  return {RiemannSolverKind::exact, WaveSpeeds::paper};
}

class CaughtMutant : public ::testing::TestWithParam<const Check*> {};

TEST_P(CaughtMutant, FailsTheCheckItBreaksWithAClearMessage) {
  const Check& c = *GetParam();
  ASSERT_TRUE(mutations().contains(std::string(c.name))) << "no test double for check " << c.name;
  const auto [solver, ws] = claimant(c.name);
  const std::size_t n = std::min<std::size_t>(c.default_problems, 120);
  const auto honest = builtin_subject(solver, ws);
  const CheckResult ok = run_check(c, *honest, 5, n, true);
  ASSERT_TRUE(ok.passed()) << ok.message();
  Mutant broken(solver, ws, mutations().at(std::string(c.name)));
  const CheckResult r = run_check(c, broken, 5, n, true);
  EXPECT_FALSE(r.passed());
  EXPECT_TRUE(r.broken());
  EXPECT_GT(r.failures, n / 2) << r.message();  // systematic, not one unlucky problem
  EXPECT_GT(r.worst, r.bound);
  const std::string msg = r.message();
  EXPECT_NE(msg.find(std::string(c.name) + ": FAIL (claimed)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("worst at " + std::string(c.name).substr(0, 5)), std::string::npos) << msg;  // the problem's id
  EXPECT_NE(msg.find("(bound "), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(EveryCheck, CaughtMutant, ::testing::ValuesIn([] {
                           std::vector<const Check*> v;
                           for (const auto& c : riemann_checks()) v.push_back(&c);
                           return v;
                         }()),
                         [](const ::testing::TestParamInfo<const Check*>& i) {
                           std::string n(i.param->name);
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

TEST(RiemannChecks, AnUnknownCheckNameIsBadInputWithASuggestion) {
  try {
    (void)riemann_check("mirror-symetry", "--checks");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean \"mirror-symmetry\""), std::string::npos) << e.what();
    EXPECT_EQ(e.path(), "--checks");
  }
}

TEST(RiemannChecks, AQuantityTheSolverDoesNotReportMakesTheCheckNotApplicable) {
  // A solver that reports only u* and sigma* (the protocol's required keys).
  Mutant bare(RiemannSolverKind::mhllcep, WaveSpeeds::paper, [](const RiemannProblem&, RiemannAnswer& a) {
    a.left_star.reset();
    a.right_star.reset();
    a.lambda_left.reset();
    a.lambda_right.reset();
  });
  const CheckResult r = run_check(riemann_check("rankine-hugoniot-mass"), bare, 1, 20, false);
  EXPECT_FALSE(r.applicable);
  EXPECT_FALSE(r.passed());
  EXPECT_FALSE(r.broken());  // not claimed: reported, not held against it
  EXPECT_NE(r.message().find("not applicable"), std::string::npos);
  const CheckResult claimed = run_check(riemann_check("rankine-hugoniot-mass"), bare, 1, 20, true);
  EXPECT_TRUE(claimed.broken()) << claimed.message();
  // The checks that need only u* and sigma* still run.
  EXPECT_TRUE(run_check(riemann_check("mirror-symmetry"), bare, 1, 20, true).passed());
}

// ---- The protocol: bad external output is a bad answer, never a pass --------------------------------

std::vector<RiemannProblem> few() { return riemann_check("mirror-symmetry").generate(3, 4); }

std::vector<RiemannAnswer> run_command(const std::string& cmd, double timeout = 20.0) {
  const auto s = command_subject(cmd, timeout);
  const auto ps = few();
  return s->solve(ps);
}

void expect_all_bad(const std::vector<RiemannAnswer>& as, const std::string& needle) {
  ASSERT_EQ(as.size(), 4u);
  for (const auto& a : as) {
    EXPECT_FALSE(a.ok());
    EXPECT_NE(a.error.find(needle), std::string::npos) << a.error;
  }
}

TEST(RiemannProtocol, BuiltinAnswersRoundTripThroughTheLines) {
  // ep1d riemann --batch as an external command gives the built-in subject's answers bit for bit.
  const auto ps = few();
  const auto direct = builtin_subject(RiemannSolverKind::mhllcep, WaveSpeeds::paper)->solve(ps);
  const auto ext = command_subject(std::string(EP1D_CLI) + " riemann --solver mhllcep --batch /dev/stdin", 60)->solve(ps);
  ASSERT_EQ(ext.size(), direct.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ASSERT_TRUE(ext[i].ok()) << ext[i].error;
    EXPECT_EQ(ext[i].u_star, direct[i].u_star);
    EXPECT_EQ(ext[i].sigma_star, direct[i].sigma_star);
    EXPECT_EQ(ext[i].left_star->e, direct[i].left_star->e);
    EXPECT_EQ(ext[i].lambda_right, direct[i].lambda_right);
  }
}

TEST(RiemannProtocol, NoOutputMissingLinesAndCrashesAreBadAnswers) {
  expect_all_bad(run_command("cat >/dev/null"), "wrote 0 lines for 4 problems");
  expect_all_bad(run_command("exit 3"), "exit status 3");
  expect_all_bad(run_command("kill -SEGV $$"), "killed by signal 11");
  // Two good lines, then the process dies: the first two are answers, the rest say why not.
  const auto part = run_command(std::string(EP1D_CLI) + " riemann --solver mhllcep --batch /dev/stdin | head -n 2; exit 1");
  ASSERT_EQ(part.size(), 4u);
  EXPECT_FALSE(part[0].ok());  // answered, but the process failed: every answer is suspect
  EXPECT_NE(part[0].error.find("then ended with exit status 1"), std::string::npos) << part[0].error;
  EXPECT_NE(part[3].error.find("after 2 of 4 lines"), std::string::npos) << part[3].error;
}

TEST(RiemannProtocol, AHangIsKilledAtTheTimeout) {
  expect_all_bad(run_command("sleep 30", 0.5), "no answer within the timeout");
}

TEST(RiemannProtocol, MalformedLinesNameWhatIsWrong) {
  expect_all_bad(run_command("while read l; do echo 'not json'; done"), "bad answer");
  expect_all_bad(run_command(R"(while read l; do echo '{"sigma_star": 0}'; done)"), "u_star");
  expect_all_bad(run_command(R"(while read l; do echo '{"u_star": null, "sigma_star": 0}'; done)"), "u_star");
  expect_all_bad(run_command(R"(while read l; do echo '{"u_star": 0, "sigma_star": 0, "sigma_star_rigth": 0}'; done)"),
                 "did you mean \"sigma_star_right\"");
  expect_all_bad(run_command(R"(while read l; do echo '{"u_star": 0, "sigma_star": 0, "plastic_left": 1}'; done)"),
                 "expected true or false");
  expect_all_bad(run_command(R"(while read l; do echo '{"error": "no convergence"}'; done)"), "the solver reported: no convergence");
  expect_all_bad(run_command(R"(while read l; do echo '{"u_star": 0, "sigma_star": 0}'; echo '{"u_star": 0, "sigma_star": 0}'; done)"),
                 "more lines than problems");
}

TEST(RiemannProtocol, ProblemLinesCarryTheMaterialsInline) {
  const auto p = few().front();
  const auto j = problem_json(p);
  EXPECT_EQ(j.at("name"), p.id);
  EXPECT_TRUE(j.at("left").at("material").is_object());
  EXPECT_TRUE(j.at("left").at("material").contains("eos"));
  EXPECT_FALSE(j.at("left").at("material").contains("name"));
  EXPECT_EQ(j.at("right").at("s_xx").get<double>(), p.right.s);
}

}  // namespace
}  // namespace ep1d::harness
