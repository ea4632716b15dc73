// ep1d/harness/golden_diff.hpp — comparing an output with its approved golden.
//
// The comparison is structural and complete: every key of the golden must be in the output and
// vice versa (a missing or an extra field is a violation), strings and booleans must match
// exactly (so a changed option, e.g. the CFL or the solver name, fails), and numbers match within
// |a - g| <= abs + rel |g| with per-field tolerances. NaN matches only NaN, +-Inf only the same
// infinity. Every violation names the JSON path, the worst element, both values and the ratio of
// the difference to the tolerance.
//
// Tolerance sidecar (golden/tolerances.json):
//   {"default": {"abs": A, "rel": R},
//    "fields": {"cells.rho": {"abs": A, "rel": R}, ...},          // by path, array indices dropped
//    "overrides": [{"golden": "piston/hllce", "field": "cells.s_xx", "abs": A, "rel": R,
//                   "reason": "why this golden needs it"}],
//    "ignore": ["timing", ...]}                                     // paths not compared
#pragma once

#include <string>
#include <vector>

#include "ep1d/io/json_reader.hpp"

namespace ep1d::harness {

struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
};

struct ToleranceOverride {
  std::string golden;  ///< golden id ("scene/variant")
  std::string field;   ///< path with array indices dropped ("cells.s_xx")
  Tolerance tol;
  std::string reason;  ///< required: why this golden needs a different tolerance
};

struct Tolerances {
  Tolerance fallback{1e-12, 1e-10};
  std::vector<std::pair<std::string, Tolerance>> fields;
  std::vector<ToleranceOverride> overrides;
  std::vector<std::string> ignore;

  /// The tolerance for `field` (indices dropped) in golden `golden_id`: override, field, default.
  [[nodiscard]] Tolerance for_field(const std::string& golden_id, const std::string& field) const;
  [[nodiscard]] bool ignored(const std::string& field) const;
};

/// Strict parse of the sidecar (InputError naming the field; an override needs a reason).
[[nodiscard]] Tolerances parse_tolerances(const io::Json& j, const std::string& path);

struct Violation {
  std::string path;        ///< JSON path of the field ("cells.rho", "options.cfl", "conservation")
  std::string what;        ///< "value", "missing", "extra", "type", "length", "nan", "text"
  long worst_index = -1;   ///< worst array element (-1 for a scalar)
  std::size_t count = 0;   ///< how many elements are out of tolerance
  double actual = 0.0, expected = 0.0;
  double ratio = 0.0;      ///< |a - g| / (abs + rel |g|) at the worst element
  std::string detail;      ///< text for non-numeric violations
  [[nodiscard]] std::string describe() const;
};

/// All violations of `actual` against `golden` (empty: they match).
[[nodiscard]] std::vector<Violation> diff(const io::Json& actual, const io::Json& golden, const Tolerances& tol,
                                          const std::string& golden_id);

}  // namespace ep1d::harness
