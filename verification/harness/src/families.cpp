#include "ep1d/harness/families.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>

#include "ep1d/core/error.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/suggest.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::harness {
namespace {

// ---- Reading ------------------------------------------------------------------------------------

std::vector<std::string> strings(const io::Json& j, const std::string& path) {
  if (!j.is_array() || j.empty()) throw InputError(path, "expected a non-empty array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string()) throw InputError(io::index_path(path, i), "expected a string");
    out.push_back(j[i].get<std::string>());
  }
  return out;
}

std::size_t count(const io::Json& j, const std::string& path) {
  const double v = io::read_number(j, path);
  if (!(v >= 1.0) || v != std::floor(v) || v > 1e7) throw InputError(path, "expected a whole number >= 1");
  return static_cast<std::size_t>(v);
}

// ---- The random stream (platform-independent: no std:: distributions) --------------------------

class Stream {
 public:
  explicit Stream(std::uint64_t seed) : g_(seed) {}
  double uniform(double a, double b) { return a + (b - a) * static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  std::size_t index(std::size_t n) { return std::min(n - 1, static_cast<std::size_t>(uniform(0.0, static_cast<double>(n)))); }
  bool coin() { return uniform(0.0, 1.0) < 0.5; }

 private:
  std::mt19937_64 g_;
};

// ---- Material figures ---------------------------------------------------------------------------

/// The reference density of a Mie-Grueneisen metal (every family material is one).
double rho0_of(const Material& m) { return std::get<MieGruneisen>(m.eos).rho0; }

struct Figures {
  double rho0, c, Z, sigma_hel, s_yield;
};

Figures figures(const Material& m) {
  return with_medium(m, [&](const auto& med) {
    const State w{rho0_of(m), 0.0, 0.0, 0.0};
    const double c = std::sqrt(elastic_sound_speed2(med, w));
    const double y0 = m.yield_strength();
    const double mu = m.shear_modulus();
    const double sigma_hel = mu > 0.0 && std::isfinite(y0) ? w.rho * c * c * y0 / (2.0 * mu) : 0.0;
    return Figures{w.rho, c, w.rho * c, sigma_hel, std::isfinite(y0) ? 2.0 * y0 / 3.0 : 0.0};
  });
}

/// The impact speed at which the weaker side's elastic wave reaches the yield surface (acoustic).
double v_hel(const Figures& a, const Figures& b) {
  return std::min(a.sigma_hel, b.sigma_hel) * (a.Z + b.Z) / (a.Z * b.Z);
}

io::Json state_json(double rho, double u, double p, double s) {
  return io::Json{{"rho", rho}, {"u", u}, {"p", p}, {"s_xx", s}};
}

/// Stiffened-gas water (Saurel & Abgrall 1999): gamma 4.4, p_inf 6e8 Pa, at 1000 kg/m^3.
io::Json water() { return io::Json{{"eos", {{"type", "stiffened-gas"}, {"gamma", 4.4}, {"p_inf", 6e8}}}}; }
constexpr double kWaterRho = 1000.0;

/// One side of a problem: a material (built-in name or an inline object) and its state.
struct Side {
  std::string name;
  io::Json material;  ///< a name (string) or an object
  State state;
};

Material material_of(const Side& s) {
  // Parse through the scene reader so inline materials get the same validation as in a scene file.
  io::Json scene{{"name", "probe"},
                 {"materials", {{"m", s.material}}},
                 {"layers", {{{"material", "m"}, {"x", {0.0, 1.0}}, {"cells", 1}, {"initial", state_json(s.state.rho, s.state.u, s.state.p, s.state.s)}}}},
                 {"boundaries", {{"left", {{"type", "transmissive"}}}, {"right", {{"type", "transmissive"}}}}},
                 {"t_end", 1.0}};
  return io::parse_scene(scene).materials.front();
}

/// Builds the scene document of a Riemann problem (two sides) or a free-surface half problem (one
/// side, free on the left), sized so that no wave reaches an end before t_end.
std::optional<io::Json> build_scene(const std::string& name, const std::string& description, const Side& left,
                                    const std::optional<Side>& right, double t_end, std::size_t cells) {
  const Material ml = material_of(left);
  exact::ExactSolution sol;
  try {
    if (right) sol = exact::solve_exact(left.state, right->state, ml, material_of(*right));
    else sol = exact::solve_free_surface(left.state, ml, exact::Side::right, 0.0);
  } catch (const PhysicsError&) {
    return std::nullopt;  // no exact solution (cavitation, EOS limit): not a family member
  }
  double lo = 0.0, hi = 0.0;
  for (const auto& w : sol.waves()) {
    lo = std::min({lo, w.head, w.tail});
    hi = std::max({hi, w.head, w.tail});
  }
  // Each side: 1.25 times the distance its fastest wave travels relative to that side's (moving) end.
  constexpr double kRoom = 1.25;
  const double len_l = right ? kRoom * (left.state.u - lo) * t_end : 0.0;
  const double len_r = kRoom * (hi - (right ? right->state.u : left.state.u)) * t_end;
  if (!(len_r > 0.0) || (right && !(len_l > 0.0))) return std::nullopt;
  io::Json layers = io::Json::array();
  io::Json materials = io::Json::object();
  const double total = len_l + len_r;
  if (right) {
    const std::size_t nl = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(static_cast<double>(cells) * len_l / total)));
    materials["left"] = left.material;
    materials["right"] = right->material;
    layers.push_back({{"material", "left"}, {"x", {0.0, len_l}}, {"cells", nl},
                      {"initial", state_json(left.state.rho, left.state.u, left.state.p, left.state.s)}});
    layers.push_back({{"material", "right"}, {"x", {len_l, total}}, {"cells", std::max<std::size_t>(2, cells - nl)},
                      {"initial", state_json(right->state.rho, right->state.u, right->state.p, right->state.s)}});
  } else {
    materials["bar"] = left.material;
    layers.push_back({{"material", "bar"}, {"x", {0.0, total}}, {"cells", cells},
                      {"initial", state_json(left.state.rho, left.state.u, left.state.p, left.state.s)}});
  }
  return io::Json{{"name", name},
                  {"description", description},
                  {"materials", materials},
                  {"layers", layers},
                  {"boundaries", {{"left", {{"type", right ? "transmissive" : "free"}}}, {"right", {{"type", "transmissive"}}}}},
                  {"t_end", t_end}};
}

