#include "ep1d/harness/scene_card.hpp"

#include <algorithm>
#include <filesystem>

#include "ep1d/core/error.hpp"
#include "ep1d/core/suggest.hpp"
#include "ep1d/harness/variants.hpp"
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
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = io::index_path(path, i);
    if (!j[i].is_string()) throw InputError(p, "expected a golden variant name");
    const std::string name = j[i].get<std::string>();
    (void)find_variant(name, p, "golden variant");
    if (std::find(out.begin(), out.end(), name) != out.end()) throw InputError(p, "variant \"" + name + "\" listed twice");
    out.push_back(name);
  }
  return out;
}

std::string variant_name(io::ObjectReader& r, std::string_view key) {
  const std::string name = r.string(key);
  (void)find_variant(name, r.path(key));
  return name;
}

std::size_t positive_count(const io::Json& j, const std::string& path) {
  if (!j.is_number_unsigned() || j.get<std::size_t>() == 0) throw InputError(path, "expected a positive integer");
  return j.get<std::size_t>();
}

std::vector<std::size_t> increasing_cells(const io::Json& j, const std::string& path) {
  if (!j.is_array() || j.size() < 2) throw InputError(path, "expected at least two resolutions");
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = io::index_path(path, i);
    const std::size_t n = positive_count(j[i], p);
    if (!out.empty() && n <= out.back()) throw InputError(p, "resolutions must increase strictly");
    out.push_back(n);
  }
  return out;
}

CardReference parse_reference(const io::Json& j, const std::string& path) {
  io::ObjectReader r(j, path);
  CardReference ref;
  ref.kind = parse_choice<ReferenceKind>(r.string("kind"), r.path("kind"));
  if (ref.kind == ReferenceKind::fine_mesh) ref.cells = positive_count(r.at("cells"), r.path("cells"));
  if (ref.kind == ReferenceKind::file) ref.golden = r.string("golden");
  r.finish();
  return ref;
}

/// A field name that must be one of kMeasuredFields (scene_card.hpp).
Field measured_field(const std::string& key, const std::string& path) {
  const Field f = parse_choice<Field>(key, path);
  if (std::find(std::begin(kMeasuredFields), std::end(kMeasuredFields), f) == std::end(kMeasuredFields))
    throw InputError(path, "not a measured field; expected " + name_list(kMeasuredFields, [](Field x) { return name_of(x); }));
  return f;
}

/// A number (every measured field) or an object {field: number}.
std::vector<FieldValue> field_values(const io::Json& j, const std::string& path, bool positive) {
  const auto value = [&](const io::Json& v, const std::string& p) {
    const double x = io::read_number(v, p);
    return positive ? io::require_positive(x, p) : x;
  };
  std::vector<FieldValue> out;
  if (j.is_number()) {
    const double x = value(j, path);
    for (Field f : kMeasuredFields) out.push_back({f, x});
    return out;
  }
  if (!j.is_object() || j.empty()) throw InputError(path, "expected a number (every field) or an object {field: number}");
  io::ObjectReader r(j, path);
  for (Field f : kMeasuredFields) {
    const std::string key(name_of(f));
    if (const io::Json* v = r.find(key)) out.push_back({f, value(*v, r.path(key))});
  }
  for (const auto& [key, v] : j.items()) (void)measured_field(key, r.path(key));
  r.finish();
  return out;
}

const Ladder& find_ladder(const std::vector<Ladder>& ladders, const std::string& name, const std::string& path) {
  for (const auto& l : ladders)
    if (l.name == name) return l;
  throw InputError(path, "no ladder \"" + name + "\" on this card; its ladders are " +
                             (ladders.empty() ? std::string("none") : name_list(ladders, &Ladder::name)) +
                             did_you_mean(name, ladders, &Ladder::name));
}

