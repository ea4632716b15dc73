// ep1d/io/json_reader.hpp — strict reading of JSON input.
//
// Every accessor knows the JSON path of what it reads, so every error names the field
// ("layers[1].initial.rho: expected a number > 0, got -3"). `finish()` rejects keys that were not
// read (unknown keys are errors, listing the keys asked for here, present or not, and offering the
// nearest of them). The CLI prefixes the file name.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "ep1d/core/error.hpp"

namespace ep1d::io {

using Json = nlohmann::json;  // keeps key order as written? no: sorted; outputs use ordered_json
using OrderedJson = nlohmann::ordered_json;

/// "a.b" / "a[3]" path arithmetic.
[[nodiscard]] std::string child_path(const std::string& parent, std::string_view key);
[[nodiscard]] std::string index_path(const std::string& parent, std::size_t i);

/// A number at `path`: must be a JSON number (not a bool, not a string) and finite.
[[nodiscard]] double read_number(const Json& j, const std::string& path);

class ObjectReader {
 public:
  /// Throws InputError(path) when `j` is not an object.
  ObjectReader(const Json& j, std::string path);

  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] const Json& at(std::string_view key);                 ///< required (missing -> error)
  [[nodiscard]] const Json* find(std::string_view key);               ///< optional (nullptr if absent)
  [[nodiscard]] double number(std::string_view key);                  ///< required finite number
  [[nodiscard]] std::optional<double> optional_number(std::string_view key);
  [[nodiscard]] std::string string(std::string_view key);             ///< required string
  [[nodiscard]] std::optional<std::string> optional_string(std::string_view key);
  [[nodiscard]] std::string path(std::string_view key) const { return child_path(path_, key); }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const Json& json() const noexcept { return j_; }

  /// Throws InputError for the first key that was never read.
  void finish() const;

 private:
  const Json& j_;
  std::string path_;
  std::set<std::string, std::less<>> used_;           ///< present and read
  mutable std::set<std::string, std::less<>> known_;  ///< asked for (has, at, find, ...), present or not
};

// ---- Value checks: each throws InputError(path, "expected ..., got ...") -----------------------
double require_positive(double v, const std::string& path);
double require_non_negative(double v, const std::string& path);
double require_greater(double v, double bound, const std::string& path);

/// Parses text as JSON; a syntax error becomes InputError with the byte offset.
[[nodiscard]] Json parse_json_text(std::string_view text, const std::string& what);
/// Reads and parses a file; a missing file or a syntax error is an InputError naming the file.
[[nodiscard]] Json read_json_file(const std::string& filename);

/// Writes `text` to `filename` atomically: a temporary file in the same folder, then rename.
/// A failure leaves no partial file behind.
void write_file_atomic(const std::string& filename, std::string_view text);

}  // namespace ep1d::io
