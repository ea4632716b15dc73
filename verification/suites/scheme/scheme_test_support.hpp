// Shared helpers of the scheme suites: load a scene file (with --set style overrides and a cell
// count), run it, and compare runs.
#pragma once

#include <initializer_list>
#include <span>
#include <vector>

#include <gtest/gtest.h>
#include <string>

#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::test {

inline std::string scene_path(const std::string& name) { return std::string(EP1D_SCENES_DIR) + "/" + name + ".json"; }

/// A scene file with `--set` overrides and (cells > 0) `--cells`.
inline scheme::Scene load_scene(const std::string& name, std::span<const std::string> sets, std::size_t cells = 0) {
  return io::load_scene(io::RunRequest{scene_path(name), {sets.begin(), sets.end()}, cells});
}
inline scheme::Scene load_scene(const std::string& name, std::initializer_list<std::string> sets = {},
                                std::size_t cells = 0) {
  const std::vector<std::string> v(sets);
  return load_scene(name, std::span<const std::string>(v), cells);
}

/// gtest parameter names "scene_riemann_reconstruction" (dashes become underscores).
template <class Param>
std::string scene_case_name(const ::testing::TestParamInfo<Param>& info) {
  const Param& p = info.param;
  std::string n = std::string(p.scene) + "_" + p.riemann + "_" + p.reconstruction;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

}  // namespace ep1d::test
