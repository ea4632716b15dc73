// The ep1d command line: a table of commands, strict option parsing, and one exit-code policy.
//   0 success; 1 a check failed (e.g. a batch line could not be solved, a golden differs);
//   2 bad input (file, JSON path, what was expected); 3 a physical blow-up during a run.
//
// Each command is one `Command`: its forms (sub-commands, or the ways of calling it), their
// operands and its option table. The table is the single source of the parse (which options a
// form takes, values, repeats, exclusive groups) and of the usage and help text (usage.cpp), which
// `ep1d help` prints and README.md's usage block is (`ep1d help --markdown`, test cli.readme_usage).
#pragma once

#include <cstddef>
#include <limits>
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

/// Operands without limit ("ID|SCENE...").
inline constexpr std::size_t kManyOperands = std::numeric_limits<std::size_t>::max();

/// One option of a command.
struct OptionSpec {
  std::string_view name;         ///< without the leading "--"
  std::string_view value = {};   ///< its value as the usage shows it ("N", "FILE", "N,...", "full|fast"); empty: a flag
  std::string_view help = {};
  bool required = false;         ///< in every form it belongs to (printed without brackets)
  bool repeatable = false;       ///< may be given more than once ("[--set PATH=VALUE]...")
  std::string_view forms = {};   ///< the forms it belongs to, space-separated ("check approve"); empty: all
  std::string_view group = {};   ///< options of one group exclude each other: "[--a X | --b Y]"
  std::string_view inside = {};  ///< only with that option, printed in its brackets: "[--report FILE [--callgrind FILE]]"

  [[nodiscard]] constexpr bool takes_value() const noexcept { return !value.empty(); }
};

/// One usage line of a command: a sub-command ("golden check"), or for a command without
/// sub-commands one way of calling it ("riemann" with --left/--right, or with --batch).
struct UsageForm {
  std::string_view name;           ///< the sub-command's word, or the form's label
  bool subcommand = false;         ///< the name is typed (ep1d golden check ...); forms are all or none sub-commands
  std::string_view operands = {};  ///< the positional arguments as the usage shows them ("SCENE.json", "[ID|SCENE...]")
  std::size_t max_operands = 0;
};

struct Command {
  std::string_view name;
  std::string_view summary;
  std::span<const UsageForm> forms;
  std::span<const OptionSpec> options;
  std::string_view notes;  ///< printed after the options by `ep1d help CMD` (e.g. what STATE is)
  int (*run)(std::span<const std::string> args);

  [[nodiscard]] bool has_subcommands() const noexcept { return !forms.empty() && forms.front().subcommand; }
};

/// Whether `option` belongs to `form` (its `forms` list is empty or names it; "" : every form).
[[nodiscard]] bool in_form(const OptionSpec& option, std::string_view form);
/// "--name VALUE" (or "--name" for a flag), as usage lines and messages print an option.
[[nodiscard]] std::string option_text(const OptionSpec& option);

/// Parsed arguments of one command, checked against its table: for a command with sub-commands
/// the first argument is the sub-command, and only that form's options are accepted. Unknown
/// options and sub-commands, missing values, repeats, excluded combinations and surplus operands
/// are InputErrors naming the option (and the nearest known name, when one is close).
class Args {
 public:
  Args(std::span<const std::string> argv, const Command& command);
  [[nodiscard]] std::string_view subcommand() const noexcept { return subcommand_; }  ///< "" without sub-commands
  [[nodiscard]] bool flag(std::string_view name) const;
  [[nodiscard]] std::optional<std::string> value(std::string_view name) const;
  [[nodiscard]] std::string required(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> values(std::string_view name) const;
  [[nodiscard]] const std::vector<std::string>& positional() const noexcept { return positional_; }

 private:
  std::string_view subcommand_;
  std::multimap<std::string, std::string, std::less<>> opts_;
  std::vector<std::string> positional_;
};

/// A positive integer option value ("--cells 400"); anything else is an InputError naming the option.
[[nodiscard]] std::size_t parse_count(const std::string& text, const std::string& option);

/// All commands in workflow order (commands.cpp). Each command lives in its own cmd_*.cpp.
[[nodiscard]] std::span<const Command* const> commands();
[[nodiscard]] const Command* find_command(std::string_view name);
/// "unknown command \"X\"; expected one of ...", with the nearest command's name when one is close.
[[nodiscard]] std::string unknown_command(std::string_view name);

// ---- Usage and help, generated from the tables (usage.cpp) -----------------------------------
/// The usage lines of every form of `c`, wrapped at 100 columns; `name_width` pads the command's
/// name (the aligned block of every command).
[[nodiscard]] std::string usage_lines(const Command& c, std::size_t name_width = 0);
/// `ep1d help CMD`: the usage lines, the summary, the options with their help, the notes.
[[nodiscard]] std::string command_help(const Command& c);
/// `ep1d help` / `ep1d --help`: every command with its summary.
[[nodiscard]] std::string overview();
/// `ep1d help --markdown`: every command's usage lines, aligned, in a fenced block (README.md's).
[[nodiscard]] std::string usage_markdown();

// Commands (cmd_*.cpp): each defines its Command next to its option table.
extern const Command kRiemannCommand;
extern const Command kRunCommand;
extern const Command kExactCommand;
extern const Command kConvergeCommand;
extern const Command kFamilyCommand;
extern const Command kCompareCommand;
extern const Command kVerifyCommand;
extern const Command kGoldenCommand;
extern const Command kReportCommand;
extern const Command kBenchCommand;
extern const Command kListCommand;
extern const Command kHelpCommand;

}  // namespace ep1d::cli
