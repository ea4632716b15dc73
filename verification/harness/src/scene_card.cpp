#include "ep1d/harness/scene_card.hpp"

#include <algorithm>
#include <filesystem>

#include "ep1d/core/error.hpp"
#include "ep1d/core/suggest.hpp"
#include "ep1d/harness/golden.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::harness {
namespace {

std::vector<double> positive_list(const io::Json& j, const std::string& path, std::size_t size) {
  if (!j.is_array()) throw InputError(path, "expected an array of numbers");
  if (j.size() != size)
    throw InputError(path, "expected " + std::to_string(size) + " values (one per resolution), got " +
                               std::to_string(j.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i)
    out.push_back(io::require_positive(io::read_number(j[i], io::index_path(path, i)), io::index_path(path, i)));
  return out;
}

std::vector<std::string> variant_list(const io::Json& j, const std::string& path) {
  if (!j.is_array()) throw InputError(path, "expected an array of golden variant names");
  std::vector<std::string> known;
  for (const auto& v : golden_variants()) known.emplace_back(v.name);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = io::index_path(path, i);
    if (!j[i].is_string()) throw InputError(p, "expected a golden variant name");
    const std::string name = j[i].get<std::string>();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "\"" : ", \"") + k + "\"";
      throw InputError(p, "unknown golden variant \"" + name + "\"; expected one of " + list + did_you_mean(name, known));
    }
    if (std::find(out.begin(), out.end(), name) != out.end()) throw InputError(p, "variant \"" + name + "\" listed twice");
    out.push_back(name);
  }
  return out;
}

PublishedTable parse_published(const io::Json& j, const std::string& path) {
  io::ObjectReader r(j, path);
  PublishedTable t;
  t.source = r.string("source");
  t.normalisation = r.string("normalisation");
  if (t.normalisation != "paper" && t.normalisation != "absolute")
    throw InputError(r.path("normalisation"), "expected \"paper\" or \"absolute\", got \"" + t.normalisation + "\"");
  const io::Json& cells = r.at("cells");
  if (!cells.is_array() || cells.size() < 2) throw InputError(r.path("cells"), "expected at least two resolutions");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string p = io::index_path(r.path("cells"), i);
    if (!cells[i].is_number_unsigned() || cells[i].get<std::size_t>() == 0)
      throw InputError(p, "expected a positive integer");
    const std::size_t n = cells[i].get<std::size_t>();
    if (!t.cells.empty() && n <= t.cells.back()) throw InputError(p, "resolutions must increase strictly");
    t.cells.push_back(n);
  }
  io::ObjectReader fields(r.at("fields"), r.path("fields"));
  for (const auto& [name, value] : fields.json().items()) {
    const Field field = parse_choice<Field>(name, fields.path(name));
    io::ObjectReader f(fields.at(name), fields.path(name));
    t.fields.push_back({field, positive_list(f.at("L1"), f.path("L1"), t.cells.size()),
                        positive_list(f.at("Linf"), f.path("Linf"), t.cells.size())});
    f.finish();
  }
  fields.finish();
  r.finish();
  return t;
}

}  // namespace

const PublishedField& PublishedTable::at(Field field) const {
  for (const auto& f : fields)
    if (f.field == field) return f;
  throw InputError("published.fields", "no published figures for \"" + std::string(name_of(field)) + "\"");
}

std::optional<std::size_t> PublishedTable::find_level(std::size_t n) const noexcept {
  const auto it = std::find(cells.begin(), cells.end(), n);
  if (it == cells.end()) return std::nullopt;
  return static_cast<std::size_t>(it - cells.begin());
}

std::size_t PublishedTable::level(std::size_t n) const {
  if (const auto i = find_level(n)) return *i;
  throw InputError("published.cells", "no published figures at N = " + std::to_string(n));
}

std::string scene_card_path(const std::string& scenes_dir, const std::string& scene) {
  return (std::filesystem::path(scenes_dir) / "cards" / (scene + ".json")).string();
}

SceneCard load_scene_card(const std::string& scenes_dir, const std::string& scene) {
  const std::string file = scene_card_path(scenes_dir, scene);
  SceneCard card;
  card.scene = scene;
  if (!std::filesystem::exists(file)) {
    card.golden_fast = {"mhllcep", "hllce"};
    return card;
  }
  const io::Json doc = io::read_json_file(file);
  try {
    io::ObjectReader r(doc, "");
    if (const std::string s = r.string("scene"); s != scene)
      throw InputError(r.path("scene"), "the card of " + scene + ".json names \"" + s + "\"");
    io::ObjectReader golden(r.at("golden"), r.path("golden"));
    card.golden_fast = variant_list(golden.at("fast"), golden.path("fast"));
    if (const io::Json* slow = golden.find("slow")) card.golden_slow = variant_list(*slow, golden.path("slow"));
    for (const auto& v : card.golden_slow)
      if (std::find(card.golden_fast.begin(), card.golden_fast.end(), v) != card.golden_fast.end())
        throw InputError(golden.path("slow"), "variant \"" + v + "\" is in both tiers");
    golden.finish();
    if (const io::Json* p = r.find("published")) card.published = parse_published(*p, r.path("published"));
    r.finish();
  } catch (const InputError& e) {
    throw e.in_file(file);
  }
  return card;
}

}  // namespace ep1d::harness
