// ep1d riemann — one Riemann problem, or a batch (one JSON problem per line). A contract that
// scripts rely on: see README.md and solver/CONVENTIONS.md.
#include <array>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/harness/riemann_protocol.hpp"
#include "ep1d/riemann/riemann.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 5> kOptions{{
    {.name = "solver", .value = "NAME", .help = "Riemann solver name (ep1d list)", .required = true},
    {.name = "wave-speeds", .value = "NAME", .help = "wave-speed strategy (default: paper)"},
    {.name = "left", .value = "STATE", .help = "left state as JSON", .required = true, .forms = "single"},
    {.name = "right", .value = "STATE", .help = "right state as JSON", .required = true, .forms = "single"},
    {.name = "batch", .value = "FILE",
     .help = "file with one {[\"name\": LABEL,] \"left\": STATE, \"right\": STATE} per line", .required = true,
     .forms = "batch"},
}};

// One problem from the command line, or a batch file of them.
constexpr std::array<UsageForm, 2> kForms{{{.name = "single"}, {.name = "batch"}}};

int run(std::span<const std::string> argv) {
  const Args args(argv, kRiemannCommand);
  const RiemannSolverKind solver = parse_choice<RiemannSolverKind>(args.required("solver"), "--solver");
  const WaveSpeeds ws = parse_choice<WaveSpeeds>(args.value("wave-speeds").value_or("paper"), "--wave-speeds");

  if (const auto batch = args.value("batch")) {
    if (args.value("left") || args.value("right"))
      throw InputError("--batch", "cannot be combined with --left/--right");
    std::ifstream in(*batch);
    if (!in) throw InputError("--batch", *batch + ": cannot open file");
    std::string line;
    std::size_t lineno = 0, failures = 0;
    while (std::getline(in, line)) {
      ++lineno;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines carry no problem
      const std::string where = *batch + ":" + std::to_string(lineno);
      bool failed = false;
      std::cout << harness::answer_line(line, solver, ws, where, failed) << "\n";
      failures += failed;
    }
    std::cout.flush();
    if (failures) {
      std::cerr << "ep1d riemann: " << failures << " problem(s) could not be solved\n";
      return kExitCheckFailed;
    }
    return kExitOk;
  }

  const io::Json left = io::parse_json_text(args.required("left"), "--left");
  const io::Json right = io::parse_json_text(args.required("right"), "--right");
  std::cout << harness::answer_json(io::parse_state(left, "left"), io::parse_state(right, "right"), solver, ws).dump(2)
            << "\n";
  return kExitOk;
}

}  // namespace

const Command kRiemannCommand{
    "riemann", "solve Riemann problems (one, or a batch file of JSON lines)", kForms, kOptions,
    "STATE: {\"rho\": ..., \"u\": ..., \"p\": ..., \"s_xx\": ..., \"material\": NAME or {...}} (SI units); ep1d list\n"
    "names the solvers, the wave-speed strategies and the built-in materials",
    run};

}  // namespace ep1d::cli
