// ep1d exact — the exact solution of a Riemann-type scene on the scene's own Lagrangian mesh at
// t_end, in the format of `ep1d run` (harness/reference.hpp: exact_on_mesh).
//   ep1d exact SCENE.json [--cells N] [--set PATH=VALUE]... [--out FILE]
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

constexpr std::array<OptionSpec, 3> kSpecs{{
    {"cells", true, false, "total cell count N (every layer scaled in proportion to its length)"},
    {"set", true, true, "PATH=VALUE override by JSON path"},
    {"out", true, false, "output file (written atomically); default stdout"},
}};

}  // namespace

int cmd_exact(std::span<const std::string> argv) {
  const Args args(argv, kSpecs, 1);
  if (args.positional().empty()) throw InputError("SCENE", "missing the scene file (ep1d exact SCENE.json)");
  const std::string file = args.positional()[0];
  const std::vector<std::string> sets = args.values("set");
  scheme::Scene scene = io::load_scene(file, sets);
  if (const auto cells = args.value("cells")) scheme::scale_cells(scene, parse_count(*cells, "--cells"));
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

}  // namespace ep1d::cli
