// ep1d family — scene families (harness/families.hpp): list the members, write them as scene files,
// check that a scheme converges on every member.
// check exits 1 when a member misses a criterion that is not a recorded shortfall (with --set, every
// miss counts: the shortfalls are the default scheme's), or when, run over its whole tier with the
// default scheme, a recorded shortfall concerns no miss (stale). Progress goes to stderr on a terminal.
#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <sstream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/harness/families.hpp"
#include "ep1d/harness/parallel.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 11> kOptions{{
    {.name = "json", .help = "JSON instead of a table", .forms = "list"},
    {.name = "out-dir", .value = "DIR", .help = "folder for the scene files", .required = true, .forms = "write"},
    {.name = "tier", .value = "full|fast|deep",
     .help = "the family's tier, full (default: every member, to the finest N), fast (a sample) or deep (named members past the full tier's finest N)", .forms = "check"},
    {.name = "member", .value = "PREFIX", .help = "only members whose name starts with PREFIX", .repeatable = true,
     .forms = "check"},
    {.name = "sample", .value = "K", .help = "K members spread evenly over the (selected) family", .forms = "check"},
    {.name = "cells", .value = "N,...", .help = "the ladder instead of the family's", .forms = "check"},
    {.name = "set", .value = "PATH=VALUE", .help = "override of every member (e.g. scheme.weights=liu)",
     .repeatable = true, .forms = "check"},
    {.name = "threads", .value = "N", .help = "members in parallel (default 2)", .forms = "check"},
    {.name = "out", .value = "FILE", .help = "JSON results", .forms = "check"},
    {.name = "markdown", .value = "FILE", .help = "the Markdown table to a file too", .forms = "check"},
    {.name = "verbose", .help = "every member's plateau table", .forms = "check"},
}};

constexpr std::array<UsageForm, 3> kForms{{
    {.name = "list", .subcommand = true, .operands = "FAMILY.json", .max_operands = 1},
    {.name = "write", .subcommand = true, .operands = "FAMILY.json", .max_operands = 1},
    {.name = "check", .subcommand = true, .operands = "FAMILY.json", .max_operands = 1},
}};

std::vector<std::size_t> parse_cells(const std::string& text) {
  std::vector<std::size_t> out;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) out.push_back(parse_count(item, "--cells"));
  return out;
}

int list(const Args& args, const harness::FamilySpec& spec, const std::vector<harness::FamilyMember>& members) {
  if (args.flag("json")) {
    io::OrderedJson j = io::OrderedJson::array();
    for (const auto& m : members)
      j.push_back({{"name", m.name}, {"class", name_of(m.klass)}, {"left", m.left}, {"right", m.right}, {"speed", m.speed},
                   {"velocity", m.velocity}, {"narrowest_plateau_cells", m.narrowest_plateau}});
    std::cout << j.dump(1) << "\n";
    return kExitOk;
  }
  std::cout << "Family `" << spec.name << "` (seed " << spec.seed << "): " << members.size() << " members.\n\n"
            << "| member | class | speed / state | narrowest plateau at N = " << spec.tier("full").cells.back() << " |\n|---|---|---|---:|\n";
  for (const auto& m : members)
    std::cout << "| " << m.name << " | " << name_of(m.klass) << " | " << m.speed << " | " << m.narrowest_plateau << " |\n";
  return kExitOk;
}

int write(const Args& args, const std::vector<harness::FamilyMember>& members) {
  const std::string dir = args.required("out-dir");
  std::filesystem::create_directories(dir);
  for (const auto& m : members) {
    std::string file = m.name;
    for (char& c : file)
      if (c == '/') c = '_';
    io::write_file_atomic(dir + "/" + file + ".json", m.scene.dump(1) + "\n");
  }
  std::cerr << "ep1d family write: " << members.size() << " scenes in " << dir << "\n";
  return kExitOk;
}

