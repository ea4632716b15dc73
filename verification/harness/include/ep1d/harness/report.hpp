// ep1d/harness/report.hpp — the verification campaign behind `ep1d report` (the main job).
//
// Writes, under the output folder (reports/ by default):
//   index.md               what passed, the headline figures, links
//   accuracy.md            Table 5.1 side by side (paper vs ours, N = 2000 and a finer reference)
//   mhllcep-vs-hllce.md    Riemann level (paper cases, error maps, invariants) and scheme level
//                          (every scene: profiles, L1 against N, the interface sigma jump)
//   work-precision.md      L1 error against CPU time, efficiency table
//   data/*.json            the numbers behind every figure; reports/plot.py draws the PNGs
// Independent runs go to `threads` worker threads. Progress goes to stderr. Regenerating gives the
// same files apart from the timing columns and figures of work-precision.md.
#pragma once

#include <string>
#include <vector>

namespace ep1d::harness {

struct ReportSpec {
  std::string out_dir = "reports";
  std::string scenes_dir = "verification/scenes";
  std::string golden_dir = "golden";
  std::string riemann_cases = "verification/scenes/riemann/paper-cases.jsonl";
  std::string plot_script = "reports/plot.py";  ///< run with /usr/bin/python3 when present
  unsigned threads = 2;
  /// Callgrind counts (ctest/callgrind-cell-step.sh's JSON) to report, copied to out_dir/data/
  /// callgrind.json; empty: the copy already there, if any.
  std::string callgrind;
};

/// Runs the campaign and writes the reports; returns the headline lines (also in index.md).
std::vector<std::string> write_reports(const ReportSpec& spec);

}  // namespace ep1d::harness
