// ep1d/harness/scheme_protocol.hpp — the scheme protocol: an external code run on the harness's
// scenes, its outputs measured like ep1d's own (harness/study.hpp).
//
// The command is a template with three placeholders, replaced by shell-quoted values:
//   {scene}  a scene file in ep1d's scene format (solver/include/ep1d/io/scene_json.hpp), with every
//            material written inline as an object and each layer's "cells" already set for N;
//   {cells}  N, the total number of cells;
//   {out}    where the code must write its state at t_end, in the `ep1d run` output format:
//            {"t": T, "cells": {"x", "dx", "rho", "u", "p", "s_xx"[, "sigma", "material", "e"]}}
//            (cell centres and widths, m; SI units; "sigma" defaults to s_xx - p, "material" to one
//            material; other keys are ignored).
// A non-zero exit, a timeout, a missing or malformed output, or arrays of the wrong length stop the
// study with a message naming the scene, N and the cause.
#pragma once

#include <string>

#include "ep1d/harness/study.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::harness {

/// The scene document an external code receives for `scene` at its resolution (see above).
[[nodiscard]] io::OrderedJson protocol_scene(const io::Json& scene_doc, const scheme::Scene& scene);

/// A study's level runner for an external code: writes the scene into `work_dir`, runs the command
/// there, reads the output. Thread-safe (each level has its own files).
[[nodiscard]] LevelRunner command_level_runner(std::string command_template, io::Json scene_doc, std::string work_dir,
                                               double timeout_seconds);

}  // namespace ep1d::harness
