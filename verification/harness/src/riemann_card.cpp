// The Riemann report card (riemann_protocol.hpp): JSON and Markdown of a RiemannCard.
#include <cstdio>
#include <sstream>

#include "ep1d/harness/provenance.hpp"
#include "ep1d/harness/riemann_protocol.hpp"

namespace ep1d::harness {
namespace {

std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2e", x);
  return b;
}

const Check* find_check(std::string_view name) {
  for (const Check& c : riemann_checks())
    if (c.name == name) return &c;
  return nullptr;
}

std::string verdict(const CheckResult& r) {
  if (!r.applicable) return r.claimed ? "**FAIL** (claimed, not reported)" : "n/a";
  if (r.passed()) return r.claimed ? "pass" : "pass (not claimed)";
  return r.claimed ? "**FAIL**" : "fails (not claimed)";
}

/// Markdown table cells must not contain '|'.
std::string cell(std::string s) {
  for (char& c : s)
    if (c == '|') c = '/';
  return s;
}

}  // namespace

io::OrderedJson to_json(const RiemannCard& card) {
  io::OrderedJson j;
  j["solver"] = card.solver;
  j["seed"] = card.options.seed;
  j["problems_scale"] = card.options.problems_scale;
  j["claims"] = card.options.claims;
  j["broken"] = card.broken();
  io::OrderedJson checks = io::OrderedJson::array();
  for (const CheckResult& r : card.checks) {
    const Check* c = find_check(r.check);
    io::OrderedJson o{{"check", r.check},
                      {"invariant", c ? std::string(c->what) : ""},
                      {"claimed", r.claimed},
                      {"applicable", r.applicable},
                      {"passed", r.passed()},
                      {"problems", r.problems},
                      {"failures", r.failures},
                      {"bad_answers", r.bad_answers},
                      {"worst", r.worst},
                      {"bound", r.bound},
                      {"unit", c ? std::string(c->unit) : ""},
                      {"bound_reason", c ? std::string(c->bound_reason) : ""},
                      {"worst_problem", r.worst_problem},
                      {"worst_detail", r.worst_detail}};
    if (!r.first_bad_answer.empty()) o["first_bad_answer"] = r.first_bad_answer;
    if (!r.applicable) o["reason"] = r.reason;
    checks.push_back(std::move(o));
  }
  j["checks"] = std::move(checks);
  io::OrderedJson acc = io::OrderedJson::array();
  for (const ClassAccuracy& a : card.accuracy)
    acc.push_back({{"class", name_of(a.problem_class)},
                   {"label", a.label},
                   {"problems", a.problems},
                   {"compared", a.compared},
                   {"bad_answers", a.bad_answers},
                   {"u_median", a.u_median},
                   {"u_max", a.u_max},
                   {"sigma_median", a.sigma_median},
                   {"sigma_max", a.sigma_max},
                   {"worst_problem", a.worst_problem}});
  j["accuracy"] = std::move(acc);
  j["seconds_per_problem"] = card.seconds_per_problem;
  j["provenance"] = to_json(provenance());
  return j;
}