/// Cells of the narrowest constant state of the exact solution at `cells` (no margin), or 0 when
/// the scene is not Riemann-type.
std::size_t narrowest_plateau(const io::Json& doc, std::size_t cells) {
  scheme::Scene s = io::parse_scene(doc);
  scheme::scale_cells(s, cells);
  ExactReference ref;
  try {
    ref = exact_reference(s);
  } catch (const InputError&) {
    return 0;
  }
  const ExactOnMesh ex = exact_on_mesh(ref, s, s.t_end);
  std::size_t narrowest = cells;
  for (const PlateauRegion& r : plateau_regions(ref)) {
    const double a = std::isfinite(r.xi_lo) ? ref.x_event + r.xi_lo * s.t_end : -1e300;
    const double b = std::isfinite(r.xi_hi) ? ref.x_event + r.xi_hi * s.t_end : 1e300;
    std::size_t n = 0;
    for (double x : ex.cells.x) n += x > a && x < b;
    narrowest = std::min(narrowest, n);
  }
  return narrowest;
}

bool has_overdriven(const exact::ExactSolution& sol) {
  for (const auto& w : sol.waves())
    if (w.kind == exact::WaveKind::overdriven_shock) return true;
  return false;
}

/// The lowest impact speed at which a plastic shock overtakes its precursor (bisection on the exact
/// solver's wave pattern), or nullopt below 20 km/s.
std::optional<double> overdriven_speed(const Material& a, const Material& b) {
  const auto od = [&](double v) {
    try {
      return has_overdriven(exact::solve_exact({rho0_of(a), v, 0.0, 0.0}, {rho0_of(b), 0.0, 0.0, 0.0}, a, b));
    } catch (const PhysicsError&) {
      return false;
    }
  };
  double lo = 100.0, hi = 20000.0;
  if (!od(hi)) return std::nullopt;
  for (int k = 0; k < 40 && hi - lo > 1.0; ++k) {
    const double mid = 0.5 * (lo + hi);
    (od(mid) ? hi : lo) = mid;
  }
  return hi;
}

std::string speed_label(double v) {
  std::ostringstream os;
  os << std::lround(v) << " m/s";
  return os.str();
}

}  // namespace

// ---- The spec -----------------------------------------------------------------------------------

