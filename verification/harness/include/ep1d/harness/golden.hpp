// ep1d/harness/golden.hpp — approved reference outputs (golden/) and their checks.
//
// A golden is the whole `ep1d run` output of one scene in one variant (a named set of option
// overrides), plus a "golden" block (id, scene file, scene digest, overrides, approval reason) and
// the provenance (git SHA, compiler) of the approving build. Ids are "SCENE/VARIANT", files
// golden/SCENE/VARIANT.json. The variant table is below; the tolerance sidecar is
// golden/tolerances.json (harness/golden_diff.hpp). `approve` is the only writer: it writes
// atomically and appends one line per golden to golden/approvals.jsonl (what, when, why).
//
// A golden's variant is a named variant of harness/variants.hpp (the one table of `--set` lists);
// which variants a scene is held to, and in which test tier, is its scene card's
// (verification/scenes/cards/SCENE.json, harness/scene_card.hpp). The shock scenes' cards hold
// mhllcep, hllce, mhllcep-first-order and hllce-first-order; Wilkins' also `reference` (its scheme
// at N = 8000, the variant's fixed resolution).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/harness/golden_diff.hpp"
#include "ep1d/harness/variants.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::harness {

struct GoldenEntry {
  std::string id;          ///< "piston/mhllcep"
  std::string scene;       ///< scene name (file stem)
  std::string scene_file;  ///< path of the scene file
  const Variant* variant;
};

/// All golden ids for the scenes in `scenes_dir` (sorted), or those of the given scenes / ids.
[[nodiscard]] std::vector<GoldenEntry> golden_entries(const std::string& scenes_dir,
                                                      std::span<const std::string> selection);

/// Runs one golden's configuration and returns the full output document (with its "golden" and
/// "provenance" blocks).
[[nodiscard]] io::Json produce_golden(const GoldenEntry& entry, const std::string& reason);

/// FNV-1a 64-bit digest (hex) of a JSON document's canonical text: detects a changed scene,
/// ignoring formatting.
[[nodiscard]] std::string json_digest(const io::Json& j);

[[nodiscard]] std::string golden_path(const std::string& golden_dir, const GoldenEntry& entry);

}  // namespace ep1d::harness
