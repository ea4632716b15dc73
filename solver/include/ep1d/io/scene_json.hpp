// ep1d/io/scene_json.hpp — the scene file schema (verification/scenes/*.json) and the `ep1d run`
// output document.
//
// Scene (strict: unknown keys, missing required keys, wrong types and unphysical values are
// InputErrors naming the JSON path):
//   {"name": STRING, "description": STRING (optional),
//    "materials": {KEY: MATERIAL-OBJECT or built-in name, ...},          (io/model_json.hpp)
//    "layers": [{"material": KEY, "x": [x0, x1], "cells": INTEGER >= 1,
//                "initial": {"rho": F, "u": F, "p": F, "s_xx": F}}, ...],  left to right, contiguous
//    "boundaries": {"left": B, "right": B},
//    "t_end": NUMBER > 0,
//    "scheme": {"riemann", "wave_speeds", "reconstruction", "weights", "variables", "mesh", "time",
//               "stress_update": NAME, "cfl": NUMBER in (0, 1]}   (all optional: Options{} defaults)}
//   F: a number, or the smooth form {"mean": a, "amplitude": b, "wavelength": L > 0, "phase": phi}
//      meaning a + b sin(2 pi x / L + phi) (phase optional, default 0); used by accuracy.json (5.1).
//      Cell averages of the sine form are taken by Gauss quadrature (MODEL.md 2.12).
//   B: {"type": "periodic" | "wall" | "free" | "transmissive"} or {"type": "piston", "u": NUMBER}.
//      periodic must be on both sides or neither.
// Two material keys with identical parameters are one material to the interface marker (4.16).
//
// Output of `ep1d run` (run_to_json):
//   {"scene", "options": {every resolved choice}, "t", "steps",
//    "cells": {"x" (Eulerian centres at t), "dx", "rho", "u", "p", "s_xx", "sigma", "e", "material"},
//    "nodes": {"x", "u"},
//    "conservation": {"mass": {"initial", "final"}, "momentum": {...}, "energy": {...},
//                     "boundary_work": {"initial": {"momentum", "energy"}, "final": {...}}},
//    "timing": {"wall_s", "cell_steps", "ns_per_cell_step"}}
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/io/json_reader.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::io {

[[nodiscard]] scheme::Scene parse_scene(const Json& j);
/// The "scheme" object onto Options (missing keys keep the Options{} defaults).
[[nodiscard]] Options parse_scheme_options(const Json& j, const std::string& path);

/// `--set PATH=VALUE`: assigns VALUE (parsed as JSON when it is valid JSON, else taken as a string)
/// at PATH ("scheme.riemann", "layers[1].cells", "boundaries.left.u"). Array elements must exist;
/// missing object keys on the way are created (the strict parse then rejects what is not schema).
void apply_set(Json& doc, std::string_view assignment);

/// What to run: a scene file, its `--set` overrides in order, and the total number of cells
/// (0 keeps the file's own; otherwise scheme::scale_cells distributes them over the layers).
struct RunRequest {
  std::string scene_file;
  std::vector<std::string> sets;
  std::size_t cells = 0;
};

/// The one scene loader: reads the request's file, applies the overrides in order, parses it
/// strictly and scales the cells. Every InputError is prefixed with the file name.
[[nodiscard]] scheme::Scene load_scene(const RunRequest& request);

/// The same for a scene document already in memory (a family member, a golden's scene read for its
/// digest); `origin` names it in errors (empty: the errors name only the field).
[[nodiscard]] scheme::Scene load_scene(Json doc, std::span<const std::string> sets, std::size_t cells,
                                       const std::string& origin);

/// load_scene(RunRequest{file, sets, 0}).
[[nodiscard]] scheme::Scene load_scene(const std::string& file, std::span<const std::string> sets = {});

[[nodiscard]] OrderedJson run_to_json(const scheme::RunResult& r);

}  // namespace ep1d::io
