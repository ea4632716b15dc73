// Shared helpers of the robustness suites: the hard scenes (verification/scenes/hard/*.json), the
// ep1d executable run as a child process, and scratch folders.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include "ep1d/harness/stability.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::test {

inline std::string hard_scene_path(const std::string& name) {
  return std::string(EP1D_SCENES_DIR) + "/hard/" + name + ".json";
}

/// A hard scene with `--set` overrides and (cells > 0) `--cells`.
inline scheme::Scene load_hard_scene(const std::string& name, std::initializer_list<std::string> sets = {},
                                     std::size_t cells = 0) {
  const std::vector<std::string> v(sets);
  return io::load_scene(io::RunRequest{hard_scene_path(name), v, cells});
}

/// A fresh empty folder under the system temp dir, removed with the object.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("ep1d-robustness-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Every entry's file name (sorted).
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(path_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
  }

 private:
  std::filesystem::path path_;
};

/// Runs `ep1d ARGS...` with stdout and stderr captured (through files in `scratch`).
inline CliResult run_cli(const std::vector<std::string>& args, const ScratchDir& scratch) {
  return run_cli(args, scratch.path());
}

}  // namespace ep1d::test
