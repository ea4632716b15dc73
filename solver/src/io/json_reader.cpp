#include "ep1d/io/json_reader.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "ep1d/core/suggest.hpp"

namespace ep1d::io {
namespace {

std::string type_of(const Json& j) {
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string \"" + j.get<std::string>() + "\"";
  if (j.is_array()) return "an array";
  if (j.is_object()) return "an object";
  if (j.is_null()) return "null";
  return "a " + std::string(j.type_name());
}

}  // namespace

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

double read_number(const Json& j, const std::string& path) {
  if (!j.is_number()) throw InputError(path, "expected a number, got " + type_of(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(path, "expected a finite number, got " + format_number(v));
  return v;
}

ObjectReader::ObjectReader(const Json& j, std::string path) : j_(j), path_(std::move(path)) {
  if (!j_.is_object())
    throw InputError(path_.empty() ? "(top level)" : path_, "expected an object, got " + type_of(j_));
}

bool ObjectReader::has(std::string_view key) const {
  known_.emplace(key);
  return j_.contains(key);
}

const Json& ObjectReader::at(std::string_view key) {
  known_.emplace(key);
  const auto it = j_.find(key);
  if (it == j_.end()) throw InputError(path(key), "missing required field");
  used_.emplace(key);
  return *it;
}

const Json* ObjectReader::find(std::string_view key) {
  known_.emplace(key);
  const auto it = j_.find(key);
  if (it == j_.end()) return nullptr;
  used_.emplace(key);
  return &*it;
}

double ObjectReader::number(std::string_view key) { return read_number(at(key), path(key)); }

std::optional<double> ObjectReader::optional_number(std::string_view key) {
  const Json* v = find(key);
  if (!v) return std::nullopt;
  return read_number(*v, path(key));
}

std::string ObjectReader::string(std::string_view key) {
  const Json& v = at(key);
  if (!v.is_string()) throw InputError(path(key), "expected a string, got " + type_of(v));
  return v.get<std::string>();
}

std::optional<std::string> ObjectReader::optional_string(std::string_view key) {
  const Json* v = find(key);
  if (!v) return std::nullopt;
  if (!v->is_string()) throw InputError(path(key), "expected a string, got " + type_of(*v));
  return v->get<std::string>();
}

void ObjectReader::finish() const {
  for (const auto& [key, value] : j_.items()) {
    if (used_.contains(key)) continue;
    std::string allowed;
    for (const auto& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
    throw InputError(path(key), "unknown key" + (allowed.empty() ? std::string() : " (known here: " + allowed + ")") +
                                    did_you_mean(key, known_));
  }
}

double require_positive(double v, const std::string& path) {
  if (!(v > 0.0)) throw InputError(path, "expected a number > 0, got " + format_number(v));
  return v;
}

double require_non_negative(double v, const std::string& path) {
  if (!(v >= 0.0)) throw InputError(path, "expected a number >= 0, got " + format_number(v));
  return v;
}

double require_greater(double v, double bound, const std::string& path) {
  if (!(v > bound)) throw InputError(path, "expected a number > " + format_number(bound) + ", got " + format_number(v));
  return v;
}

Json parse_json_text(std::string_view text, const std::string& what) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range for numbers beyond double (1e400): both are bad input.
    throw InputError(what, std::string("malformed JSON: ") + e.what());
  }
}

Json read_json_file(const std::string& filename) {
  std::ifstream in(filename, std::ios::binary);
  if (!in) throw InputError("", filename + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  try {
    return Json::parse(ss.str());
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range for numbers beyond double (1e400): both are bad input.
    throw InputError("", filename + ": malformed JSON: " + e.what());
  }
}

void write_file_atomic(const std::string& filename, std::string_view text) {
  namespace fs = std::filesystem;
  const fs::path target(filename);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const fs::path tmp = dir / (target.filename().string() + ".tmp." + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("", filename + ": cannot write (folder missing or not writable)");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError("", filename + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError("", filename + ": cannot rename the temporary file into place");
  }
}

}  // namespace ep1d::io
