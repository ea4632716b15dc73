// ep1d — the thin command-line front end of the ep1d library.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "ep1d/core/error.hpp"

namespace {

void usage(std::ostream& os) {
  os << "ep1d — verification harness for 1D elastic-plastic Riemann solvers\n\nusage: ep1d COMMAND [OPTIONS]\n\n";
  for (const auto& c : ep1d::cli::commands()) os << "  " << c.name << "\t" << c.summary << "\n";
  os << "\nep1d COMMAND --help shows a command's usage.\n"
        "exit codes: 0 ok, 1 a check failed, 2 bad input, 3 the run blew up\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ep1d::cli;
  if (argc < 2) {
    usage(std::cerr);
    return kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(std::cout);
    return kExitOk;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : commands()) {
    if (c.name != name) continue;
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
      std::cout << c.usage << "\n";
      return kExitOk;
    }
    try {
      return c.run(args);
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
  std::cerr << "ep1d: unknown command \"" << name << "\"\n\n";
  usage(std::cerr);
  return kExitBadInput;
}
