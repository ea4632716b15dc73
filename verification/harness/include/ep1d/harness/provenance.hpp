// ep1d/harness/provenance.hpp — what produced an output: recorded in every output, golden and report.
#pragma once

#include <string>

#include "ep1d/io/json_reader.hpp"

namespace ep1d::harness {

struct Provenance {
  std::string git_sha;     ///< HEAD of the source tree at run time ("unknown" outside a checkout)
  bool git_dirty = false;  ///< uncommitted changes in the source tree
  std::string compiler;    ///< compiler id and version the library was built with
  std::string build_type;  ///< CMake build type
  std::string version;     ///< ep1d version
};

/// Computed once per process (asks git in the source tree the library was configured from).
[[nodiscard]] const Provenance& provenance();
[[nodiscard]] io::OrderedJson to_json(const Provenance& p);

/// The source tree the library was configured from (for default paths: scenes, golden, reports).
[[nodiscard]] std::string source_dir();

}  // namespace ep1d::harness
