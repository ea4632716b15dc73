// Shared helpers of the scheme suites: load a scene file (with --set style overrides and a cell
// count), run it, and compare runs.
#pragma once

#include <initializer_list>
#include <string>

#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::test {

inline std::string scene_path(const std::string& name) { return std::string(EP1D_SCENES_DIR) + "/" + name + ".json"; }

/// A scene file with `--set` overrides and (cells > 0) `--cells`.
inline scheme::Scene load_scene(const std::string& name, std::initializer_list<std::string> sets = {},
                                std::size_t cells = 0) {
  io::Json doc = io::read_json_file(scene_path(name));
  for (const auto& s : sets) io::apply_set(doc, s);
  scheme::Scene sc = io::parse_scene(doc);
  if (cells) scheme::scale_cells(sc, cells);
  return sc;
}

}  // namespace ep1d::test
