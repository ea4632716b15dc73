// ep1d converge — order of accuracy of one scene over a ladder of resolutions.
// Prints a Markdown table; --out writes the JSON (harness/study.hpp) atomically.
#include <array>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/harness/study.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 8> kOptions{{
    {.name = "cells", .value = "N,...", .help = "comma-separated resolutions, coarse to fine", .required = true},
    {.name = "reference", .value = "exact",
     .help = "reference: the exact solution (the default for a Riemann-type scene)", .group = "reference"},
    {.name = "reference-cells", .value = "N", .help = "reference: the same scheme at N cells", .group = "reference"},
    {.name = "reference-file", .value = "FILE", .help = "reference: a stored ep1d run output", .group = "reference"},
    {.name = "normalisation", .value = "absolute|paper",
     .help = "absolute or paper (default: paper for smooth scenes)"},
    {.name = "set", .value = "PATH=VALUE", .help = "scene override", .repeatable = true},
    {.name = "threads", .value = "N", .help = "parallel runs (default 2)"},
    {.name = "out", .value = "FILE", .help = "JSON output file"},
}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "converge", .operands = "SCENE.json", .max_operands = 1}}};

int run(std::span<const std::string> argv) {
  const Args args(argv, kConvergeCommand);
  if (args.positional().empty()) throw InputError("SCENE", "missing the scene file (ep1d converge SCENE.json --cells ...)");
  harness::StudySpec spec;
  spec.scene_file = args.positional()[0];
  spec.sets = args.values("set");
  std::stringstream list(args.required("cells"));
  for (std::string item; std::getline(list, item, ',');) spec.cells.push_back(parse_count(item, "--cells"));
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

}  // namespace

const Command kConvergeCommand{
    "converge", "order of accuracy of a scene over a ladder of resolutions (Markdown table; JSON with --out)", kForms,
    kOptions, {}, run};

}  // namespace ep1d::cli
