#include "ep1d/harness/golden.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/provenance.hpp"
#include "ep1d/harness/scene_card.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"

namespace ep1d::harness {
namespace {

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::ostringstream os;
  os << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return os.str();
}

}  // namespace

std::string json_digest(const io::Json& j) {
  const std::string text = j.dump();
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

std::string golden_path(const std::string& golden_dir, const GoldenEntry& e) {
  return (std::filesystem::path(golden_dir) / e.scene / (std::string(e.variant->name) + ".json")).string();
}

std::vector<GoldenEntry> golden_entries(const std::string& scenes_dir, std::span<const std::string> selection) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(scenes_dir)) throw InputError("--scenes-dir", scenes_dir + ": not a folder");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(scenes_dir))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<GoldenEntry> all;
  for (const auto& f : files) {
    const std::string scene = f.stem().string();
    const SceneCard card = load_scene_card(scenes_dir, scene);
    const auto held = [&](std::string_view v) {
      return std::find(card.golden_fast.begin(), card.golden_fast.end(), v) != card.golden_fast.end() ||
             std::find(card.golden_slow.begin(), card.golden_slow.end(), v) != card.golden_slow.end();
    };
    for (const auto& v : variants())
      if (held(v.name)) all.push_back({scene + "/" + std::string(v.name), scene, f.string(), &v});
  }
  if (selection.empty()) return all;
  std::vector<GoldenEntry> out;
  for (const auto& sel : selection) {
    bool found = false;
    for (const auto& e : all) {
      if (e.id == sel || e.scene == sel) {
        out.push_back(e);
        found = true;
      }
    }
    if (!found) throw InputError(sel, "no golden id or scene of that name in " + scenes_dir);
  }
  return out;
}

io::Json produce_golden(const GoldenEntry& entry, const std::string& reason) {
  io::Json doc = io::read_json_file(entry.scene_file);
  const std::string digest = json_digest(doc);
  const std::vector<std::string> variant_sets(entry.variant->sets.begin(), entry.variant->sets.end());
  const scheme::Scene scene = io::load_scene(doc, variant_sets, entry.variant->cells, entry.scene_file);
  const scheme::RunResult result = scheme::run(scene);
  io::Json out = io::Json::parse(io::run_to_json(result).dump());
  io::Json sets = io::Json::array();
  for (const auto& s : entry.variant->sets) sets.push_back(std::string(s));
  out["golden"] = {{"id", entry.id},
                   {"scene_file", std::filesystem::path(entry.scene_file).filename().string()},
                   {"scene_digest", digest},
                   {"variant", std::string(entry.variant->summary)},
                   {"set", sets},
                   {"cells", result.mesh.cells()},
                   {"approved_at", utc_now()},
                   {"reason", reason}};
  out["provenance"] = io::Json::parse(to_json(provenance()).dump());
  return out;
}

}  // namespace ep1d::harness
