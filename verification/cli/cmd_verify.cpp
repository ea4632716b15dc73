// ep1d verify — run the harness's checks on a solver: a built-in one, or an external command that
// speaks the Riemann protocol (ep1d/harness/riemann_protocol.hpp, README "Verifying your solver").
// Prints one line per check; --markdown / --out write the report card. Exit 1 when a check the
// solver claims does not pass.
#include <array>
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/harness/riemann_checks.hpp"
#include "ep1d/harness/riemann_protocol.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 11> kOptions{{
    {.name = "solver", .value = "NAME", .help = "a built-in Riemann solver (ep1d list); claims: what ep1d list says it satisfies",
     .group = "subject"},
    {.name = "command", .value = "\"CMD ARGS\"",
     .help = "an external solver: run with sh -c, problem lines on stdin, one answer line per problem on stdout",
     .group = "subject"},
    {.name = "wave-speeds", .value = "NAME", .help = "the built-in solver's wave-speed strategy (default: paper)", .inside = "solver"},
    {.name = "claims", .value = "CHECK,...", .help = "the checks the solver claims (default: none for a command)", .group = "claims"},
    {.name = "capabilities", .value = "FILE", .help = "JSON {\"solver\": NAME, \"claims\": [CHECK, ...]}", .group = "claims"},
    {.name = "checks", .value = "CHECK,...", .help = "run only these checks (default: all)"},
    {.name = "seed", .value = "N", .help = "seed of the problem generators (default 20190601)"},
    {.name = "scale", .value = "X", .help = "multiply every check's problem count (default 1; 0.1 for a quick look)"},
    {.name = "timeout", .value = "SECONDS", .help = "per batch of one check, for a command (default 60)"},
    {.name = "out", .value = "FILE", .help = "the report card as JSON (written atomically)"},
    {.name = "markdown", .value = "FILE", .help = "the report card as Markdown (written atomically)"},
}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "riemann", .subcommand = true}}};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) v.push_back(item);
  return v;
}

double parse_positive(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(x > 0) || !std::isfinite(x)) throw InputError(option, "expected a number > 0, got \"" + text + "\"");
  return x;
}

std::vector<std::string> capabilities(const std::string& file) {
  const io::Json j = io::read_json_file(file);
  try {
    io::ObjectReader r(j, "");
    (void)r.optional_string("solver");
    const io::Json& claims = r.at("claims");
    if (!claims.is_array()) throw InputError("claims", "expected an array of check names");
    std::vector<std::string> v;
    for (std::size_t i = 0; i < claims.size(); ++i) {
      if (!claims[i].is_string()) throw InputError(io::index_path("claims", i), "expected a check name");
      v.push_back(claims[i].get<std::string>());
      (void)harness::riemann_check(v.back(), io::index_path("claims", i));
    }
    r.finish();
    return v;
  } catch (const InputError& e) {
    throw e.in_file(file);
  }
}

int run(std::span<const std::string> argv) {
  const Args args(argv, kVerifyCommand);
  const auto solver_name = args.value("solver");
  const auto command = args.value("command");
  if (!solver_name && !command) throw InputError("--solver", "give the solver to verify: --solver NAME or --command \"CMD\"");
  if (args.value("wave-speeds") && !solver_name) throw InputError("--wave-speeds", "only with --solver");
  if (args.value("timeout") && !command) throw InputError("--timeout", "only with --command");

  harness::VerifyOptions o;
  if (const auto s = args.value("seed")) o.seed = parse_count(*s, "--seed");
  if (const auto s = args.value("scale")) o.problems_scale = parse_positive(*s, "--scale");
  if (const auto s = args.value("checks")) {
    o.checks = split(*s);
    for (const auto& c : o.checks) (void)harness::riemann_check(c, "--checks");
  }
  std::unique_ptr<harness::RiemannSubject> subject;
  if (solver_name) {
    const auto kind = parse_choice<RiemannSolverKind>(*solver_name, "--solver");
    const auto ws = parse_choice<WaveSpeeds>(args.value("wave-speeds").value_or("paper"), "--wave-speeds");
    subject = harness::builtin_subject(kind, ws);
    o.claims = harness::builtin_claims(kind, ws);
  } else {
    const double timeout = args.value("timeout") ? parse_positive(*args.value("timeout"), "--timeout") : 60.0;
    subject = harness::command_subject(*command, timeout);
  }
  if (const auto c = args.value("claims")) {
    o.claims = split(*c);
    for (const auto& name : o.claims) (void)harness::riemann_check(name, "--claims");
  }
  if (const auto f = args.value("capabilities")) o.claims = capabilities(*f);

  const harness::RiemannCard card = harness::verify_riemann(*subject, o);
  // Everything is computed before anything is written: a bad subject leaves no half-written card.
  if (const auto f = args.value("out")) io::write_file_atomic(*f, harness::to_json(card).dump(1) + "\n");
  if (const auto f = args.value("markdown")) io::write_file_atomic(*f, harness::to_markdown(card));
  std::cout << "ep1d verify riemann: " << card.solver << "\n";
  for (const auto& r : card.checks) std::cout << "  " << r.message() << "\n";
  std::cout << (card.broken() ? "a claimed check fails\n" : "every claimed check passes\n");
  return card.broken() ? kExitCheckFailed : kExitOk;
}

/// The help's notes: the check names from the check table (one home), wrapped.
std::string make_notes() {
  std::string s = "CHECK:", line = s;
  for (const auto& c : harness::riemann_checks()) {
    if (line.size() + c.name.size() + 1 > 98) {
      s += "\n ";
      line = " ";
    }
    s += " " + std::string(c.name);
    line += " " + std::string(c.name);
  }
  return s + "\n(what each asserts, and its bound: the report card; the protocol: README.md, \"Verifying your solver\")";
}
const std::string kNotes = make_notes();

}  // namespace

const Command kVerifyCommand{
    "verify", "run the invariant checks on a Riemann solver (built-in, or an external command) and write its report card",
    kForms, kOptions,
    kNotes,
    run};

}  // namespace ep1d::cli
