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
    md << "| " << name_of(a.problem_class) << " | " << a.problems << " | " << a.compared << " | " << a.bad_answers << " | "
       << sci(a.u_median) << " | " << sci(a.u_max) << " | " << sci(a.sigma_median) << " | " << sci(a.sigma_max) << " |\n";
  md << "\nCost: " << sci(card.seconds_per_problem * 1e6) << " µs per problem (wall time of the subject, protocol included).\n";
  return md.str();
}

}  // namespace ep1d::harness
