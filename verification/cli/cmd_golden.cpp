// ep1d golden — check outputs against the approved goldens (exit 0 only if all match), approve new
// ones, list their state. `approve` is the only writer of golden/ (harness/golden.hpp); it logs
// every golden it writes.
#include <algorithm>
#include <array>
#include <sstream>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/core/suggest.hpp"
#include "ep1d/harness/golden.hpp"
#include "ep1d/harness/golden_diff.hpp"
#include "ep1d/harness/provenance.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 5> kOptions{{
    {.name = "reason", .value = "\"...\"", .help = "why these goldens change", .required = true, .forms = "approve"},
    {.name = "golden-dir", .value = "DIR", .help = "folder of the goldens (default: golden)"},
    {.name = "scenes-dir", .value = "DIR", .help = "folder of the scene files (default: verification/scenes)"},
    {.name = "variants", .value = "V,...", .help = "only these variants (comma-separated names)",
     .forms = "check approve"},
    {.name = "max-violations", .value = "N", .help = "violations printed per golden (default 10)", .forms = "check"},
}};

constexpr std::array<UsageForm, 3> kForms{{
    {.name = "check", .subcommand = true, .operands = "[ID|SCENE...]", .max_operands = kManyOperands},
    {.name = "approve", .subcommand = true, .operands = "ID|SCENE...", .max_operands = kManyOperands},
    {.name = "list", .subcommand = true},
}};

constexpr std::size_t kMaxPrinted = 10;

struct Dirs {
  std::string golden, scenes;
  std::vector<std::string> variants;  ///< empty: all
};

std::vector<harness::GoldenEntry> select(const Dirs& d, std::span<const std::string> selection) {
  auto entries = harness::golden_entries(d.scenes, selection);
  if (d.variants.empty()) return entries;
  for (const auto& v : d.variants) (void)harness::find_variant(v, "--variants", "golden variant");
  std::erase_if(entries, [&](const harness::GoldenEntry& e) {
    return std::find(d.variants.begin(), d.variants.end(), e.variant->name) == d.variants.end();
  });
  return entries;
}

harness::Tolerances read_tolerances(const std::string& golden_dir) {
  const std::string file = (std::filesystem::path(golden_dir) / "tolerances.json").string();
  const io::Json doc = io::read_json_file(file);  // its own errors name the file
  try {
    return harness::parse_tolerances(doc, "");
  } catch (const InputError& e) {
    throw e.in_file(file);
  }
}

int check(const Dirs& d, std::span<const std::string> selection, std::size_t max_printed) {
  const harness::Tolerances tol = read_tolerances(d.golden);
  const auto entries = select(d, selection);
  std::size_t failed = 0;
  for (const auto& e : entries) {
    const std::string path = harness::golden_path(d.golden, e);
    if (!std::filesystem::exists(path)) {
      ++failed;
      std::cout << "FAIL " << e.id << ": missing golden " << path << " (approve it with ep1d golden approve)\n";
      continue;
    }
    const io::Json golden = io::read_json_file(path);
    const io::Json scene_doc = io::read_json_file(e.scene_file);
    const std::string digest = harness::json_digest(scene_doc);
    const bool stale = !golden.contains("golden") || golden["golden"].value("scene_digest", "") != digest;
    const io::Json actual = harness::produce_golden(e, "");
    const auto violations = harness::diff(actual, golden, tol, e.id);
    if (violations.empty() && !stale) {
      std::cout << "ok   " << e.id << "\n";
      continue;
    }
    ++failed;
    std::cout << "FAIL " << e.id << ": " << violations.size() << " violation(s)"
              << (stale ? "; the scene changed since approval (stale golden)" : "") << "\n";
    for (std::size_t i = 0; i < violations.size() && i < max_printed; ++i)
      std::cout << "     " << violations[i].describe() << "\n";
    if (violations.size() > max_printed) std::cout << "     ... " << violations.size() - max_printed << " more\n";
  }
  std::cout << entries.size() - failed << " passed, " << failed << " failed\n";
  return failed ? kExitCheckFailed : kExitOk;
}

int approve(const Dirs& d, std::span<const std::string> selection, const std::string& reason) {
  if (selection.empty()) throw InputError("ID", "name the goldens (ids or scenes) to approve");
  if (reason.find_first_not_of(" \t") == std::string::npos) throw InputError("--reason", "say why the goldens change");
  const auto entries = select(d, selection);
  namespace fs = std::filesystem;
  const fs::path log = fs::path(d.golden) / "approvals.jsonl";
  for (const auto& e : entries) {
    std::cerr << "ep1d golden approve: running " << e.id << "\n";
    const io::Json doc = harness::produce_golden(e, reason);
    const std::string path = harness::golden_path(d.golden, e);
    fs::create_directories(fs::path(path).parent_path());
    io::write_file_atomic(path, doc.dump(1) + "\n");
    std::ofstream out(log, std::ios::app);
    out << io::Json{{"at", doc["golden"]["approved_at"]},
                    {"id", e.id},
                    {"reason", reason},
                    {"git_sha", harness::provenance().git_sha},
                    {"scene_digest", doc["golden"]["scene_digest"]}}
               .dump()
        << "\n";
    if (!out) throw InputError("--golden-dir", log.string() + ": cannot append to the approvals log");
    std::cout << "approved " << e.id << " -> " << path << "\n";
  }
  return kExitOk;
}

int list(const Dirs& d) {
  const auto entries = harness::golden_entries(d.scenes, {});
  std::size_t stale = 0, missing = 0;
  for (const auto& e : entries) {
    const std::string path = harness::golden_path(d.golden, e);
    if (!std::filesystem::exists(path)) {
      ++missing;
      std::cout << "missing " << e.id << "\n";
      continue;
    }
    const io::Json golden = io::read_json_file(path);
    const auto& g = golden.contains("golden") ? golden["golden"] : io::Json::object();
    const bool is_stale = g.value("scene_digest", "") != harness::json_digest(io::read_json_file(e.scene_file));
    stale += is_stale;
    std::cout << (is_stale ? "stale   " : "ok      ") << e.id << "  (approved " << g.value("approved_at", "?") << ": "
              << g.value("reason", "?") << ")\n";
  }
  std::cout << entries.size() << " goldens: " << stale << " stale, " << missing << " missing\n";
  return kExitOk;
}

int run(std::span<const std::string> argv) {
  const Args args(argv, kGoldenCommand);
  Dirs d{args.value("golden-dir").value_or("golden"), args.value("scenes-dir").value_or("verification/scenes"), {}};
  if (const auto v = args.value("variants")) {
    std::stringstream ss(*v);
    for (std::string item; std::getline(ss, item, ',');) d.variants.push_back(item);
  }
  std::size_t max_printed = kMaxPrinted;
  if (const auto m = args.value("max-violations")) max_printed = parse_count(*m, "--max-violations");
  if (args.subcommand() == "check") return check(d, args.positional(), max_printed);
  if (args.subcommand() == "approve") return approve(d, args.positional(), args.required("reason"));
  return list(d);
}

}  // namespace

const Command kGoldenCommand{
    "golden", "check outputs against the approved goldens; approve (the only writer); list stale ones", kForms,
    kOptions, {}, run};

}  // namespace ep1d::cli