FamilySpec parse_family(const io::Json& j, const std::string& path) {
  io::ObjectReader r(j, path);
  FamilySpec s;
  s.name = r.string("name");
  s.description = r.string("description");
  {
    const double seed = io::read_number(r.at("seed"), r.path("seed"));
    if (!(seed >= 0.0) || seed != std::floor(seed) || seed > 0x1.0p53) throw InputError(r.path("seed"), "expected a whole number in [0, 2^53]");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  s.materials = strings(r.at("materials"), r.path("materials"));
  for (std::size_t i = 0; i < s.materials.size(); ++i) (void)builtin_material(s.materials[i], io::index_path(r.path("materials"), i));
  if (s.materials.size() < 2) throw InputError(r.path("materials"), "a family needs at least two materials");
  s.impact_pairs = count(r.at("impact_pairs"), r.path("impact_pairs"));
  s.impact_speeds = strings(r.at("impact_speeds"), r.path("impact_speeds"));
  for (std::size_t i = 0; i < s.impact_speeds.size(); ++i) {
    const std::string& v = s.impact_speeds[i];
    if (v != "elastic" && v != "above-hel" && v != "overdriven" && v.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(io::index_path(r.path("impact_speeds"), i),
                       "expected \"elastic\", \"above-hel\", \"overdriven\" or a speed in m/s (digits), got \"" + v + "\"" +
                           did_you_mean(v, std::array<std::string_view, 3>{"elastic", "above-hel", "overdriven"}));
  }
  s.per_class = count(r.at("per_class"), r.path("per_class"));
  const auto classes = strings(r.at("classes"), r.path("classes"));
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const FamilyClass c = parse_choice<FamilyClass>(classes[i], io::index_path(r.path("classes"), i));
    if (c == FamilyClass::impact) throw InputError(io::index_path(r.path("classes"), i), "impacts are impact_pairs x impact_speeds");
    s.classes.push_back(c);
  }
  s.min_plateau_cells = count(r.at("min_plateau_cells"), r.path("min_plateau_cells"));
  s.t_end = io::require_positive(r.number("t_end"), r.path("t_end"));
  {
    io::ObjectReader t(r.at("tiers"), r.path("tiers"));
    for (const char* name : {"full", "fast", "deep"}) {
      const bool optional = std::string_view(name) == "deep";
      if (!t.has(name)) {
        if (optional) continue;
        throw InputError(t.path(name), "missing: a family has a full and a fast tier");
      }
      io::ObjectReader x(t.at(name), t.path(name));
      FamilyTier tier;
      tier.name = name;
      const io::Json& cells = x.at("cells");
      if (!cells.is_array() || cells.size() < 2) throw InputError(x.path("cells"), "expected at least two resolutions");
      for (std::size_t i = 0; i < cells.size(); ++i) tier.cells.push_back(count(cells[i], io::index_path(x.path("cells"), i)));
      if (!std::is_sorted(tier.cells.begin(), tier.cells.end()) ||
          std::adjacent_find(tier.cells.begin(), tier.cells.end()) != tier.cells.end())
        throw InputError(x.path("cells"), "resolutions must increase strictly");
      if (const io::Json* k = x.find("sample")) tier.sample = count(*k, x.path("sample"));
      if (const io::Json* ms = x.find("members")) {
        if (!ms->is_array() || ms->empty()) throw InputError(x.path("members"), "expected a non-empty array of member names");
        for (std::size_t i = 0; i < ms->size(); ++i) {
          if (!(*ms)[i].is_string()) throw InputError(io::index_path(x.path("members"), i), "expected a member name");
          tier.members.push_back((*ms)[i].get<std::string>());
        }
        if (tier.sample > 0) throw InputError(x.path("members"), "a tier has a sample or named members, not both");
      }
      // the full tier is the whole family (the report and the finest-N plateau widths read it so)
      if (std::string_view(name) == "full") {
        if (x.has("sample")) throw InputError(x.path("sample"), "the full tier runs every member: no sample");
        if (x.has("members")) throw InputError(x.path("members"), "the full tier runs every member: no named members");
      }
      io::ObjectReader c(x.at("criteria"), x.path("criteria"));
      tier.criteria.plateau_max = io::require_positive(c.number("plateau_max"), c.path("plateau_max"));
      tier.criteria.yield_deficit_max = io::require_positive(c.number("yield_deficit_max"), c.path("yield_deficit_max"));
      tier.criteria.order_u = c.number("order_u");
      tier.criteria.order_sigma = c.number("order_sigma");
      tier.criteria.order_s_xx = c.number("order_s_xx");
      c.finish();
      x.finish();
      s.tiers.push_back(tier);
    }
    t.finish();
  }
  if (const io::Json* sf = r.find("shortfalls")) {
    if (!sf->is_array()) throw InputError(r.path("shortfalls"), "expected an array");
    for (std::size_t i = 0; i < sf->size(); ++i) {
      io::ObjectReader e((*sf)[i], io::index_path(r.path("shortfalls"), i));
      Shortfall x;
      x.tier = e.string("tier");
      if (!s.find_tier(x.tier))
        throw InputError(e.path("tier"), "expected a tier of the family, " + name_list(s.tiers, &FamilyTier::name) + ", got \"" +
                                             x.tier + "\"" + did_you_mean(x.tier, s.tiers, &FamilyTier::name));
      x.member = e.string("member");
      x.criterion = e.string("criterion");
      static const char* kCriteria[] = {"plateau", "falling", "yield", "order_u", "order_sigma", "order_s_xx"};
      if (std::none_of(std::begin(kCriteria), std::end(kCriteria), [&](const char* k) { return x.criterion == k; }))
        throw InputError(e.path("criterion"), "expected plateau, falling, yield, order_u, order_sigma or order_s_xx, got \"" + x.criterion + "\"");
      const bool per_region = !x.criterion.starts_with("order");
      if (const io::Json* reg = e.find("region")) {
        if (!per_region) throw InputError(e.path("region"), "an order shortfall is the member's, not a region's: remove \"region\"");
        if (!reg->is_number_integer() || reg->get<long long>() < 0)
          throw InputError(e.path("region"), "expected a region index (an integer >= 0), got " + reg->dump());
        x.region = reg->get<std::size_t>();
      } else if (per_region) {
        throw InputError(e.path("region"), "missing: a " + x.criterion + " shortfall names the region it excuses");
      }
      x.bound = e.number("bound");
      x.measured = e.number("measured");
      x.reason = e.string("reason");
      if (x.reason.empty()) throw InputError(e.path("reason"), "a shortfall needs its reason");
      e.finish();
      s.shortfalls.push_back(x);
    }
  }
  r.finish();
  return s;
}

const FamilyTier* FamilySpec::find_tier(std::string_view n) const noexcept {
  const auto it = std::find_if(tiers.begin(), tiers.end(), [&](const FamilyTier& t) { return t.name == n; });
  return it == tiers.end() ? nullptr : &*it;
}

const FamilyTier& FamilySpec::tier(const std::string& n) const {
  if (const FamilyTier* t = find_tier(n)) return *t;
  throw InputError("--tier", "family \"" + name + "\" has no tier \"" + n + "\"; expected " + name_list(tiers, &FamilyTier::name) +
                                 did_you_mean(n, tiers, &FamilyTier::name));
}

FamilySpec load_family(const std::string& file) {
  const io::Json doc = io::read_json_file(file);  // its errors name the file already
  try {
    return parse_family(doc, "");
  } catch (const InputError& e) {
    throw e.in_file(file);
  }
}

// ---- Generation ---------------------------------------------------------------------------------

std::vector<FamilyMember> generate_family(const FamilySpec& spec) {
  Stream rng(spec.seed);
  std::vector<FamilyMember> out;
  const std::size_t base_cells = 400;  // the scene's own resolution; studies rescale it
  const std::size_t finest = spec.tier("full").cells.back();
  const auto accept = [&](FamilyMember m, const std::optional<io::Json>& doc) {
    if (!doc) return false;
    const std::size_t narrow = narrowest_plateau(*doc, finest);
    if (narrow < spec.min_plateau_cells) return false;
    m.scene = *doc;
    m.narrowest_plateau = narrow;
    out.push_back(std::move(m));
    return true;
  };
  const auto metal = [&](const std::string& name, State w) { return Side{name, io::Json(name), w}; };
  constexpr int kAttempts = 40;

  // Step 1: impact pairs x speeds.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (int attempt = 0; pairs.size() < spec.impact_pairs && attempt < 1000; ++attempt) {
    const std::size_t a = rng.index(spec.materials.size()), b = rng.index(spec.materials.size());
    if (a == b || std::find(pairs.begin(), pairs.end(), std::pair{a, b}) != pairs.end()) continue;
    pairs.emplace_back(a, b);
  }
  for (const auto& [a, b] : pairs) {
    const std::string& na = spec.materials[a];
    const std::string& nb = spec.materials[b];
    const Material& ma = builtin_material(na);
    const Material& mb = builtin_material(nb);
    const double vh = v_hel(figures(ma), figures(mb));
    for (const std::string& label : spec.impact_speeds) {
      double v = 0.0;
      if (label == "elastic") v = 0.5 * vh;
      else if (label == "above-hel") v = 2.0 * vh;
      else if (label == "overdriven") {
        const auto vod = overdriven_speed(ma, mb);
        if (!vod) continue;
        v = 1.25 * *vod;
      } else v = std::stod(label);
      FamilyMember m;
      m.name = "impact/" + na + "-" + nb + "/" + label;
      m.klass = FamilyClass::impact;
      m.left = na;
      m.right = nb;
      m.speed = label;
      m.velocity = v;
      const std::string desc = na + " at " + speed_label(v) + " onto " + nb + " at rest (" + label + "; v_HEL = " + speed_label(vh) + ")";
      // A member too narrow at the finest N (a precursor as fast as its plastic shock) is left out.
      (void)accept(m, build_scene(m.name, desc, metal(na, {rho0_of(ma), v, 0.0, 0.0}),
                                  metal(nb, {rho0_of(mb), 0.0, 0.0, 0.0}), spec.t_end, base_cells));
    }
  }

  // Step 2: the other classes, M members each, drawn until valid.
  for (const FamilyClass c : spec.classes) {
    const std::size_t before = out.size();
    for (int attempt = 0; out.size() - before < spec.per_class && attempt < kAttempts; ++attempt) {
      const std::size_t ia = rng.index(spec.materials.size());
      const std::size_t ib = rng.index(spec.materials.size());
      const std::string& na = spec.materials[ia];
      const std::string& nb = spec.materials[ib];
      const Material& ma = builtin_material(na);
      const Material& mb = builtin_material(nb);
      const Figures fa = figures(ma), fb = figures(mb);
      const std::string index = std::to_string(out.size() - before);
      FamilyMember m;
      m.klass = c;
      m.left = na;
      m.right = nb;
      std::ostringstream desc;
      std::optional<io::Json> doc;
      switch (c) {
        case FamilyClass::prestressed_inside:
        case FamilyClass::prestressed_on_yield: {
          // Both sides at a pressure p0 in [0.2, 2] GPa with s = +-f 2Y0/3 (f = 1/2 inside, 1 on the
          // yield surface; the sign drawn per side), impact at 2 v_HEL.
          const double f = c == FamilyClass::prestressed_inside ? 0.5 : 1.0;
          const double p0 = rng.uniform(2e8, 2e9);
          const double sa = (rng.coin() ? -1.0 : 1.0) * f * fa.s_yield, sb = (rng.coin() ? -1.0 : 1.0) * f * fb.s_yield;
          const double v = 2.0 * v_hel(fa, fb);
          m.velocity = v;
          m.speed = "p0 " + std::to_string(std::lround(p0 / 1e6)) + " MPa, s " +
                    (sa < 0 ? "-" : "+") + (sb < 0 ? "/-" : "/+");
          m.name = std::string(name_of(c)) + "/" + na + "-" + nb + "/" + index;
          desc << na << " at " << speed_label(v) << " onto " << nb << " at rest, both at p = " << p0 << " Pa, s_xx = " << sa
               << " | " << sb << " Pa (" << (f < 1 ? "inside" : "on") << " the yield surface)";
          doc = build_scene(m.name, desc.str(), metal(na, {fa.rho0, v, p0, sa}), metal(nb, {fb.rho0, 0.0, p0, sb}), spec.t_end, base_cells);
          break;
        }
        case FamilyClass::separation: {
          // Compressed to p0 in [1, 3] GPa, moving apart at v: the releases take sigma* from -p0
          // towards tension (v drawn in [0.3, 1.5] x 2 p0 / Z, the acoustic speed that reaches 0).
          const double p0 = rng.uniform(1e9, 3e9);
          const double v = rng.uniform(0.3, 1.5) * p0 * (fa.Z + fb.Z) / (fa.Z * fb.Z);
          m.velocity = v;
          m.speed = std::to_string(std::lround(p0 / 1e6)) + " MPa, " + speed_label(v) + " apart";
          m.name = std::string(name_of(c)) + "/" + na + "-" + nb + "/" + index;
          desc << na << " | " << nb << " at p = " << p0 << " Pa moving apart at " << v << " m/s (each side " << 0.5 * v << ")";
          doc = build_scene(m.name, desc.str(), metal(na, {fa.rho0, -0.5 * v, p0, 0.0}), metal(nb, {fb.rho0, 0.5 * v, p0, 0.0}),
                            spec.t_end, base_cells);
          break;
        }
        case FamilyClass::free_surface: {
          // One bar at p0 in [0.5, 3] GPa, s = -2Y0/3 or -Y0/3, released at its left free surface.
          const double p0 = rng.uniform(5e8, 3e9);
          const double s0 = -(rng.coin() ? 1.0 : 0.5) * fa.s_yield;
          m.right.clear();
          m.velocity = 0.0;
          m.speed = std::to_string(std::lround(p0 / 1e6)) + " MPa, s " + (s0 == -fa.s_yield ? "on" : "inside") + " yield";
          m.name = std::string(name_of(c)) + "/" + na + "/" + index;
          desc << na << " at p = " << p0 << " Pa, s_xx = " << s0 << " Pa, released at a free surface on the left";
          doc = build_scene(m.name, desc.str(), metal(na, {fa.rho0, 0.0, p0, s0}), std::nullopt, spec.t_end, base_cells);
          break;
        }
        case FamilyClass::metal_fluid: {
          // Alternately: the metal at v in [300, 1500] m/s into water at rest, or water at p0 in
          // [0.5, 2] GPa against the metal at rest.
          m.right = "water";
          const bool strike = (out.size() - before) % 2 == 0;
          if (strike) {
            const double v = rng.uniform(300.0, 1500.0);
            m.velocity = v;
            m.speed = speed_label(v) + " into water";
            desc << na << " at " << speed_label(v) << " into stiffened-gas water at rest";
            m.name = std::string(name_of(c)) + "/" + na + "-water/" + index;
            doc = build_scene(m.name, desc.str(), metal(na, {fa.rho0, v, 0.0, 0.0}), Side{"water", water(), {kWaterRho, 0.0, 1e5, 0.0}},
                              spec.t_end, base_cells);
          } else {
            const double p0 = rng.uniform(5e8, 2e9);
            m.velocity = 0.0;
            m.speed = "water at " + std::to_string(std::lround(p0 / 1e6)) + " MPa";
            desc << "stiffened-gas water at p = " << p0 << " Pa against " << na << " at rest";
            m.left = "water";
            m.right = na;
            m.name = std::string(name_of(c)) + "/water-" + na + "/" + index;
            doc = build_scene(m.name, desc.str(), Side{"water", water(), {kWaterRho, 0.0, p0, 0.0}}, metal(na, {fa.rho0, 0.0, 0.0, 0.0}),
                              spec.t_end, base_cells);
          }
          break;
        }
        case FamilyClass::impact: break;
      }
      (void)accept(m, doc);
    }
    if (out.size() - before < spec.per_class)
      throw InputError("classes", "family \"" + spec.name + "\": no valid " + std::string(name_of(c)) + " member in " +
                                      std::to_string(kAttempts) + " draws");
  }
  return out;
}

