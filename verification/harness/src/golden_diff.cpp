#include "ep1d/harness/golden_diff.hpp"

#include <cmath>
#include <sstream>

#include "ep1d/core/error.hpp"

namespace ep1d::harness {
namespace {

bool starts_with_path(const std::string& path, const std::string& prefix) {
  return path == prefix || (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
                            (path[prefix.size()] == '.' || path[prefix.size()] == '['));
}

Tolerance parse_tol(const io::Json& j, const std::string& path) {
  io::ObjectReader r(j, path);
  Tolerance t{io::require_non_negative(r.number("abs"), r.path("abs")),
              io::require_non_negative(r.number("rel"), r.path("rel"))};
  r.finish();
  return t;
}

struct Differ {
  const Tolerances& tol;
  const std::string& id;
  std::vector<Violation> out;

  static std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

  // Numbers: a = actual, g = golden. Returns the violation ratio (> 1 fails); inf for NaN/Inf mismatches.
  static double ratio(double a, double g, const Tolerance& t) {
    if (std::isnan(g) || std::isnan(a)) return (std::isnan(g) && std::isnan(a)) ? 0.0 : INFINITY;
    if (std::isinf(g) || std::isinf(a)) return a == g ? 0.0 : INFINITY;
    const double d = std::abs(a - g);
    const double bound = t.abs + t.rel * std::abs(g);
    if (d == 0.0) return 0.0;
    return bound > 0.0 ? d / bound : INFINITY;
  }

  void numbers(const io::Json& a, const io::Json& g, const std::string& path, const std::string& field) {
    const Tolerance t = tol.for_field(id, field);
    Violation v;
    v.path = path;
    v.what = "value";
    for (std::size_t i = 0; i < g.size(); ++i) {
      const double av = a[i].is_null() ? NAN : a[i].get<double>();  // JSON has no NaN: null stands for it
      const double gv = g[i].is_null() ? NAN : g[i].get<double>();
      const double r = ratio(av, gv, t);
      if (r > 1.0) {
        ++v.count;
        if (r > v.ratio || v.worst_index < 0) {
          v.ratio = r;
          v.worst_index = static_cast<long>(i);
          v.actual = av;
          v.expected = gv;
        }
      }
    }
    if (v.count) {
      if (std::isnan(v.actual) || std::isnan(v.expected) || std::isinf(v.actual) || std::isinf(v.expected)) v.what = "nan";
      out.push_back(v);
    }
  }

  static bool numeric_or_null(const io::Json& j) { return j.is_number() || j.is_null(); }

  void walk(const io::Json& a, const io::Json& g, const std::string& path, const std::string& field) {
    if (tol.ignored(field)) return;
    if (g.is_object()) {
      if (!a.is_object()) return push_text(path, "type", "expected an object");
      for (const auto& [k, gv] : g.items()) {
        const std::string p = join(path, k), f = join(field, k);
        if (tol.ignored(f)) continue;
        if (!a.contains(k)) {
          push_text(p, "missing", "field missing from the output");
          continue;
        }
        walk(a.at(k), gv, p, f);
      }
      for (const auto& [k, av] : a.items()) {
        (void)av;
        if (!g.contains(k) && !tol.ignored(join(field, k))) push_text(join(path, k), "extra", "field not in the golden");
      }
      return;
    }
    if (g.is_array()) {
      if (!a.is_array()) return push_text(path, "type", "expected an array");
      if (a.size() != g.size())
        return push_text(path, "length", "length " + std::to_string(a.size()) + ", golden " + std::to_string(g.size()));
      bool all_numeric = true;
      for (std::size_t i = 0; i < g.size() && all_numeric; ++i)
        all_numeric = numeric_or_null(g[i]) && numeric_or_null(a[i]) && (g[i].is_number() || a[i].is_number() || true);
      if (all_numeric && !g.empty()) return numbers(a, g, path, field);
      for (std::size_t i = 0; i < g.size(); ++i) walk(a[i], g[i], path + "[" + std::to_string(i) + "]", field);
      return;
    }
    if (g.is_number() || (g.is_null() && a.is_number())) {
      if (!numeric_or_null(a)) return push_text(path, "type", "expected a number");
      const io::Json aa = io::Json::array({a}), gg = io::Json::array({g});
      const std::size_t before = out.size();
      numbers(aa, gg, path, field);
      if (out.size() > before) out.back().worst_index = -1;
      return;
    }
    if (a != g) push_text(path, g.is_string() ? "text" : "type", "\"" + a.dump() + "\", golden \"" + g.dump() + "\"");
  }

  void push_text(const std::string& path, const char* what, std::string detail) {
    Violation v;
    v.path = path;
    v.what = what;
    v.detail = std::move(detail);
    v.ratio = INFINITY;
    out.push_back(std::move(v));
  }
};

}  // namespace

Tolerance Tolerances::for_field(const std::string& golden_id, const std::string& field) const {
  for (const auto& o : overrides)
    if (o.golden == golden_id && o.field == field) return o.tol;
  for (const auto& [f, t] : fields)
    if (f == field) return t;
  return fallback;
}

bool Tolerances::ignored(const std::string& field) const {
  for (const auto& i : ignore)
    if (starts_with_path(field, i)) return true;
  return false;
}

Tolerances parse_tolerances(const io::Json& j, const std::string& path) {
  io::ObjectReader r(j, path);
  Tolerances t;
  t.fallback = parse_tol(r.at("default"), r.path("default"));
  if (const io::Json* f = r.find("fields")) {
    io::ObjectReader fr(*f, r.path("fields"));
    for (const auto& [k, v] : f->items()) t.fields.emplace_back(k, parse_tol(fr.at(k), fr.path(k)));
    fr.finish();
  }
  if (const io::Json* o = r.find("overrides")) {
    if (!o->is_array()) throw InputError(r.path("overrides"), "expected an array");
    for (std::size_t i = 0; i < o->size(); ++i) {
      const std::string p = io::index_path(r.path("overrides"), i);
      io::ObjectReader orr((*o)[i], p);
      ToleranceOverride ov;
      ov.golden = orr.string("golden");
      ov.field = orr.string("field");
      ov.tol = {io::require_non_negative(orr.number("abs"), orr.path("abs")),
                io::require_non_negative(orr.number("rel"), orr.path("rel"))};
      ov.reason = orr.string("reason");
      if (ov.reason.empty()) throw InputError(orr.path("reason"), "an override needs its reason");
      orr.finish();
      t.overrides.push_back(std::move(ov));
    }
  }
  if (const io::Json* ig = r.find("ignore")) {
    if (!ig->is_array()) throw InputError(r.path("ignore"), "expected an array of paths");
    for (const auto& x : *ig) t.ignore.push_back(x.get<std::string>());
  }
  r.finish();
  return t;
}

std::string Violation::describe() const {
  std::ostringstream os;
  os << path << ": ";
  if (!detail.empty()) {
    os << what << ": " << detail;
    return os.str();
  }
  os << (what == "nan" ? "non-finite mismatch" : "out of tolerance");
  if (worst_index >= 0) os << " in " << count << " element(s); worst [" << worst_index << "]";
  os << " value " << format_number(actual) << ", golden " << format_number(expected) << ", " << format_number(ratio) << " x tolerance";
  return os.str();
}

std::vector<Violation> diff(const io::Json& actual, const io::Json& golden, const Tolerances& tol,
                            const std::string& golden_id) {
  Differ d{tol, golden_id, {}};
  d.walk(actual, golden, "", "");
  return std::move(d.out);
}

}  // namespace ep1d::harness
