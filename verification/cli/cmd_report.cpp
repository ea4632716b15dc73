// ep1d report — the main job: runs the verification campaign and writes reports/ (harness/report.hpp).
#include <array>
#include <iostream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/harness/report.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 6> kOptions{{
    {.name = "out-dir", .value = "DIR", .help = "where to write the reports (default: reports)"},
    {.name = "scenes-dir", .value = "DIR", .help = "scene files (default: verification/scenes)"},
    {.name = "golden-dir", .value = "DIR", .help = "goldens, for the fine-mesh references (default: golden)"},
    {.name = "cases", .value = "FILE",
     .help = "Riemann cases file (default: verification/scenes/riemann/paper-cases.jsonl)"},
    {.name = "threads", .value = "N", .help = "parallel runs (default 2)"},
    {.name = "callgrind", .value = "FILE",
     .help = "callgrind counts to report (ctest/callgrind-cell-step.sh's JSON), copied to DIR/data/callgrind.json (default: the copy there)"},
}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "report"}}};

int run(std::span<const std::string> argv) {
  const Args args(argv, kReportCommand);
  harness::ReportSpec spec;
  spec.out_dir = args.value("out-dir").value_or(spec.out_dir);
  spec.scenes_dir = args.value("scenes-dir").value_or(spec.scenes_dir);
  spec.golden_dir = args.value("golden-dir").value_or(spec.golden_dir);
  spec.riemann_cases = args.value("cases").value_or(spec.riemann_cases);
  spec.callgrind = args.value("callgrind").value_or("");
  if (const auto t = args.value("threads")) spec.threads = static_cast<unsigned>(parse_count(*t, "--threads"));
  const auto headline = harness::write_reports(spec);
  std::cout << "ep1d report: wrote " << spec.out_dir << "/ (index.md, accuracy.md, mhllcep-vs-hllce.md, work-precision.md)\n";
  for (const auto& h : headline) std::cout << "  " << h << "\n";
  return kExitOk;
}

}  // namespace

const Command kReportCommand{
    "report", "the main job: run the verification campaign and write reports/ (Markdown)", kForms, kOptions, {}, run};

}  // namespace ep1d::cli
