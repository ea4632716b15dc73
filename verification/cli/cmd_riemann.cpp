// ep1d riemann — one Riemann problem, or a batch (one JSON problem per line). A contract that
// scripts rely on: see README.md and solver/CONVENTIONS.md.
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/io/model_json.hpp"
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

bool all_finite(const RiemannResult& r) {
  const double v[] = {r.u_star, r.sigma_star, r.sigma_star_right, r.left_star.rho, r.left_star.p,
                      r.left_star.e, r.right_star.rho, r.right_star.p, r.right_star.e,
                      r.lambda_left, r.lambda_right};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// The exact solver's wave list, in x order: {"side", "kind", "speed" | "head"/"tail", "state"}
// ("state": the state behind the wave, towards the contact; for the contact, the left star state).
io::OrderedJson exact_waves_json(const io::StateWithMaterial& l, const io::StateWithMaterial& r) {
  const exact::ExactSolution x = exact::solve_exact(l.state, r.state, l.material, r.material);
  io::OrderedJson waves = io::OrderedJson::array();
  const std::size_t nl = x.left_waves().size();
  std::size_t i = 0;
  for (const exact::Wave& w : x.waves()) {
    io::OrderedJson j;
    j["side"] = i < nl ? "left" : (i == nl ? "contact" : "right");
    j["kind"] = name_of(w.kind);
    if (exact::is_fan(w.kind)) {
      j["head"] = w.head;
      j["tail"] = w.tail;
    } else {
      j["speed"] = w.speed();
    }
    j["state"] = io::to_json(w.behind);
    if (w.kind == exact::WaveKind::contact) j["state"] = io::to_json(x.left_star);
    waves.push_back(std::move(j));
    ++i;
  }
  return waves;
}

io::OrderedJson solve_one(const io::Json& left, const io::Json& right, RiemannSolverKind solver, WaveSpeeds ws) {
  const auto l = io::parse_state(left, "left");
  const auto r = io::parse_state(right, "right");
  const RiemannResult res = solve_riemann(solver, ws, l.state, r.state, l.material, r.material);
  if (!all_finite(res)) throw PhysicsError("the solver returned a non-finite result for these states");
  io::OrderedJson out = io::riemann_to_json(res, solver, ws);
  if (solver == RiemannSolverKind::exact) out["waves"] = exact_waves_json(l, r);
  return out;
}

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
      try {
        const io::Json problem = io::parse_json_text(line, "");
        io::ObjectReader r(problem, "");
        const auto name = r.optional_string("name");  // an optional label, echoed first
        const io::Json& left = r.at("left");
        const io::Json& right = r.at("right");
        r.finish();
        io::OrderedJson result = solve_one(left, right, solver, ws);
        if (name) {
          io::OrderedJson labelled{{"name", *name}};
          labelled.update(result);
          result = std::move(labelled);
        }
        std::cout << result.dump() << "\n";
      } catch (const std::exception& e) {
        ++failures;
        std::cout << io::OrderedJson{{"error", where + ": " + e.what()}}.dump() << "\n";
      }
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
  std::cout << solve_one(left, right, solver, ws).dump(2) << "\n";
  return kExitOk;
}

}  // namespace

const Command kRiemannCommand{
    "riemann", "solve Riemann problems (one, or a batch file of JSON lines)", kForms, kOptions,
    "STATE: {\"rho\": ..., \"u\": ..., \"p\": ..., \"s_xx\": ..., \"material\": NAME or {...}} (SI units); ep1d list\n"
    "names the solvers, the wave-speed strategies and the built-in materials",
    run};

}  // namespace ep1d::cli
