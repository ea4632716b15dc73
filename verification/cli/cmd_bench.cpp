// ep1d bench — the headline performance figures (harness/bench.hpp): Markdown tables on stdout,
// JSON (with provenance) to FILE, written atomically.
// --report writes the performance page (what `ep1d report` writes to reports/performance.md).
// One thread. Default ~40 s, --quick ~15 s on the shared 2-core machine.
#include <array>
#include <iostream>

#include "cli.hpp"
#include "ep1d/harness/bench.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 5> kOptions{{
    {.name = "quick", .help = "fewer repetitions, fewer configurations (the report's mode)"},
    {.name = "out", .value = "FILE", .help = "JSON output file (written atomically)"},
    {.name = "report", .value = "FILE", .help = "also write the performance page (Markdown) to FILE"},
    {.name = "callgrind", .value = "FILE", .help = "callgrind JSON for --report (default: reports/data/callgrind.json)",
     .inside = "report"},
    {.name = "scenes-dir", .value = "DIR", .help = "scene files (default: verification/scenes)"},
}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "bench"}}};

int run(std::span<const std::string> argv) {
  const Args args(argv, kBenchCommand);
  harness::BenchSpec spec;
  spec.quick = args.flag("quick");
  spec.scenes_dir = args.value("scenes-dir").value_or(spec.scenes_dir);
  const harness::BenchResult result = harness::run_bench(spec);
  if (const auto out = args.value("out")) io::write_file_atomic(*out, harness::to_json(result).dump(1) + "\n");
  if (const auto report = args.value("report"))
    io::write_file_atomic(*report, harness::performance_report(
                                       result, args.value("callgrind").value_or("reports/data/callgrind.json")));
  std::cout << harness::to_markdown(result);
  return kExitOk;
}

}  // namespace

const Command kBenchCommand{
    "bench", "performance figures: ns per Riemann call, per cell-step (Markdown; JSON with --out)", kForms, kOptions,
    {}, run};

}  // namespace ep1d::cli
