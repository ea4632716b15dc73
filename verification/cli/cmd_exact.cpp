// ep1d exact — the exact solution of a Riemann-type scene on the scene's own Lagrangian mesh at
// t_end, in the format of `ep1d run` (harness/reference.hpp: exact_on_mesh).
#include <array>
#include <iostream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/harness/provenance.hpp"
#include "ep1d/io/scene_json.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 3> kOptions{{
    {.name = "cells", .value = "N", .help = "total cell count N (every layer scaled in proportion to its length)"},
    {.name = "set", .value = "PATH=VALUE", .help = "override by JSON path", .repeatable = true},
    {.name = "out", .value = "FILE", .help = "output file (written atomically); default stdout"},
}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "exact", .operands = "SCENE.json", .max_operands = 1}}};

int run(std::span<const std::string> argv) {
  const Args args(argv, kExactCommand);
  if (args.positional().empty()) throw InputError("SCENE", "missing the scene file (ep1d exact SCENE.json)");
  const std::string file = args.positional()[0];
  const std::vector<std::string> sets = args.values("set");
  const auto cells_option = args.value("cells");
  scheme::Scene scene =
      io::load_scene(io::RunRequest{file, sets, cells_option ? parse_count(*cells_option, "--cells") : 0});
  harness::ExactReference ref;
  harness::ExactOnMesh ex;
  try {
    ref = harness::exact_reference(scene);
    ex = harness::exact_on_mesh(ref, scene, scene.t_end);  // builds the mesh: per-cell input checks
  } catch (const InputError& e) {
    throw e.in_file(file);
  }
  io::OrderedJson out;
  out["scene"] = scene.name;
  out["solver"] = "exact";
  out["reference"] = ref.event;
  out["t"] = scene.t_end;
  io::OrderedJson cells;
  cells["x"] = ex.cells.x;
  cells["dx"] = ex.cells.dx;
  for (const auto& f : harness::kFields) cells[std::string(f.name)] = ex.cells[f.value];
  cells["e"] = ex.e;
  cells["material"] = ex.cells.material;
  out["cells"] = cells;
  out["nodes"] = {{"x", ex.node_x}, {"u", ex.node_u}};
  out["provenance"] = harness::to_json(harness::provenance());
  const std::string text = out.dump() + "\n";
  if (const auto o = args.value("out"))
    io::write_file_atomic(*o, text);
  else
    std::cout << text;
  return kExitOk;
}

}  // namespace

const Command kExactCommand{
    "exact", "the exact solution of a Riemann-type scene on its Lagrangian mesh at t_end (ep1d run's format)", kForms,
    kOptions, {}, run};

}  // namespace ep1d::cli