std::vector<Ladder> parse_ladders(const io::Json& j, const std::string& path, const std::optional<CardReference>& fallback) {
  io::ObjectReader r(j, path);
  std::vector<Ladder> out;
  for (const auto& [name, value] : j.items()) {
    const std::string p = r.path(name);
    Ladder l;
    l.name = name;
    if (value.is_array()) {
      (void)r.at(name);
      l.cells = increasing_cells(value, p);
      if (!fallback) throw InputError(p, "a ladder without its own reference needs the card's \"reference\"");
      l.reference = *fallback;
    } else {
      io::ObjectReader lr(r.at(name), p);
      l.cells = increasing_cells(lr.at("cells"), lr.path("cells"));
      const io::Json* ref = lr.find("reference");
      if (ref) l.reference = parse_reference(*ref, lr.path("reference"));
      lr.finish();
      if (!ref && !fallback) throw InputError(p, "a ladder without its own reference needs the card's \"reference\"");
      if (!ref) l.reference = *fallback;
    }
    if (l.reference.kind == ReferenceKind::fine_mesh && l.reference.cells <= l.cells.back())
      throw InputError(p, "the fine-mesh reference (N = " + std::to_string(l.reference.cells) +
                              ") must be finer than the ladder's finest level (N = " + std::to_string(l.cells.back()) + ")");
    out.push_back(std::move(l));
  }
  r.finish();
  return out;
}

Acceptance parse_acceptance(const io::Json& j, const std::string& path, const std::vector<Ladder>& ladders) {
  io::ObjectReader r(j, path);
  Acceptance a;
  a.ladder = r.string("ladder");
  (void)find_ladder(ladders, a.ladder, r.path("ladder"));
  io::ObjectReader m(r.at("min_order"), r.path("min_order"));
  for (const auto& [key, v] : m.json().items()) {
    const Reconstruction rec = parse_choice<Reconstruction>(key, m.path(key));
    a.min_order.emplace_back(rec, io::require_positive(io::read_number(m.at(key), m.path(key)), m.path(key)));
  }
  m.finish();
  a.why = r.string("why");
  r.finish();
  return a;
}

std::vector<OrderBand> parse_bands(const io::Json& j, const std::string& path, const std::vector<Ladder>& ladders) {
  if (!j.is_array()) throw InputError(path, "expected an array of order bands");
  std::vector<OrderBand> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    io::ObjectReader r(j[i], io::index_path(path, i));
    OrderBand b;
    b.variant = variant_name(r, "variant");
    b.ladder = r.string("ladder");
    const Ladder& l = find_ladder(ladders, b.ladder, r.path("ladder"));
    if (l.reference.kind != ReferenceKind::exact)
      throw InputError(r.path("ladder"), "an order band is measured against the exact solution; ladder \"" + l.name +
                                             "\" has a " + std::string(name_of(l.reference.kind)) + " reference");
    b.min_order = field_values(r.at("min_order"), r.path("min_order"), true);
    b.why = r.string("why");
    r.finish();
    for (const auto& o : out)
      if (o.variant == b.variant && o.ladder == b.ladder)
        throw InputError(r.path("variant"), "a second band for \"" + b.variant + "\" on ladder \"" + b.ladder + "\"");
    out.push_back(std::move(b));
  }
  return out;
}

std::vector<ErrorBound> parse_bounds(const io::Json& j, const std::string& path) {
  if (!j.is_array()) throw InputError(path, "expected an array of error bounds");
  std::vector<ErrorBound> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    io::ObjectReader r(j[i], io::index_path(path, i));
    ErrorBound b;
    b.name = r.string("name");
    if (b.name.empty() || b.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos)
      throw InputError(r.path("name"), "expected a kebab-case name (a-z, 0-9, -), got \"" + b.name + "\"");
    for (const auto& o : out)
      if (o.name == b.name) throw InputError(r.path("name"), "bound \"" + b.name + "\" named twice");
    b.variant = variant_name(r, "variant");
    b.cells = positive_count(r.at("cells"), r.path("cells"));
    const bool most = r.has("max_l1"), least = r.has("min_l1");
    if (most == least) throw InputError(r.path(), "expected exactly one of \"max_l1\" and \"min_l1\"");
    b.at_most = most;
    const char* key = most ? "max_l1" : "min_l1";
    b.l1 = field_values(r.at(key), r.path(key), true);
    if (const io::Json* t = r.find("times")) b.times = io::require_positive(io::read_number(*t, r.path("times")), r.path("times"));
    if (r.has("of")) b.of = variant_name(r, "of");
    b.why = r.string("why");
    r.finish();
    out.push_back(std::move(b));
  }
  return out;
}

