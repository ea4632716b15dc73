// The command table, in workflow order (not alphabetical): `ep1d help` and README.md's usage
// block list the commands in this order. Each Command is defined in its cmd_*.cpp, next to its
// option table.
#include <array>

#include "cli.hpp"

namespace ep1d::cli {

std::span<const Command* const> commands() {
  static constexpr std::array<const Command*, 12> kCommands{
      &kRiemannCommand, &kRunCommand,    &kExactCommand,  &kConvergeCommand, &kFamilyCommand,
      &kCompareCommand, &kVerifyCommand, &kGoldenCommand, &kReportCommand,   &kBenchCommand,
      &kListCommand,    &kHelpCommand,
  };
  return kCommands;
}

}  // namespace ep1d::cli
