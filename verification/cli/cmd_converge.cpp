// ep1d converge — order of accuracy of one scene over a ladder of resolutions.
//   ep1d converge SCENE.json --cells 50,100,200,400 [--reference exact | --reference-cells N |
//                 --reference-file F] [--normalisation absolute|paper] [--set PATH=VALUE]...
//                 [--threads N] [--out FILE]
// Prints a Markdown table; --out writes the JSON (harness/study.hpp) atomically.
#include <array>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/harness/study.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 8> kSpecs{{
    {"cells", true, false, "comma-separated resolutions, coarse to fine"},
    {"reference", true, false, "exact (the default for a Riemann-type scene)"},
    {"reference-cells", true, false, "reference: the same scheme at N cells"},
    {"reference-file", true, false, "reference: a stored ep1d run output"},
    {"normalisation", true, false, "absolute or paper (default: paper for smooth scenes)"},
    {"set", true, true, "PATH=VALUE scene override"},
    {"threads", true, false, "parallel runs (default 2)"},
    {"out", true, false, "JSON output file"},
}};

}  // namespace

int cmd_converge(std::span<const std::string> argv) {
  const Args args(argv, kSpecs, 1);
  if (args.positional().empty()) throw InputError("SCENE", "missing the scene file (ep1d converge SCENE.json --cells ...)");
  harness::StudySpec spec;
  spec.scene_file = args.positional()[0];
  spec.sets = args.values("set");
  std::stringstream list(args.required("cells"));
  for (std::string item; std::getline(list, item, ',');) spec.cells.push_back(parse_count(item, "--cells"));
  const int given = args.value("reference").has_value() + args.value("reference-cells").has_value() +
                    args.value("reference-file").has_value();
  if (given > 1) throw InputError("--reference", "give one of --reference exact, --reference-cells, --reference-file");
  if (const auto r = args.value("reference")) {
    if (parse_choice<harness::ReferenceKind>(*r, "--reference") != harness::ReferenceKind::exact)
      throw InputError("--reference", "only \"exact\" here; use --reference-cells N or --reference-file F");
  }
  if (const auto n = args.value("reference-cells")) {
    spec.reference = harness::ReferenceKind::fine_mesh;
    spec.reference_cells = parse_count(*n, "--reference-cells");
  }
  if (const auto f = args.value("reference-file")) {
    spec.reference = harness::ReferenceKind::file;
    spec.reference_file = *f;
  }
  if (const auto n = args.value("normalisation"))
    spec.normalisation = parse_choice<harness::Normalisation>(*n, "--normalisation");
  if (const auto t = args.value("threads")) spec.threads = static_cast<unsigned>(parse_count(*t, "--threads"));

  const harness::StudyResult result = harness::run_study(spec);
  if (const auto out = args.value("out")) io::write_file_atomic(*out, harness::to_json(result).dump(1) + "\n");
  std::cout << harness::to_markdown(result);
  return kExitOk;
}

}  // namespace ep1d::cli