std::string to_markdown(const RiemannCard& card) {
  std::ostringstream md;
  md << "# Riemann report card: " << cell(card.solver) << "\n\n"
     << "Seed " << card.options.seed << ", problem counts x" << card.options.problems_scale << ". Verdict: "
     << (card.broken() ? "**a claimed invariant fails**" : "every claimed invariant holds") << ".\n\n"
     << "| check | claimed | problems | worst | bound | verdict | worst problem |\n|---|---|---|---|---|---|---|\n";
  for (const CheckResult& r : card.checks) {
    md << "| " << r.check << " | " << (r.claimed ? "yes" : "no") << " | " << r.problems << " | "
       << (r.applicable ? sci(r.worst) : "–") << " | " << sci(r.bound) << " | " << verdict(r) << " | ";
    if (!r.applicable) md << cell(r.reason);
    else if (r.bad_answers) md << r.bad_answers << " bad answer(s); first: " << cell(r.first_bad_answer);
    else if (!r.passed()) md << cell(r.worst_problem) << ": " << cell(r.worst_detail);
    md << " |\n";
  }
  md << "\n## The checks\n\n| check | invariant | residual | why this bound |\n|---|---|---|---|\n";
  for (const CheckResult& r : card.checks)
    if (const Check* c = find_check(r.check))
      md << "| " << c->name << " | " << cell(std::string(c->what)) << " | " << cell(std::string(c->unit)) << " | "
         << cell(std::string(c->bound_reason)) << " |\n";
  md << "\n## Error against the exact solver, by problem class\n\n"
        "u: |u* − u*_exact| / (|u_L − u_R| + |σ_L − σ_R| / min(ρc), at least 1 mm/s); σ: the larger side's |σ* − σ*_exact| / max(|σ*_exact|, |σ_L − σ_R| + 1 Pa).\n\n"
        "| class | problems | compared | bad answers | u median | u max | σ median | σ max |\n|---|---|---|---|---|---|---|---|\n";
  for (const ClassAccuracy& a : card.accuracy)
    md << "| " << a.label << " | " << a.problems << " | " << a.compared << " | " << a.bad_answers << " | "
       << sci(a.u_median) << " | " << sci(a.u_max) << " | " << sci(a.sigma_median) << " | " << sci(a.sigma_max) << " |\n";
  md << "\nCost: " << sci(card.seconds_per_problem * 1e6) << " µs per problem (wall time of the subject, protocol included).\n";
  return md.str();
}

io::OrderedJson league_json(std::span<const RiemannCard> cards) {
  io::OrderedJson a = io::OrderedJson::array();
  for (const RiemannCard& c : cards) a.push_back(to_json(c));
  return io::OrderedJson{{"league", a}, {"provenance", to_json(provenance())}};
}

std::string league_markdown(std::span<const RiemannCard> cards) {
  std::ostringstream md;
  md << "# Riemann solvers side by side\n\n"
        "Every solver on the same seeded problems (`ep1d verify riemann`, README \"Verifying your solver\"). "
        "*Holds*: the checks it passes; a check it claims and fails is in **bold**. The error columns are the "
        "median relative error of σ* against the exact solver (σ* of the worse side; relative to "
        "max(|σ*_exact|, |σ_L − σ_R|)), by problem class and, for impacts, by closing speed; the cost is the wall "
        "time per problem through the protocol (one process, JSON lines).\n\n";
  if (cards.empty()) return md.str();
  md << "| solver | holds | fails |";
  for (const auto& a : cards.front().accuracy) md << " σ* " << cell(a.label) << " |";
  md << " µs per problem |\n|---|---:|---|";
  for (std::size_t k = 0; k < cards.front().accuracy.size(); ++k) md << "---:|";
  md << "---:|\n";
  for (const RiemannCard& c : cards) {
    std::size_t held = 0;
    std::string fails;
    for (const CheckResult& r : c.checks) {
      if (r.passed()) {
        ++held;
        continue;
      }
      if (!fails.empty()) fails += ", ";
      fails += r.claimed ? "**" + r.check + "**" : r.check;
    }
    md << "| " << cell(c.solver) << " | " << held << " / " << c.checks.size() << " | " << (fails.empty() ? "–" : fails) << " |";
    for (const auto& a : c.accuracy) md << " " << (a.compared ? sci(a.sigma_median) : "–") << " |";
    md << " " << sci(c.seconds_per_problem * 1e6) << " |\n";
  }
  md << "\nThe velocity error (|u* − u*_exact| over the velocity change the problem can drive), median:\n\n"
     << "| solver |";
  for (const auto& a : cards.front().accuracy) md << " u* " << cell(a.label) << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < cards.front().accuracy.size(); ++k) md << "---:|";
  md << "\n";
  for (const RiemannCard& c : cards) {
    md << "| " << cell(c.solver) << " |";
    for (const auto& a : c.accuracy) md << " " << (a.compared ? sci(a.u_median) : "–") << " |";
    md << "\n";
  }
  return md.str();
}

}  // namespace ep1d::harness
