// Usage and help text, generated from the command table (cli.hpp): nothing here names an option.
#include <algorithm>
#include <string>
#include <vector>

#include "cli.hpp"

namespace ep1d::cli {
namespace {

constexpr std::size_t kWidth = 100;  ///< usage lines wrap before this column

/// The words of one usage line after the command (and sub-command): the operands, then every
/// option of the form in table order. An exclusive group is one "[--a X | --b Y]" where its first
/// member stands; an option with `inside` is printed within its host's brackets.
std::vector<std::string> usage_atoms(const Command& c, const UsageForm& f) {
  std::vector<std::string> out;
  if (!f.operands.empty()) out.emplace_back(f.operands);
  std::vector<std::string_view> groups_done;
  for (const auto& o : c.options) {
    if (!in_form(o, f.name) || !o.inside.empty()) continue;
    if (!o.group.empty()) {
      if (std::find(groups_done.begin(), groups_done.end(), o.group) != groups_done.end()) continue;
      groups_done.push_back(o.group);
      std::string g;
      for (const auto& m : c.options)
        if (m.group == o.group && in_form(m, f.name)) g += (g.empty() ? "[" : " | ") + option_text(m);
      out.push_back(g + "]");
      continue;
    }
    std::string t = option_text(o);
    for (const auto& n : c.options)
      if (n.inside == o.name && in_form(n, f.name)) t += " [" + option_text(n) + "]";
    if (!o.required) t = "[" + t + "]";
    if (o.repeatable) t += "...";
    out.push_back(std::move(t));
  }
  return out;
}

/// "check, approve: " before an option's help when the command has sub-commands and the option
/// belongs to some of them only.
std::string forms_prefix(const Command& c, const OptionSpec& o) {
  if (!c.has_subcommands() || o.forms.empty()) return {};
  std::string out;
  for (const auto& f : c.forms)
    if (in_form(o, f.name)) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out + ": ";
}

}  // namespace

std::string usage_lines(const Command& c, std::size_t name_width) {
  std::string out;
  for (const auto& f : c.forms) {
    std::string head = "ep1d " + std::string(c.name);
    head.resize(std::max(head.size(), 5 + name_width), ' ');
    if (f.subcommand) head.append(" ").append(f.name);
    std::string line = head;
    for (const auto& atom : usage_atoms(c, f)) {
      if (line.size() > head.size() && line.size() + 1 + atom.size() > kWidth) {
        out += line + "\n";
        line = std::string(head.size(), ' ');
      }
      line += " " + atom;
    }
    out += line + "\n";
  }
  return out;
}

std::string command_help(const Command& c) {
  std::string out = "ep1d " + std::string(c.name) + " — " + std::string(c.summary) + "\n\nusage:\n";
  const std::string lines = usage_lines(c);
  for (std::size_t pos = 0; pos < lines.size();) {
    const std::size_t end = lines.find('\n', pos);
    out += "  " + lines.substr(pos, end - pos) + "\n";
    pos = end + 1;
  }
  if (!c.options.empty()) {
    std::size_t width = 0;
    for (const auto& o : c.options) width = std::max(width, option_text(o).size());
    out += "\noptions:\n";
    for (const auto& o : c.options) {
      std::string left = option_text(o);
      left.resize(width, ' ');
      out += "  " + left + "  " + forms_prefix(c, o) + std::string(o.help) + "\n";
    }
  }
  if (!c.notes.empty()) out.append("\n").append(c.notes).append("\n");
  return out;
}

std::string overview() {
  std::size_t width = 0;
  for (const Command* c : commands()) width = std::max(width, c->name.size());
  std::string out =
      "ep1d — verification harness for 1D elastic-plastic Riemann solvers\n\nusage: ep1d COMMAND [OPTIONS]\n\n";
  for (const Command* c : commands()) {
    std::string name(c->name);
    name.resize(width, ' ');
    out += "  " + name + "  " + std::string(c->summary) + "\n";
  }
  out += "\nep1d help COMMAND (or ep1d COMMAND --help) shows a command's usage and options; ep1d help --all\n"
         "shows every command's.\n"
         "exit codes: 0 ok, 1 a check failed, 2 bad input, 3 the run blew up\n";
  return out;
}

std::string usage_markdown() {
  std::size_t width = 0;
  for (const Command* c : commands()) width = std::max(width, c->name.size());
  std::string out = "```\n";
  for (const Command* c : commands()) out += usage_lines(*c, width);
  return out + "```\n";
}

}  // namespace ep1d::cli
