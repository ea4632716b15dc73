// The command table: one line per command. Keep it sorted by workflow, not alphabetically.
#include <array>

#include "cli.hpp"

namespace ep1d::cli {

std::span<const Command> commands() {
  static constexpr std::array<Command, 10> kCommands{{
      {"riemann", "solve Riemann problems (one, or a batch file of JSON lines)",
       "ep1d riemann --solver NAME [--wave-speeds NAME] --left STATE --right STATE\n"
       "ep1d riemann --solver NAME [--wave-speeds NAME] --batch FILE\n"
       "  STATE: {\"rho\": ..., \"u\": ..., \"p\": ..., \"s_xx\": ..., \"material\": NAME or {...}}",
       cmd_riemann},
      {"run", "run a scene with the Lagrangian scheme", "ep1d run SCENE.json [--cells N] [--set PATH=VALUE]... [--out FILE]", cmd_run},
      {"exact", "the exact solution of a Riemann-type scene on its Lagrangian mesh at t_end (ep1d run's format)",
       "ep1d exact SCENE.json [--cells N] [--set PATH=VALUE]... [--out FILE]", cmd_exact},
      {"converge", "order of accuracy of a scene over a ladder of resolutions (Markdown table; JSON with --out)",
       "ep1d converge SCENE.json --cells 50,100,200,400 [--reference exact | --reference-cells N | --reference-file F]\n"
       "              [--normalisation absolute|paper] [--set PATH=VALUE]... [--threads N] [--out FILE]",
       cmd_converge},
      {"family", "scene families: list the generated members, write them as scenes, check convergence on every member",
       "ep1d family list FAMILY.json [--json]\n"
       "ep1d family write FAMILY.json --out-dir DIR\n"
       "ep1d family check FAMILY.json [--tier full|fast] [--member PREFIX]... [--sample K] [--cells N,...] [--set PATH=VALUE]...\n"
       "                  [--threads N] [--out FILE] [--markdown FILE] [--verbose]",
       cmd_family},
      {"compare", "one scene, several Riemann solvers side by side: errors, interface sigma jump, cost",
       "ep1d compare SCENE.json [--solvers mhllcep,hllce] [--cells N] [--set PATH=VALUE]... [--reference-file F]",
       cmd_compare},
      {"golden", "check outputs against the approved goldens; approve (the only writer); list stale ones",
       "ep1d golden check [--golden-dir DIR] [--scenes-dir DIR] [--variants V,...] [ID|SCENE...]\n"
       "ep1d golden approve ID|SCENE... --reason \"...\" [--golden-dir DIR] [--scenes-dir DIR]\n"
       "ep1d golden list [--golden-dir DIR] [--scenes-dir DIR]",
       cmd_golden},
      {"report", "the main job: run the verification campaign and write reports/ (Markdown)",
       "ep1d report [--out-dir DIR] [--scenes-dir DIR] [--golden-dir DIR] [--cases FILE] [--threads N]", cmd_report},
      {"bench", "performance figures: ns per Riemann call, per cell-step (Markdown; JSON with --out)",
       "ep1d bench [--quick] [--out FILE] [--report FILE [--callgrind FILE]] [--scenes-dir DIR]", cmd_bench},
      {"list", "list the named choices: solvers, wave speeds, schemes, materials, EOS types", "ep1d list [--json]",
       cmd_list},
  }};
  return kCommands;
}

}  // namespace ep1d::cli
