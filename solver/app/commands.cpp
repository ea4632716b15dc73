// The command table: one line per command. Keep it sorted by workflow, not alphabetically.
#include <array>

#include "cli.hpp"

namespace ep1d::cli {

std::span<const Command> commands() {
  static constexpr std::array<Command, 4> kCommands{{
      {"riemann", "solve Riemann problems (one, or a batch file of JSON lines)",
       "ep1d riemann --solver NAME [--wave-speeds NAME] --left STATE --right STATE\n"
       "ep1d riemann --solver NAME [--wave-speeds NAME] --batch FILE\n"
       "  STATE: {\"rho\": ..., \"u\": ..., \"p\": ..., \"s_xx\": ..., \"material\": NAME or {...}}",
       cmd_riemann},
      {"run", "run a scene with the Lagrangian scheme", "ep1d run SCENE.json [--cells N] [--set PATH=VALUE]... [--out FILE]", cmd_run},
      {"report", "the main job: run the verification campaign and write reports/ (Markdown)",
       "ep1d report [--out-dir DIR] [--cases FILE]", cmd_report},
      {"list", "list the named choices: solvers, wave speeds, schemes, materials, EOS types", "ep1d list [--json]",
       cmd_list},
  }};
  return kCommands;
}

}  // namespace ep1d::cli