ReportEntry parse_report(const io::Json& j, const std::string& path, const std::vector<Ladder>& ladders) {
  io::ObjectReader r(j, path);
  ReportEntry e;
  const io::Json& rank = r.at("rank");
  if (!rank.is_number_integer()) throw InputError(r.path("rank"), "expected an integer");
  e.rank = rank.get<int>();
  e.ladder = r.string("ladder");
  (void)find_ladder(ladders, e.ladder, r.path("ladder"));
  const io::Json& sections = r.at("sections");
  if (!sections.is_array() || sections.empty()) throw InputError(r.path("sections"), "expected an array of section names");
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const std::string p = io::index_path(r.path("sections"), i);
    if (!sections[i].is_string()) throw InputError(p, "expected a section name");
    const std::string name = sections[i].get<std::string>();
    if (std::find(std::begin(kReportSections), std::end(kReportSections), name) == std::end(kReportSections))
      throw InputError(p, "unknown report section \"" + name + "\"; expected " + name_list(kReportSections) +
                              did_you_mean(name, kReportSections));
    if (std::find(e.sections.begin(), e.sections.end(), name) != e.sections.end())
      throw InputError(p, "section \"" + name + "\" listed twice");
    e.sections.push_back(name);
  }
  r.finish();
  return e;
}