std::vector<FamilyMember> sample_members(const std::vector<FamilyMember>& members, std::size_t k) {
  if (k >= members.size()) return members;
  std::vector<FamilyMember> out;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = k == 1 ? 0 : i * (members.size() - 1) / (k - 1);
    out.push_back(members[j]);
  }
  return out;
}

std::vector<FamilyMember> tier_members(const std::vector<FamilyMember>& members, const FamilyTier& tier) {
  if (tier.sample > 0) return sample_members(members, tier.sample);
  if (tier.members.empty()) return members;
  std::vector<FamilyMember> out;
  for (std::size_t i = 0; i < tier.members.size(); ++i) {
    const auto it = std::find_if(members.begin(), members.end(), [&](const FamilyMember& m) { return m.name == tier.members[i]; });
    if (it == members.end())
      throw InputError(io::index_path("tiers." + tier.name + ".members", i), "\"" + tier.members[i] + "\" is no member of the family");
    out.push_back(*it);
  }
  return out;
}

// ---- Checking -----------------------------------------------------------------------------------

namespace {

// The shortfall is about this miss: its tier, member (or class), criterion and region, whatever the value.
bool concerns(const Shortfall& s, std::string_view tier, std::string_view member, const CriterionMiss& miss) {
  const bool member_matches = s.member == member || (s.member.size() > 2 && s.member.ends_with("/*") &&
                                                     member.starts_with(std::string_view(s.member).substr(0, s.member.size() - 1)));
  return s.tier == tier && member_matches && s.criterion == miss.criterion && s.region == miss.region;
}

}  // namespace

