// The ep1d command line: a table of commands, strict option parsing, and one exit-code policy.
//   0 success; 1 a check failed (e.g. a batch line could not be solved, a golden differs);
//   2 bad input (file, JSON path, what was expected); 3 a physical blow-up during a run.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ep1d::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitBlowUp = 3;

struct OptionSpec {
  std::string_view name;   ///< without the leading "--"
  bool takes_value;
  bool repeatable;
  std::string_view help;
};

/// Parsed arguments of one command. Unknown options and missing values are InputErrors.
class Args {
 public:
  Args(std::span<const std::string> argv, std::span<const OptionSpec> specs, std::size_t max_positional);
  [[nodiscard]] bool flag(std::string_view name) const;
  [[nodiscard]] std::optional<std::string> value(std::string_view name) const;
  [[nodiscard]] std::string required(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> values(std::string_view name) const;
  [[nodiscard]] const std::vector<std::string>& positional() const noexcept { return positional_; }

 private:
  std::multimap<std::string, std::string, std::less<>> opts_;
  std::vector<std::string> positional_;
};

struct Command {
  std::string_view name;
  std::string_view summary;
  std::string_view usage;
  int (*run)(std::span<const std::string> args);
};

/// A positive integer option value ("--cells 400"); anything else is an InputError naming the option.
[[nodiscard]] std::size_t parse_count(const std::string& text, const std::string& option);

/// All commands (commands.cpp). Each command lives in its own cmd_*.cpp.
[[nodiscard]] std::span<const Command> commands();

// Commands.
int cmd_riemann(std::span<const std::string> args);
int cmd_list(std::span<const std::string> args);
int cmd_run(std::span<const std::string> args);
int cmd_report(std::span<const std::string> args);
int cmd_golden(std::span<const std::string> args);
int cmd_converge(std::span<const std::string> args);
int cmd_exact(std::span<const std::string> args);
int cmd_compare(std::span<const std::string> args);
int cmd_bench(std::span<const std::string> args);
int cmd_family(std::span<const std::string> args);

}  // namespace ep1d::cli