PublishedTable parse_published(const io::Json& j, const std::string& path) {
  io::ObjectReader r(j, path);
  PublishedTable t;
  t.source = r.string("source");
  t.normalisation = r.string("normalisation");
  if (t.normalisation != "paper" && t.normalisation != "absolute")
    throw InputError(r.path("normalisation"), "expected \"paper\" or \"absolute\", got \"" + t.normalisation + "\"");
  t.cells = increasing_cells(r.at("cells"), r.path("cells"));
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

AuthorsTable parse_authors(const io::Json& j, const std::string& path) {
  io::ObjectReader r(j, path);
  AuthorsTable t;
  t.source = r.string("source");
  if (t.source.empty()) throw InputError(r.path("source"), "say what was run and how the figures were taken");
  t.cells = increasing_cells(r.at("cells"), r.path("cells"));
  const io::Json& l1 = r.at("l1");
  if (!l1.is_object() || l1.empty()) throw InputError(r.path("l1"), "expected an object {field: [L1 per N]}");
  io::ObjectReader fields(l1, r.path("l1"));
  for (const auto& [key, v] : l1.items()) (void)measured_field(key, fields.path(key));
  for (Field f : kMeasuredFields) {
    const std::string key(name_of(f));
    if (const io::Json* v = fields.find(key)) t.l1.push_back({f, positive_list(*v, fields.path(key), t.cells.size())});
  }
  fields.finish();
  const io::Json& bounds = r.at("bounds");
  if (!bounds.is_array() || bounds.empty()) throw InputError(r.path("bounds"), "expected an array of bounds");
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    io::ObjectReader b(bounds[i], io::index_path(r.path("bounds"), i));
    AuthorsBound x;
    x.variant = variant_name(b, "variant");
    for (const auto& o : t.bounds)
      if (o.variant == x.variant) throw InputError(b.path("variant"), "variant \"" + x.variant + "\" bounded twice");
    if (const io::Json* k = b.find("times")) x.times = io::require_positive(io::read_number(*k, b.path("times")), b.path("times"));
    x.why = b.string("why");
    b.finish();
    t.bounds.push_back(std::move(x));
  }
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

std::optional<double> Acceptance::for_reconstruction(Reconstruction r) const noexcept {
  for (const auto& [rec, order] : min_order)
    if (rec == r) return order;
  return std::nullopt;
}

bool ReportEntry::covers(std::string_view section) const {
  return std::find(sections.begin(), sections.end(), section) != sections.end();
}

const Ladder& SceneCard::ladder(std::string_view name) const {
  return find_ladder(ladders, std::string(name), "ladders");
}

std::string band_id(const SceneCard& card, const OrderBand& band) {
  std::string n = card.scene + "_" + band.variant + "_" + band.ladder;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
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
    if (const io::Json* ref = r.find("reference")) card.reference = parse_reference(*ref, r.path("reference"));
    if (const io::Json* l = r.find("ladders")) card.ladders = parse_ladders(*l, r.path("ladders"), card.reference);
    const auto held = [&](const std::string& v) {
      return std::find(card.golden_fast.begin(), card.golden_fast.end(), v) != card.golden_fast.end() ||
             std::find(card.golden_slow.begin(), card.golden_slow.end(), v) != card.golden_slow.end();
    };
    if (card.reference && card.reference->kind == ReferenceKind::file && !held(card.reference->golden))
      throw InputError(r.path("reference") + ".golden", "\"" + card.reference->golden + "\" is not one of the card's golden variants");
    for (const auto& l : card.ladders)
      if (l.reference.kind == ReferenceKind::file && !held(l.reference.golden))
        throw InputError(r.path("ladders") + "." + l.name + ".reference.golden",
                         "\"" + l.reference.golden + "\" is not one of the card's golden variants");
    if (const io::Json* o = r.find("orders")) {
      io::ObjectReader orders(*o, r.path("orders"));
      if (const io::Json* a = orders.find("acceptance"))
        card.acceptance = parse_acceptance(*a, orders.path("acceptance"), card.ladders);
      if (const io::Json* b = orders.find("bands")) card.bands = parse_bands(*b, orders.path("bands"), card.ladders);
      orders.finish();
    }
    if (const io::Json* b = r.find("exact_bounds")) card.exact_bounds = parse_bounds(*b, r.path("exact_bounds"));
    if (const io::Json* rep = r.find("report")) card.report = parse_report(*rep, r.path("report"), card.ladders);
    if (const io::Json* p = r.find("published")) card.published = parse_published(*p, r.path("published"));
    if (const io::Json* a = r.find("authors")) card.authors = parse_authors(*a, r.path("authors"));
    r.finish();
  } catch (const InputError& e) {
    throw e.in_file(file);
  }
  return card;
}

std::vector<SceneCard> load_scene_cards(const std::string& scenes_dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(scenes_dir)) throw InputError("--scenes-dir", scenes_dir + ": not a folder");
  std::vector<std::string> scenes;
  for (const auto& e : fs::directory_iterator(scenes_dir))
    if (e.is_regular_file() && e.path().extension() == ".json") scenes.push_back(e.path().stem().string());
  std::sort(scenes.begin(), scenes.end());
  std::vector<SceneCard> out;
  for (const auto& s : scenes) out.push_back(load_scene_card(scenes_dir, s));
  return out;
}

StudySpec card_study(const std::string& scenes_dir, const std::string& golden_dir, const SceneCard& card,
                     const Ladder& ladder, std::string_view variant) {
  StudySpec spec;
  spec.scene_file = (std::filesystem::path(scenes_dir) / (card.scene + ".json")).string();
  spec.sets = variant_sets(variant, "variant");
  spec.cells = ladder.cells;
  spec.reference = ladder.reference.kind;
  spec.reference_cells = ladder.reference.cells;
  if (ladder.reference.kind == ReferenceKind::file)
    spec.reference_file = (std::filesystem::path(golden_dir) / card.scene / (ladder.reference.golden + ".json")).string();
  return spec;
}

}  // namespace ep1d::harness