bool excuses(const Shortfall& s, std::string_view tier, std::string_view member, const CriterionMiss& miss) {
  if (!concerns(s, tier, member, miss)) return false;
  if (s.criterion.starts_with("order")) return miss.value >= s.bound;
  return s.criterion == "falling" || miss.value <= s.bound;
}

std::vector<Shortfall> stale_shortfalls(const FamilySpec& spec, const FamilyTier& tier, const std::vector<MemberCheck>& checks) {
  std::vector<Shortfall> out;
  for (const Shortfall& s : spec.shortfalls) {
    if (s.tier != tier.name) continue;
    const bool used = std::any_of(checks.begin(), checks.end(), [&](const MemberCheck& c) {
      return std::any_of(c.misses.begin(), c.misses.end(), [&](const CriterionMiss& m) { return concerns(s, tier.name, c.member, m); });
    });
    if (!used) out.push_back(s);
  }
  return out;
}

constexpr double kFallingFloor = 0.1;

bool MemberCheck::passed() const noexcept {
  return study.has_value() && std::all_of(misses.begin(), misses.end(), [](const CriterionMiss& m) { return m.known; });
}

bool MemberCheck::clean_with_s_as_strain(const FamilyCriteria& criteria) const noexcept {
  return study.has_value() && std::all_of(misses.begin(), misses.end(), [&](const CriterionMiss& m) {
           if (m.criterion == "plateau" || m.criterion == "yield") return m.as_strain <= criteria.plateau_max;
           if (m.criterion == "falling") return m.as_strain <= kFallingFloor * criteria.plateau_max;
           return false;
         });
}

