// ep1d run — run a scene with the Lagrangian scheme (a contract: README, io/scene_json.hpp).
// Output JSON to FILE (atomically) or to stdout. A progress bar goes to stderr when stderr is a
// terminal. A blow-up throws PhysicsError (exit 3) and writes no output.
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <unistd.h>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 3> kOptions{{
    {.name = "cells", .value = "N", .help = "total cell count N (every layer scaled in proportion to its length)"},
    {.name = "set", .value = "PATH=VALUE", .help = "override by JSON path, e.g. scheme.riemann=hllce, t_end=1e-6",
     .repeatable = true},
    {.name = "out", .value = "FILE", .help = "output file (written atomically); default stdout"},
}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "run", .operands = "SCENE.json", .max_operands = 1}}};

class Progress {
 public:
  explicit Progress(double t_end) : t_end_(t_end), start_(std::chrono::steady_clock::now()), last_(start_) {}
  void operator()(std::size_t step, double t) {
    const auto now = std::chrono::steady_clock::now();
    if (t < t_end_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double frac = t / t_end_;
    const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
    constexpr int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r[%-*.*s] step %zu  t/t_end %5.1f%%  ETA %.1f s ", width, filled,
                 "##############################", step, 100.0 * frac, eta);
    if (t >= t_end_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  double t_end_;
  std::chrono::steady_clock::time_point start_, last_;
};

int run(std::span<const std::string> argv) {
  const Args args(argv, kRunCommand);
  if (args.positional().empty()) throw InputError("SCENE", "missing the scene file (ep1d run SCENE.json)");
  const std::string file = args.positional()[0];

  const std::vector<std::string> sets = args.values("set");
  const auto cells_option = args.value("cells");
  scheme::Scene scene =
      io::load_scene(io::RunRequest{file, sets, cells_option ? parse_count(*cells_option, "--cells") : 0});

  scheme::RunControl control;
  std::optional<Progress> progress;
  if (::isatty(STDERR_FILENO)) {
    progress.emplace(scene.t_end);
    control.on_step = [&](std::size_t step, double t) { (*progress)(step, t); };
  }
  // Varying initial data are checked cell by cell when the mesh is built (scheme/mesh.cpp): those
  // InputErrors name the layer but not the file, so the file is added here.
  scheme::RunResult result;
  try {
    result = scheme::run(scene, control);
  } catch (const InputError& e) {
    throw e.in_file(file);
  }
  const std::string text = io::run_to_json(result).dump() + "\n";
  if (const auto out = args.value("out"))
    io::write_file_atomic(*out, text);
  else
    std::cout << text;
  return kExitOk;
}

}  // namespace

const Command kRunCommand{"run", "run a scene with the Lagrangian scheme", kForms, kOptions, {}, run};

}  // namespace ep1d::cli