int check(const Args& args, const harness::FamilySpec& spec, std::vector<harness::FamilyMember> members) {
  const std::string tier_name = args.value("tier").value_or("full");
  const harness::FamilyTier& tier = spec.tier(tier_name);  // InputError naming --tier and the family's tiers
  members = harness::tier_members(members, tier);
  const auto prefixes = args.values("member");
  if (!prefixes.empty()) {
    std::erase_if(members, [&](const harness::FamilyMember& m) {
      return std::none_of(prefixes.begin(), prefixes.end(), [&](const std::string& p) { return m.name.starts_with(p); });
    });
    if (members.empty())
      throw InputError("--member", "no member of tier \"" + tier.name + "\" of family \"" + spec.name + "\" starts with the given prefixes");
  }
  if (const auto k = args.value("sample")) members = harness::sample_members(members, parse_count(*k, "--sample"));
  const std::vector<std::size_t> cells = args.value("cells") ? parse_cells(*args.value("cells")) : tier.cells;
  const unsigned threads = args.value("threads") ? static_cast<unsigned>(parse_count(*args.value("threads"), "--threads")) : 2u;
  const std::vector<std::string> sets = args.values("set");

  std::vector<harness::MemberCheck> checks(members.size());
  harness::Progress progress("ep1d family check " + spec.name, members.size() * cells.size());
  std::mutex m;
  std::vector<std::function<void()>> jobs;
  for (std::size_t k = 0; k < members.size(); ++k)
    jobs.emplace_back([&, k] {
      checks[k] = harness::check_member(members[k], spec, tier, sets, args.value("cells") ? cells : std::vector<std::size_t>{}, 1);
      std::lock_guard<std::mutex> lock(m);
      progress.advance(cells.size());
    });
  harness::run_parallel(jobs, threads);
  progress.finish();

  std::ostringstream md;
  md << "Family `" << spec.name << "`, tier " << tier.name << ", " << members.size() << " members, N = ";
  for (std::size_t k = 0; k < cells.size(); ++k) md << (k ? ", " : "") << cells[k];
  md << (sets.empty() ? ", the default scheme" : ", with");
  for (const auto& s : sets) md << " `" << s << "`";
  md << ".\n\n" << harness::family_markdown(checks);
  if (args.flag("verbose"))
    for (const auto& c : checks)
      if (c.study) md << "\n### " << c.member << "\n\n" << harness::plateau_markdown(c.study->plateaus, c.study->cells);
  std::size_t failed = 0;
  for (const auto& c : checks) failed += !c.passed();
  std::size_t clean = 0, clean_as_strain = 0;
  for (const auto& c : checks) {
    clean += c.study && c.misses.empty();
    clean_as_strain += c.clean_with_s_as_strain(tier.criteria);
  }
  md << "\n" << members.size() - failed << " passed, " << failed << " failed; " << clean << " meet every criterion, "
     << clean_as_strain << " with s_xx read as the strain of its error (harness/plateau.hpp; not a criterion)\n";
  // The whole tier with the default scheme on its own ladder: every recorded shortfall must still be
  // needed (one that concerns no miss would excuse a regression back to its bound).
  const bool whole_tier = prefixes.empty() && !args.value("sample") && !args.value("cells") && sets.empty();
  const std::vector<harness::Shortfall> stale = whole_tier ? harness::stale_shortfalls(spec, tier, checks) : std::vector<harness::Shortfall>{};
  if (!stale.empty()) {
    md << "\n" << stale.size() << " stale shortfall" << (stale.size() == 1 ? "" : "s")
       << " (concerning no miss: the member got better; re-record them with verification/families/record_shortfalls.py):\n";
    for (const auto& s : stale) md << "- " << harness::label(s) << " (bound " << s.bound << ")\n";
  }
  if (const auto out = args.value("out")) {
    io::OrderedJson j{{"family", spec.name}, {"seed", spec.seed}, {"cells", cells}, {"sets", sets}};
    io::OrderedJson list = io::OrderedJson::array();
    for (const auto& c : checks) list.push_back(harness::to_json(c));
    j["members"] = list;
    io::OrderedJson st = io::OrderedJson::array();
    for (const auto& s : stale) st.push_back(harness::to_json(s));
    j["stale_shortfalls"] = st;
    io::write_file_atomic(*out, j.dump(1) + "\n");
  }
  if (const auto f = args.value("markdown")) io::write_file_atomic(*f, md.str());
  std::cout << md.str();
  return failed == 0 && stale.empty() ? kExitOk : kExitCheckFailed;
}

int run(std::span<const std::string> argv) {
  const Args args(argv, kFamilyCommand);
  const std::string sub(args.subcommand());
  if (args.positional().empty())
    throw InputError("FAMILY", "missing the family file (ep1d family " + sub + " FAMILY.json)");
  const harness::FamilySpec spec = harness::load_family(args.positional()[0]);
  std::vector<harness::FamilyMember> members = harness::generate_family(spec);
  if (sub == "list") return list(args, spec, members);
  if (sub == "write") return write(args, members);
  return check(args, spec, std::move(members));
}

}  // namespace

const Command kFamilyCommand{
    "family", "scene families: list the generated members, write them as scenes, check convergence on every member",
    kForms, kOptions, {}, run};

}  // namespace ep1d::cli
