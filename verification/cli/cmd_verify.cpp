// ep1d verify — run the harness's checks on a solver: a built-in one, or an external command that
// speaks the Riemann protocol (ep1d/harness/riemann_protocol.hpp, README "Verifying your solver").
// Prints one line per check; --markdown / --out write the report card. Exit 1 when a check the
// solver claims does not pass.
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <unistd.h>
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/harness/riemann_checks.hpp"
#include "ep1d/harness/riemann_protocol.hpp"
#include "ep1d/harness/scheme_protocol.hpp"
#include "ep1d/harness/study.hpp"
#include "ep1d/harness/convergence.hpp"
#include "ep1d/harness/families.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 20> kOptions{{
    {.name = "solver", .value = "NAME", .help = "a built-in Riemann solver (ep1d list); claims: what ep1d list says it satisfies",
     .forms = "riemann", .group = "subject"},
    {.name = "command", .value = "\"CMD ARGS\"",
     .help = "riemann: an external solver, problem lines on stdin, one answer line per problem on stdout; scheme: "
             "the code to run, with {scene}, {cells} and {out} in its arguments",
     .forms = "riemann scheme", .group = "subject"},
    {.name = "wave-speeds", .value = "NAME", .help = "the built-in solver's wave-speed strategy (default: paper)",
     .forms = "riemann", .inside = "solver"},
    {.name = "claims", .value = "CHECK,...", .help = "the checks the solver claims (default: none for a command)",
     .forms = "riemann", .group = "claims"},
    {.name = "capabilities", .value = "FILE", .help = "JSON {\"solver\": NAME, \"claims\": [CHECK, ...]}", .forms = "riemann",
     .group = "claims"},
    {.name = "checks", .value = "CHECK,...", .help = "run only these checks (default: all)", .forms = "riemann"},
    {.name = "solvers", .value = "NAME[/SPEEDS],...",
     .help = "built-in solvers, each with a wave-speed strategy (default: every solver with paper speeds, and "
             "mhllcep with the other strategies; none when --external is given)",
     .forms = "league"},
    {.name = "external", .value = "LABEL=CMD", .help = "an external solver speaking the Riemann protocol", .repeatable = true,
     .forms = "league"},
    {.name = "seed", .value = "N", .help = "seed of the problem generators (default 20190601)", .forms = "riemann league"},
    {.name = "scale", .value = "X", .help = "multiply every check's problem count (default 1; 0.1 for a quick look)",
     .forms = "riemann league"},
    {.name = "cells", .value = "N,...", .help = "the ladder, coarse to fine (default 100,200,400,800)", .forms = "scheme"},
    {.name = "family", .value = "FAMILY.json", .help = "also every member of a scene family (verification/families)",
     .forms = "scheme"},
    {.name = "member", .value = "PREFIX", .help = "only the family's members whose names start with PREFIX",
     .repeatable = true, .forms = "scheme", .inside = "family"},
    {.name = "sample", .value = "K", .help = "K members spread over the family (first, last, evenly between)",
     .forms = "scheme", .inside = "family"},
    {.name = "min-order", .value = "X",
     .help = "exit 1 when the fitted L1 order of u or sigma on a scene is below X (default: report only)", .forms = "scheme"},
    {.name = "threads", .value = "N", .help = "runs in parallel (default 1)", .forms = "scheme"},
    {.name = "work-dir", .value = "DIR", .help = "where the scene and output files go (default: a temporary folder, removed)",
     .forms = "scheme"},
    {.name = "timeout", .value = "SECONDS",
     .help = "riemann, league: per check's batch of a command (default 60); scheme: per run (default 600)"},
    {.name = "out", .value = "FILE", .help = "the report card as JSON (written atomically)"},
    {.name = "markdown", .value = "FILE", .help = "the report card as Markdown (written atomically)"},
}};

constexpr std::array<UsageForm, 3> kForms{{{.name = "riemann", .subcommand = true},
                                           {.name = "scheme", .subcommand = true, .operands = "SCENE.json...",
                                            .max_operands = kManyOperands},
                                           {.name = "league", .subcommand = true}}};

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

