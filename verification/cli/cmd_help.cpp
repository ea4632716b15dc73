// ep1d help — a command's usage and options, or every command's, generated from the command
// table (usage.cpp). `--markdown` prints the block README.md carries (test cli.readme_usage).
#include <array>
#include <iostream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 2> kOptions{{
    {.name = "all", .help = "every command's usage and options", .group = "what"},
    {.name = "markdown", .help = "every command's usage lines, aligned, as a Markdown code block (README.md's)",
     .group = "what"},
}};

constexpr std::array<UsageForm, 1> kForms{{{.name = "help", .operands = "[COMMAND]", .max_operands = 1}}};

int run(std::span<const std::string> argv) {
  const Args args(argv, kHelpCommand);
  const bool all = args.flag("all"), markdown = args.flag("markdown");
  if (args.positional().empty()) {
    if (markdown) {
      std::cout << usage_markdown();
    } else if (all) {
      for (const Command* c : commands()) std::cout << (c == commands().front() ? "" : "\n") << command_help(*c);
    } else {
      std::cout << overview();
    }
    return kExitOk;
  }
  if (all || markdown) throw InputError(all ? "--all" : "--markdown", "not with a COMMAND");
  const std::string& name = args.positional()[0];
  const Command* c = find_command(name);
  if (!c) throw InputError("", unknown_command(name));
  std::cout << command_help(*c);
  return kExitOk;
}

}  // namespace

const Command kHelpCommand{
    "help", "usage and options of a command (every command's: --all)", kForms, kOptions, {}, run};

}  // namespace ep1d::cli
