// ep1d — the command line: the verification harness's front door (commands in cmd_*.cpp).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "ep1d/core/error.hpp"

namespace {

bool is_help(const std::string& a) { return a == "--help" || a == "-h"; }

/// `ep1d CMD --help`, and `ep1d CMD SUB --help` for a command with sub-commands.
bool asks_for_help(const ep1d::cli::Command& c, const std::vector<std::string>& args) {
  if (args.empty()) return false;
  if (is_help(args[0])) return true;
  if (args.size() < 2 || !is_help(args[1]) || !c.has_subcommands()) return false;
  for (const auto& f : c.forms)
    if (f.name == args[0]) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ep1d::cli;
  if (argc < 2) {
    std::cerr << overview();
    return kExitBadInput;
  }
  const std::string name = argv[1];
  if (is_help(name)) {
    std::cout << overview();
    return kExitOk;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  const Command* c = find_command(name);
  if (!c) {
    std::cerr << "ep1d: " << unknown_command(name) << "\n\n" << overview();
    return kExitBadInput;
  }
  if (asks_for_help(*c, args)) {
    std::cout << command_help(*c);
    return kExitOk;
  }
  try {
    return c->run(args);
  } catch (const ep1d::InputError& e) {
    std::cerr << "ep1d " << name << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ep1d::PhysicsError& e) {
    std::cerr << "ep1d " << name << ": blow-up: " << e.what() << "\n";
    return kExitBlowUp;
  } catch (const std::exception& e) {
    std::cerr << "ep1d " << name << ": internal error: " << e.what() << "\n";
    return kExitCheckFailed;
  }
}
