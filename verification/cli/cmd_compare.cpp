// ep1d compare — one scene, several Riemann solvers side by side (harness/compare.hpp).
//   ep1d compare SCENE.json [--solvers mhllcep,hllce] [--cells N] [--set PATH=VALUE]... [--reference-file F]
#include <array>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/harness/compare.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 4> kSpecs{{
    {"solvers", true, false, "comma-separated Riemann solvers (default mhllcep,hllce)"},
    {"cells", true, false, "total cell count N"},
    {"set", true, true, "PATH=VALUE scene override"},
    {"reference-file", true, false, "reference for a non-Riemann scene (default golden/SCENE/reference.json)"},
}};

}  // namespace

int cmd_compare(std::span<const std::string> argv) {
  const Args args(argv, kSpecs, 1);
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

}  // namespace ep1d::cli