int run_riemann(const Args& args) {
  const auto solver_name = args.value("solver");
  const auto command = args.value("command");
  if (!solver_name && !command) throw InputError("--solver", "give the solver to verify: --solver NAME or --command \"CMD\"");
  if (args.value("wave-speeds") && !solver_name) throw InputError("--wave-speeds", "only with --solver");
  if (args.value("timeout") && !command) throw InputError("--timeout", "only with --command");
  if (!args.positional().empty()) throw InputError(args.positional().front(), "verify riemann takes no operands");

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

int run_scheme(const Args& args) {
  const auto command = args.value("command");
  if (!command) throw InputError("--command", "give the code to verify: --command \"CMD {scene} {cells} {out}\"");
  for (const char* key : {"{scene}", "{cells}", "{out}"})
    if (command->find(key) == std::string::npos)
      throw InputError("--command", std::string("the command does not contain ") + key + " (the scheme protocol: README.md)");
  if (args.positional().empty() && !args.value("family"))
    throw InputError("SCENE", "give at least one Riemann-type scene (verification/scenes/*.json) or --family FAMILY.json");
  if ((args.value("sample") || !args.values("member").empty()) && !args.value("family"))
    throw InputError(args.value("sample") ? "--sample" : "--member", "only with --family");
  // The scenes: files, then the family's members (documents generated in memory).
  struct Target {
    std::string label;  ///< the file, or the member's name
    io::Json doc;
  };
  std::vector<Target> targets;
  for (const std::string& f : args.positional()) {
    try {
      targets.push_back({f, io::read_json_file(f)});
    } catch (const InputError& e) {
      throw e.in_file(f);
    }
  }
  if (const auto fam = args.value("family")) {
    std::vector<harness::FamilyMember> members = harness::generate_family(harness::load_family(*fam));
    const auto prefixes = args.values("member");
    if (!prefixes.empty())
      std::erase_if(members, [&](const harness::FamilyMember& m) {
        return std::none_of(prefixes.begin(), prefixes.end(), [&](const std::string& p) { return m.name.rfind(p, 0) == 0; });
      });
    if (const auto k = args.value("sample")) members = harness::sample_members(members, parse_count(*k, "--sample"));
    if (members.empty()) throw InputError("--member", "no member of " + *fam + " starts with the given prefixes");
    for (auto& m : members) targets.push_back({m.name, std::move(m.scene)});
  }
  std::vector<std::size_t> cells{100, 200, 400, 800};
  if (const auto c = args.value("cells")) {
    cells.clear();
    for (const auto& item : split(*c)) cells.push_back(parse_count(item, "--cells"));
  }
  const double timeout = args.value("timeout") ? parse_positive(*args.value("timeout"), "--timeout") : 600.0;
  const bool check_order = args.value("min-order").has_value();
  const double min_order = check_order ? parse_positive(*args.value("min-order"), "--min-order") : 0.0;
  const unsigned threads = args.value("threads") ? unsigned(parse_count(*args.value("threads"), "--threads")) : 1u;

  namespace fs = std::filesystem;
  const bool own_dir = !args.value("work-dir");
  const fs::path dir = own_dir ? fs::temp_directory_path() / ("ep1d-verify-scheme-" + std::to_string(::getpid()))
                               : fs::path(*args.value("work-dir"));
  fs::create_directories(dir);
  struct Cleanup {
    fs::path d;
    bool on;
    ~Cleanup() {
      std::error_code ec;
      if (on) fs::remove_all(d, ec);
    }
  } cleanup{dir, own_dir};

  io::OrderedJson studies = io::OrderedJson::array();
  std::string md = "# Scheme report card: " + *command + "\n\n";
  bool below = false, failed = false;
  std::cout << "ep1d verify scheme: " << *command << "\n";
  for (const Target& target : targets) {
    const std::string& scene = target.label;
    harness::StudySpec spec;
    spec.scene_file = scene;
    spec.scene_json = target.doc;
    spec.cells = cells;
    spec.reference = harness::ReferenceKind::exact;
    spec.threads = threads;
    spec.runner = harness::command_level_runner(*command, target.doc, dir.string(), timeout);
    harness::StudyResult r;
    try {
      r = harness::run_study(spec);
    } catch (const InputError& e) {
      throw e.in_file(scene);
    } catch (const PhysicsError&) {
      throw;
    } catch (const std::exception& e) {  // the external code failed: reported, the other scenes still run
      failed = true;
      std::cout << "  " << scene << ": FAIL: " << e.what() << "\n";
      md += "## " + scene + "\n\n**The code failed:** " + std::string(e.what()) + "\n\n";
      studies.push_back({{"scene_file", scene}, {"error", e.what()}});
      continue;
    }
    io::OrderedJson j = harness::to_json(r);
    j["scene_file"] = scene;
    std::string line = "  " + r.scene + ":";
    for (const harness::Field f : {harness::Field::u, harness::Field::sigma}) {
      std::vector<double> l1;
      for (const auto& n : r.fields[std::size_t(f)].norms) l1.push_back(n.L1);
      const double order = harness::fit_power_law(l1, r.h).order;
      char b[64];
      std::snprintf(b, sizeof b, " L1 order %s %.2f", std::string(name_of(f)).c_str(), order);
      line += b;
      if (check_order && !(order >= min_order)) {
        below = true;
        line += " (below the minimum)";
      }
    }
    std::cout << line << "\n";
    md += "## " + r.scene + "\n\n" + harness::to_markdown(r) + "\n";
    studies.push_back(std::move(j));
  }
  io::OrderedJson card{{"command", *command}, {"cells", cells}, {"studies", studies}};
  if (const auto f = args.value("out")) io::write_file_atomic(*f, card.dump(1) + "\n");
  if (const auto f = args.value("markdown")) io::write_file_atomic(*f, md);
  if (failed || below) {
    std::cout << (failed ? "the code failed on a scene\n" : "an order is below --min-order\n");
    return kExitCheckFailed;
  }
  std::cout << "every scene ran\n";
  return kExitOk;
}

int run_league(const Args& args) {
  harness::VerifyOptions base;
  if (const auto s = args.value("seed")) base.seed = parse_count(*s, "--seed");
  if (const auto s = args.value("scale")) base.problems_scale = parse_positive(*s, "--scale");
  const double timeout = args.value("timeout") ? parse_positive(*args.value("timeout"), "--timeout") : 60.0;
  struct Entry {
    std::unique_ptr<harness::RiemannSubject> subject;
    std::vector<std::string> claims;
    std::string label;  ///< empty: the subject's name
  };
  std::vector<Entry> entries;
  const auto add_builtin = [&](RiemannSolverKind k, WaveSpeeds w) {
    entries.push_back({harness::builtin_subject(k, w), harness::builtin_claims(k, w), {}});
  };
  if (const auto list = args.value("solvers")) {
    for (const std::string& item : split(*list)) {
      const auto slash = item.find('/');
      const auto k = parse_choice<RiemannSolverKind>(item.substr(0, slash), "--solvers");
      const auto w = slash == std::string::npos ? WaveSpeeds::paper : parse_choice<WaveSpeeds>(item.substr(slash + 1), "--solvers");
      add_builtin(k, w);
    }
  } else if (args.values("external").empty()) {
    for (const auto& c : harness::league_builtins()) add_builtin(c.solver, c.wave_speeds);
  }
  for (const std::string& e : args.values("external")) {
    const auto eq = e.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == e.size())
      throw InputError("--external", "expected LABEL=CMD, got \"" + e + "\"");
    entries.push_back({harness::command_subject(e.substr(eq + 1), timeout), {}, e.substr(0, eq) + " (external)"});
  }
  std::vector<harness::RiemannCard> cards;
  std::cout << "ep1d verify league:\n";
  for (Entry& en : entries) {
    harness::VerifyOptions o = base;
    o.claims = en.claims;
    cards.push_back(harness::verify_riemann(*en.subject, o));
    if (!en.label.empty()) cards.back().solver = en.label;
    std::size_t held = 0;
    for (const auto& r : cards.back().checks) held += r.passed();
    std::cout << "  " << cards.back().solver << ": holds " << held << " of " << cards.back().checks.size()
              << (cards.back().broken() ? ", a claimed check FAILS" : "") << "\n";
  }
  if (const auto f = args.value("out")) io::write_file_atomic(*f, harness::league_json(cards).dump(1) + "\n");
  if (const auto f = args.value("markdown")) io::write_file_atomic(*f, harness::league_markdown(cards));
  else std::cout << "\n" << harness::league_markdown(cards);
  const bool broken = std::any_of(cards.begin(), cards.end(), [](const auto& c) { return c.broken(); });
  return broken ? kExitCheckFailed : kExitOk;
}

