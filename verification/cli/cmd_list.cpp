// ep1d list — every named choice, read from the registry tables (nothing is listed by hand here).
#include <algorithm>
#include <array>
#include <iostream>

#include "cli.hpp"
#include "ep1d/core/eos.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/harness/riemann_checks.hpp"
#include "ep1d/io/model_json.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 1> kOptions{{{.name = "json", .help = "print JSON instead of text"}}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "list"}}};

/// The choice of kind E that an options struct makes, by the key `io::to_json(Options)` writes it
/// under (the one mapping of options fields to names).
std::string chosen(const Options& o, std::string_view key) { return io::to_json(o)[std::string(key)].get<std::string>(); }

/// Each choice's name and summary, with whether it is the default (Options{}) and the paper's
/// (kPaperOptions), so a user sees what a run without --set does and what the paper printed.
template <NamedChoice E>
io::OrderedJson table_json(std::string_view key) {
  const std::string def = chosen(Options{}, key), paper = chosen(kPaperOptions, key);
  io::OrderedJson a = io::OrderedJson::array();
  for (const auto& c : choices(E{}))
    a.push_back({{"name", c.name}, {"default", c.name == def}, {"paper", c.name == paper}, {"summary", c.summary}});
  return a;
}

template <NamedChoice E>
void print_table(std::ostream& os, std::string_view title, std::string_view key) {
  const std::string def = chosen(Options{}, key), paper = chosen(kPaperOptions, key);
  os << title << ":\n";
  for (const auto& c : choices(E{})) {
    std::string mark;
    if (c.name == def) mark += "[default]";
    if (c.name == paper) mark += mark.empty() ? "[paper]" : " [paper]";
    if (!mark.empty()) mark += " ";
    os << "  " << c.name << std::string(16 - std::min<std::size_t>(15, c.name.size()), ' ') << mark << c.summary << "\n";
  }
}

/// The invariants each built-in solver claims with each strategy (harness/riemann_checks.hpp), and
/// the checks it does not satisfy: what `ep1d verify riemann --solver NAME` holds it to.
io::OrderedJson claims_json() {
  io::OrderedJson a = io::OrderedJson::array();
  for (const auto& solver : choices(RiemannSolverKind{})) {
    for (const auto& ws : choices(WaveSpeeds{})) {
      if (solver.value == RiemannSolverKind::exact && ws.value != WaveSpeeds::paper) continue;  // no strategy
      const auto claimed = harness::builtin_claims(solver.value, ws.value);
      io::OrderedJson fails = io::OrderedJson::array();
      for (const auto& c : harness::riemann_checks())
        if (std::find(claimed.begin(), claimed.end(), c.name) == claimed.end()) fails.push_back(c.name);
      a.push_back({{"solver", solver.name},
                   {"wave_speeds", solver.value == RiemannSolverKind::exact ? io::OrderedJson(nullptr) : io::OrderedJson(ws.name)},
                   {"satisfies", claimed},
                   {"does_not_satisfy", fails}});
    }
  }
  return a;
}

int run(std::span<const std::string> argv) {
  const Args args(argv, kListCommand);
  const std::array<std::string_view, 3> eos_types{MieGruneisen::type_name, IdealGas::type_name,
                                                  StiffenedGas::type_name};
  if (args.flag("json")) {
    io::OrderedJson o;
    o["solvers"] = table_json<RiemannSolverKind>("riemann");
    o["wave_speeds"] = table_json<WaveSpeeds>("wave_speeds");
    o["reconstructions"] = table_json<Reconstruction>("reconstruction");
    o["weights"] = table_json<WenoWeights>("weights");
    o["variables"] = table_json<ReconVariables>("variables");
    o["meshes"] = table_json<WenoMesh>("mesh");
    o["flattenings"] = table_json<Flattening>("flattening");
    o["time"] = table_json<TimeIntegrator>("time");
    o["stress_updates"] = table_json<StressUpdate>("stress_update");
    o["materials"] = io::OrderedJson::array();
    for (const auto name : builtin_material_names()) o["materials"].push_back(io::to_json(builtin_material(name)));
    o["eos_types"] = eos_types;
    o["riemann_invariants"] = claims_json();
    std::cout << o.dump(2) << "\n";
    return kExitOk;
  }
  print_table<RiemannSolverKind>(std::cout, "solvers (--solver, scheme.riemann)", "riemann");
  print_table<WaveSpeeds>(std::cout, "wave-speed strategies (--wave-speeds, scheme.wave_speeds)", "wave_speeds");
  print_table<Reconstruction>(std::cout, "reconstructions (scheme.reconstruction)", "reconstruction");
  print_table<WenoWeights>(std::cout, "WENO weights (scheme.weights)", "weights");
  print_table<ReconVariables>(std::cout, "reconstruction variables (scheme.variables)", "variables");
  print_table<WenoMesh>(std::cout, "WENO mesh coefficients (scheme.mesh)", "mesh");
  print_table<Flattening>(std::cout, "strong-shock flattening (scheme.flattening)", "flattening");
  print_table<TimeIntegrator>(std::cout, "time integrators (scheme.time)", "time");
  print_table<StressUpdate>(std::cout, "stress updates (scheme.stress_update)", "stress_update");
  std::cout << "materials (built in):\n";
  for (const auto name : builtin_material_names()) std::cout << "  " << io::to_json(builtin_material(name)).dump() << "\n";
  std::cout << "EOS types:\n";
  for (const auto t : eos_types) std::cout << "  " << t << "\n";
  std::cout << "Riemann invariants (ep1d verify riemann --solver NAME [--wave-speeds NAME]; a check not listed as\n"
               "satisfied fails on that solver's report card):\n";
  for (const auto& row : claims_json()) {
    std::string who = row["solver"].get<std::string>();
    if (!row["wave_speeds"].is_null()) who += " / " + row["wave_speeds"].get<std::string>();
    std::cout << "  " << who << "\n    does not satisfy:";
    for (const auto& c : row["does_not_satisfy"]) std::cout << " " << c.get<std::string>();
    if (row["does_not_satisfy"].empty()) std::cout << " (none)";
    std::cout << "\n";
  }
  return kExitOk;
}

}  // namespace

const Command kListCommand{
    "list", "list the named choices: solvers, wave speeds, schemes, materials, EOS types", kForms, kOptions, {}, run};

}  // namespace ep1d::cli
