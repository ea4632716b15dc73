#include "cli.hpp"

#include <algorithm>

#include "ep1d/core/error.hpp"
#include "ep1d/core/suggest.hpp"

namespace ep1d::cli {
namespace {

/// "\"check\", \"approve\" or \"list\"".
std::string subcommand_list(const Command& c) { return name_list(c.forms, &UsageForm::name); }

}  // namespace

std::string option_text(const OptionSpec& o) {
  std::string out = "--";
  out += o.name;
  if (o.takes_value()) {
    out += ' ';
    out += o.value;
  }
  return out;
}

bool in_form(const OptionSpec& option, std::string_view form) {
  if (option.forms.empty() || form.empty()) return true;
  for (std::size_t pos = 0; pos < option.forms.size();) {
    const std::size_t end = std::min(option.forms.find(' ', pos), option.forms.size());
    if (option.forms.substr(pos, end - pos) == form) return true;
    pos = end + 1;
  }
  return false;
}

Args::Args(std::span<const std::string> argv, const Command& command) {
  // The form: the sub-command named first, or (no sub-commands) every form at once, the command
  // telling them apart (riemann: --left/--right or --batch).
  std::string_view form;
  std::size_t max_operands = 0;
  if (command.has_subcommands()) {
    const std::string kind = std::string(command.name) + " subcommand";
    if (argv.empty() || argv[0].starts_with("-"))
      throw InputError("", "expected a " + kind + ": " + subcommand_list(command));
    const auto f = std::find_if(command.forms.begin(), command.forms.end(),
                                [&](const UsageForm& u) { return u.name == argv[0]; });
    if (f == command.forms.end())
      throw InputError("", "unknown " + kind + " \"" + argv[0] + "\"; expected " + subcommand_list(command) +
                               did_you_mean(argv[0], command.forms, &UsageForm::name));
    subcommand_ = form = f->name;
    max_operands = f->max_operands;
    argv = argv.subspan(1);
  } else {
    for (const auto& f : command.forms) max_operands = std::max(max_operands, f.max_operands);
  }
  std::string where = "\"";  // "golden check", for messages
  where += command.name;
  if (!form.empty()) where.append(" ").append(form);
  where += '"';

  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0 || a.size() == 2) {
      if (positional_.size() >= max_operands) throw InputError("", "unexpected argument \"" + a + "\"");
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    bool has_inline_value = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
      has_inline_value = true;
    }
    const auto spec = std::find_if(command.options.begin(), command.options.end(),
                                   [&](const OptionSpec& s) { return s.name == name; });
    if (spec == command.options.end() || !in_form(*spec, form)) {
      if (spec != command.options.end()) {
        std::string owners;
        for (const auto& f : command.forms)
          if (in_form(*spec, f.name))
            owners.append(owners.empty() ? "\"" : " and \"").append(command.name).append(" ").append(f.name).append("\"");
        throw InputError("--" + name, "not an option of " + where + " (only of " + owners + ")");
      }
      std::vector<std::string_view> known;  // the options of this form
      std::string list;
      for (const auto& s : command.options) {
        if (!in_form(s, form)) continue;
        known.push_back(s.name);
        list.append(list.empty() ? "--" : ", --").append(s.name);
      }
      throw InputError("--" + name, "unknown option" + (list.empty() ? std::string() : "; expected one of " + list) +
                                        did_you_mean(name, known, std::identity{}, "--"));
    }
    if (spec->takes_value() && !has_inline_value) {
      if (i + 1 >= argv.size()) throw InputError("--" + name, "missing value (" + option_text(*spec) + ")");
      value = argv[++i];
    } else if (!spec->takes_value() && has_inline_value) {
      throw InputError("--" + name, "takes no value");
    }
    if (!spec->repeatable && opts_.count(name)) throw InputError("--" + name, "given more than once");
    opts_.emplace(name, value);
  }

  for (const auto& o : command.options) {
    if (!in_form(o, form)) continue;
    const bool given = flag(o.name);
    // Required in every form it belongs to; without sub-commands only decidable here for an option
    // of all forms (the command checks the others: riemann's --left without --batch).
    if (o.required && !given && (!form.empty() || o.forms.empty()))
      throw InputError("--" + std::string(o.name), "missing required option");
    if (given && !o.inside.empty() && !flag(o.inside))
      throw InputError("--" + std::string(o.name), "only with --" + std::string(o.inside));
    if (!given || o.group.empty()) continue;
    // Two options of one exclusive group: the error names the first of them in the table.
    for (const auto& other : command.options) {
      if (&other == &o) break;
      if (other.group == o.group && flag(other.name)) {
        std::string members;
        for (const auto& m : command.options)
          if (m.group == o.group && in_form(m, form)) members += (members.empty() ? "" : ", ") + option_text(m);
        throw InputError("--" + std::string(other.name), "give only one of " + members);
      }
    }
  }
}

bool Args::flag(std::string_view name) const { return opts_.find(name) != opts_.end(); }

std::optional<std::string> Args::value(std::string_view name) const {
  const auto it = opts_.find(name);
  if (it == opts_.end()) return std::nullopt;
  return it->second;
}

std::string Args::required(std::string_view name) const {
  auto v = value(name);
  if (!v) throw InputError("--" + std::string(name), "missing required option");
  return *v;
}

std::vector<std::string> Args::values(std::string_view name) const {
  std::vector<std::string> out;
  const auto [b, e] = opts_.equal_range(name);
  for (auto it = b; it != e; ++it) out.push_back(it->second);
  return out;
}

std::size_t parse_count(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v < 1) throw InputError(option, "expected a positive integer, got \"" + text + "\"");
  return static_cast<std::size_t>(v);
}

const Command* find_command(std::string_view name) {
  for (const Command* c : commands())
    if (c->name == name) return c;
  return nullptr;
}

std::string unknown_command(std::string_view name) {
  return "unknown command \"" + std::string(name) + "\"; expected " +
         name_list(commands(), [](const Command* c) { return c->name; }) +
         did_you_mean(name, commands(), [](const Command* c) { return c->name; });
}

}  // namespace ep1d::cli
