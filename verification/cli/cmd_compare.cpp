// ep1d compare — one scene, several Riemann solvers side by side (harness/compare.hpp).
#include <array>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/harness/compare.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 4> kOptions{{
    {.name = "solvers", .value = "NAME,...", .help = "comma-separated Riemann solvers (default mhllcep,hllce)"},
    {.name = "cells", .value = "N", .help = "total cell count N"},
    {.name = "set", .value = "PATH=VALUE", .help = "scene override", .repeatable = true},
    {.name = "reference-file", .value = "FILE",
     .help = "reference for a non-Riemann scene (default golden/SCENE/reference.json)"},
}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "compare", .operands = "SCENE.json", .max_operands = 1}}};

int run(std::span<const std::string> argv) {
  const Args args(argv, kCompareCommand);
  if (args.positional().empty()) throw InputError("SCENE", "missing the scene file (ep1d compare SCENE.json)");
  harness::CompareSpec spec;
  spec.scene_file = args.positional()[0];
  spec.sets = args.values("set");
  if (const auto s = args.value("solvers")) {
    spec.solvers.clear();
    std::stringstream ss(*s);
    for (std::string item; std::getline(ss, item, ',');) spec.solvers.push_back(parse_choice<RiemannSolverKind>(item, "--solvers"));
  }
  if (const auto c = args.value("cells")) spec.cells = parse_count(*c, "--cells");
  const std::string stem = std::filesystem::path(spec.scene_file).stem().string();
  spec.reference_file = args.value("reference-file").value_or("golden/" + stem + "/reference.json");
  std::cout << harness::to_markdown(harness::compare(spec));
  return kExitOk;
}

}  // namespace

const Command kCompareCommand{
    "compare", "one scene, several Riemann solvers side by side: errors, interface sigma jump, cost", kForms, kOptions,
    {}, run};

}  // namespace ep1d::cli