MemberCheck check_member(const FamilyMember& m, const FamilySpec& spec, const FamilyTier& tier,
                         const std::vector<std::string>& sets, const std::vector<std::size_t>& cells, unsigned threads) {
  MemberCheck out;
  out.member = m.name;
  StudySpec st;
  st.scene_file = m.name;
  st.scene_json = m.scene;
  st.sets = sets;
  st.cells = cells.empty() ? tier.cells : cells;
  st.threads = threads;
  try {
    out.study = run_study(st);
  } catch (const std::exception& e) {
    out.error = e.what();
    return out;
  }
  const StudyResult& r = *out.study;
  const bool own_ladder = cells.empty() || cells == tier.cells;
  const bool default_scheme = sets.empty() && own_ladder;
  const FamilyCriteria& crit = tier.criteria;
  const auto miss = [&](std::string criterion, std::string where, double value, double bound,
                        std::optional<std::size_t> region = std::nullopt, std::optional<Field> field = std::nullopt,
                        std::optional<double> as_strain = std::nullopt) {
    CriterionMiss x{std::move(criterion), std::move(where), region, value, bound, false, field, as_strain.value_or(value)};
    x.known = default_scheme && std::any_of(spec.shortfalls.begin(), spec.shortfalls.end(),
                                            [&](const Shortfall& s) { return excuses(s, tier.name, m.name, x); });
    out.misses.push_back(std::move(x));
  };
  // Plateaus at the finest level.
  for (const PlateauStudy& p : r.plateaus) {
    const PlateauError& fine = p.levels.back();
    const std::string where = "region " + std::to_string(p.region.index) + " (" + exact::side_name(p.region.side) + ", " +
                              p.region.left + " / " + p.region.right + ")";
    const std::size_t region = p.region.index;
    if (fine.cells == 0) {
      miss("plateau", where + ": not measured at the finest N", 1.0, crit.plateau_max, region);
      continue;
    }
    out.worst_plateau = std::max(out.worst_plateau, fine.worst());
    const double as_strain = fine.worst_as_strain(p.region.yield_strain);
    if (fine.worst() > crit.plateau_max)
      miss("plateau", where, fine.worst(), crit.plateau_max, region, fine.worst_field(), as_strain);
    // "Falling with N" is asked of a plateau whose error is still within a decade of the criterion.
    // Below a tenth of it the figures sit at the scheme's floor for that state and move between
    // levels both ways: u, sigma and rho at post-shock noise (1e-9 to 1e-6) or, in a moving state,
    // the node positions' round-off (solver/MODEL.md 7.4), and the yield deficit of a plastic
    // plateau, the ratchet of sigma's noise and start-up excursions in time magnified some 2 to 20
    // times by the elastic unloading (solver/MODEL.md 1.8, "A plastic plateau records the history
    // of its stress": the deep tier's deficits of 5e-7 to 6e-6 that do not fall from N = 3200 to
    // 6400, three of them traced in time there).
    else if (fine.worst() > kFallingFloor * crit.plateau_max && !p.falling())
      miss("falling", where, fine.worst(), 0.0, region, fine.worst_field(), as_strain);
    if (fine.yield_deficit) {
      out.worst_yield_deficit = std::max(out.worst_yield_deficit, *fine.yield_deficit);
      if (*fine.yield_deficit > crit.yield_deficit_max)
        miss("yield", where, *fine.yield_deficit, crit.yield_deficit_max, region, std::nullopt,
             *fine.yield_deficit * p.region.yield_strain);
    }
  }
  // Fitted L1 orders of u, sigma and s_xx (s_xx only where it carries an error above round-off).
  const auto order = [&](Field f) {
    std::vector<double> l1;
    for (const Norms& n : r.fields[static_cast<std::size_t>(f)].norms) l1.push_back(n.L1);
    return fit_power_law(l1, r.h).order;
  };
  out.order_u = order(Field::u);
  out.order_sigma = order(Field::sigma);
  out.order_s_xx = order(Field::s_xx);
  if (out.order_u < crit.order_u) miss("order_u", "u", out.order_u, crit.order_u);
  if (out.order_sigma < crit.order_sigma) miss("order_sigma", "sigma", out.order_sigma, crit.order_sigma);
  const auto& s_rel = r.fields[static_cast<std::size_t>(Field::s_xx)].relative;
  const bool s_carries = !s_rel.empty() && s_rel.back().L1 > 1e-12;
  if (s_carries && out.order_s_xx < crit.order_s_xx) miss("order_s_xx", "s_xx", out.order_s_xx, crit.order_s_xx);
  return out;
}