int run(std::span<const std::string> argv) {
  const Args args(argv, kVerifyCommand);
  if (args.subcommand() == "scheme") return run_scheme(args);
  if (args.subcommand() == "league") return run_league(args);
  return run_riemann(args);
}

/// The help's notes: the check names from the check table (one home), wrapped.
std::string make_notes() {
  std::string s = "CHECK:", line = s;
  for (const auto& c : harness::riemann_checks()) {
    if (line.size() + c.name.size() + 1 > 98) {
      s += "\n ";
      line = " ";
    }
    for (std::string* t : {&s, &line}) t->append(" ").append(c.name);
  }
  return s + "\n(what each asserts, and its bound: the report card; the protocols: README.md, \"Verifying your solver\").\n"
             "scheme: {scene} is a scene file with materials inline and each layer's cells set for N; {out} must\n"
             "receive {\"t\", \"cells\": {\"x\", \"dx\", \"rho\", \"u\", \"p\", \"s_xx\"}} (the ep1d run format)";
}
const std::string kNotes = make_notes();

}  // namespace

const Command kVerifyCommand{
    "verify",
    "verify a solver: the invariant checks on a Riemann solver (built-in or an external command), or an external "
    "scheme's convergence on the harness's scenes; write the report card",
    kForms, kOptions,
    kNotes,
    run};

}  // namespace ep1d::cli
