#include "cli.hpp"

#include "ep1d/core/error.hpp"

namespace ep1d::cli {

Args::Args(std::span<const std::string> argv, std::span<const OptionSpec> specs, std::size_t max_positional) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0 || a.size() == 2) {
      if (positional_.size() >= max_positional) throw InputError("", "unexpected argument \"" + a + "\"");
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
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == name) spec = &s;
    if (!spec) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "--" : ", --") + std::string(s.name);
      throw InputError("--" + name, "unknown option" + (known.empty() ? std::string() : "; expected one of " + known));
    }
    if (spec->takes_value && !has_inline_value) {
      if (i + 1 >= argv.size()) throw InputError("--" + name, "missing value");
      value = argv[++i];
    } else if (!spec->takes_value && has_inline_value) {
      throw InputError("--" + name, "takes no value");
    }
    if (!spec->repeatable && opts_.count(name)) throw InputError("--" + name, "given more than once");
    opts_.emplace(name, value);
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

}  // namespace ep1d::cli