io::OrderedJson to_json(const MemberCheck& c) {
  io::OrderedJson j;
  j["member"] = c.member;
  j["passed"] = c.passed();
  if (!c.study) {
    j["error"] = c.error;
    return j;
  }
  j["worst_plateau"] = c.worst_plateau;
  j["worst_yield_deficit"] = c.worst_yield_deficit;
  j["order"] = {{"u", c.order_u}, {"sigma", c.order_sigma}, {"s_xx", c.order_s_xx}};
  io::OrderedJson misses = io::OrderedJson::array();
  for (const auto& m : c.misses) {
    io::OrderedJson x = {{"criterion", m.criterion}, {"where", m.where}};
    if (m.region) x["region"] = *m.region;
    if (m.field) x["field"] = name_of(*m.field);
    x["value"] = m.value;
    x["bound"] = m.bound;
    x["known"] = m.known;
    if (m.criterion == "plateau" || m.criterion == "falling" || m.criterion == "yield") x["as_strain"] = m.as_strain;
    misses.push_back(std::move(x));
  }
  j["misses"] = misses;
  j["study"] = to_json(*c.study);
  return j;
}

io::OrderedJson to_json(const Shortfall& s) {
  io::OrderedJson j = {{"tier", s.tier}, {"member", s.member}, {"criterion", s.criterion}};
  if (s.region) j["region"] = *s.region;
  j["bound"] = s.bound;
  j["measured"] = s.measured;
  j["reason"] = s.reason;
  return j;
}

