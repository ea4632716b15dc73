// ep1d bench — the headline performance figures (harness/bench.hpp): Markdown tables on stdout,
// JSON (with provenance) to FILE, written atomically.
//   ep1d bench [--quick] [--out FILE] [--report FILE [--callgrind FILE]] [--scenes-dir DIR]
// --report writes the performance page (what `ep1d report` writes to reports/performance.md).
// One thread. Default ~40 s, --quick ~15 s on the shared 2-core machine.
#include <array>
#include <iostream>

#include "cli.hpp"
#include "ep1d/harness/bench.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 5> kSpecs{{
    {"quick", false, false, "fewer repetitions, fewer configurations (the report's mode)"},
    {"out", true, false, "JSON output file (written atomically)"},
    {"report", true, false, "also write the performance page (Markdown) to FILE"},
    {"callgrind", true, false, "callgrind JSON for --report (default: reports/data/callgrind.json)"},
    {"scenes-dir", true, false, "scene files (default: verification/scenes)"},
}};

}  // namespace

int cmd_bench(std::span<const std::string> argv) {
  const Args args(argv, kSpecs, 0);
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

}  // namespace ep1d::cli