std::string label(const Shortfall& s) {
  return s.tier + ", `" + s.member + "`, " + s.criterion + (s.region ? ", region " + std::to_string(*s.region) : "");
}

std::string shortfalls_markdown(const FamilySpec& spec) {
  const auto sci = [](double v, int digits) {
    std::ostringstream os;
    os << std::scientific << std::setprecision(digits) << v;
    return os.str();
  };
  std::ostringstream md;
  md << "Each: tier, member, criterion (and the region: the exact solution's constant state, by index in x), the value"
        " measured at the tier's finest N (an order: over its ladder), and the bound it is held to.\n\n";
  std::vector<std::string> reasons;
  for (const Shortfall& x : spec.shortfalls)
    if (std::find(reasons.begin(), reasons.end(), x.reason) == reasons.end()) reasons.push_back(x.reason);
  for (std::size_t r = 0; r < reasons.size(); ++r) {
    md << r + 1 << ". " << reasons[r] << ".\n";
    for (const Shortfall& x : spec.shortfalls) {
      if (x.reason != reasons[r]) continue;
      md << "   - " << label(x) << ": ";
      if (x.criterion == "falling") {
        md << sci(x.measured, 1) << " (not falling)";
      } else if (x.criterion.starts_with("order")) {
        md << std::fixed << std::setprecision(2) << x.measured << " (held to >= " << x.bound << ")" << std::defaultfloat;
      } else {
        md << sci(x.measured, 2) << " (held to <= " << sci(x.bound, 2) << ")";
      }
      md << "\n";
    }
  }
  return md.str();
}

std::string family_markdown(const std::vector<MemberCheck>& checks) {
  const auto sci = [](double v) {
    std::ostringstream os;
    os << std::scientific << std::setprecision(1) << v;
    return os.str();
  };
  const auto fix = [](double v) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << v;
    return os.str();
  };
  std::ostringstream md;
  md << "| member | worst plateau | yield deficit | order u | order sigma | order s_xx | result |\n"
        "|---|---:|---:|---:|---:|---:|---|\n";
  for (const auto& c : checks) {
    md << "| " << c.member << " | ";
    if (!c.study) {
      md << "— | — | — | — | — | **failed to run**: " << c.error << " |\n";
      continue;
    }
    md << sci(c.worst_plateau) << " | " << sci(c.worst_yield_deficit) << " | " << fix(c.order_u) << " | " << fix(c.order_sigma)
       << " | " << fix(c.order_s_xx) << " | ";
    if (c.misses.empty()) md << "pass";
    for (std::size_t k = 0; k < c.misses.size(); ++k) {
      const auto& m = c.misses[k];
      md << (k ? "; " : "") << (m.known ? "" : "**") << m.criterion << " " << m.where
         << (m.field ? " " + std::string(name_of(*m.field)) : std::string()) << " " << sci(m.value)
         << (m.known ? " (known)" : "**");
    }
    md << " |\n";
  }
  return md.str();
}

// ---- Progress -------------------------------------------------------------------------------------

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Progress::Progress(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), start_(now_s()), tty_(isatty(STDERR_FILENO) != 0) {}

void Progress::advance(std::size_t done) {
  done_ += done;
  if (!tty_) return;
  const double elapsed = now_s() - start_;
  const double left = done_ > 0 ? elapsed * static_cast<double>(total_ - std::min(done_, total_)) / static_cast<double>(done_) : 0.0;
  std::fprintf(stderr, "\r%s: %zu / %zu runs (%.0f %%), %.0f s elapsed, ~%.0f s left   ", what_.c_str(), done_, total_,
               100.0 * static_cast<double>(done_) / static_cast<double>(std::max<std::size_t>(1, total_)), elapsed, left);
  std::fflush(stderr);
}

void Progress::finish() {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace ep1d::harness
