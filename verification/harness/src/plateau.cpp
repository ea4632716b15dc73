#include "ep1d/harness/plateau.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <utility>

namespace ep1d::harness {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// |s| = 2 Y0 / 3 to this relative tolerance marks a state behind a plastic wave: the exact solver
/// puts it there to its root tolerance (~1e-15); 1e-9 leaves room for the radial return's rounding.
constexpr double kOnYield = 1e-9;

std::string sci(double v) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(2) << v;
  return os.str();
}

}  // namespace

double PlateauError::worst() const noexcept { return std::max({u, sigma, rho, s_xx}); }

Field PlateauError::worst_field() const noexcept {
  const std::pair<double, Field> by[] = {{u, Field::u}, {sigma, Field::sigma}, {rho, Field::rho}, {s_xx, Field::s_xx}};
  return std::max_element(std::begin(by), std::end(by), [](const auto& a, const auto& b) { return a.first < b.first; })->second;
}

double PlateauError::worst_as_strain(double yield_strain) const noexcept {
  return yield_strain > 0.0 ? std::max({u, sigma, rho, s_xx * yield_strain}) : worst();
}

std::vector<PlateauRegion> plateau_regions(const ExactReference& ref) {
  const exact::ExactSolution& sol = ref.solution;
  const auto waves = sol.waves();
  const std::size_t contact = sol.left_waves().size();  // index of the contact (or boundary) in waves()
  std::vector<PlateauRegion> out;
  const auto add = [&](double lo, double hi, std::string left, std::string right, exact::Side side) {
    if (!(hi > lo)) return;  // coincident waves: no state between them
    const exact::SideModel& m = sol.model(side);
    if (!m.present) return;  // the empty side of a half problem
    PlateauRegion r;
    r.index = out.size();
    r.left = std::move(left);
    r.right = std::move(right);
    r.xi_lo = lo;
    r.xi_hi = hi;
    // A point inside the gap (the ends: one wave-speed scale beyond the outermost edge).
    const double span = std::max({1.0, std::abs(lo == -kInf ? hi : lo), std::abs(hi == kInf ? lo : hi)});
    const double xi = lo == -kInf ? hi - span : hi == kInf ? lo + span : 0.5 * (lo + hi);
    r.state = sol.sample(xi);
    r.side = side;
    r.s_yield = m.strength && std::isfinite(m.Y0) && m.Y0 > 0.0 ? 2.0 * m.Y0 / 3.0 : 0.0;
    r.yield_strain = r.s_yield > 0.0 && m.mu > 0.0 ? m.Y0 / (2.0 * m.mu) : 0.0;
    r.plastic = r.s_yield > 0.0 && std::abs(r.state.s) >= r.s_yield * (1.0 - kOnYield);
    out.push_back(r);
  };
  const auto lo_of = [](const exact::Wave& w) { return std::min(w.head, w.tail); };
  const auto hi_of = [](const exact::Wave& w) { return std::max(w.head, w.tail); };
  const auto name = [](const exact::Wave& w) { return std::string(name_of(w.kind)); };
  add(-kInf, lo_of(waves.front()), "end", name(waves.front()), exact::Side::left);
  for (std::size_t k = 0; k + 1 < waves.size(); ++k)
    add(hi_of(waves[k]), lo_of(waves[k + 1]), name(waves[k]), name(waves[k + 1]),
        k + 1 <= contact ? exact::Side::left : exact::Side::right);
  add(hi_of(waves.back()), kInf, name(waves.back()), "end", exact::Side::right);
  return out;
}

PlateauScales plateau_scales(const std::vector<PlateauRegion>& regions) {
  double u_lo = kInf, u_hi = -kInf, sigma = 0.0;
  for (const auto& r : regions) {
    u_lo = std::min(u_lo, r.state.u);
    u_hi = std::max(u_hi, r.state.u);
    sigma = std::max(sigma, std::abs(r.state.sigma()));
  }
  PlateauScales s;
  s.u = u_hi > u_lo ? u_hi - u_lo : 1.0;
  s.sigma = sigma > 0.0 ? sigma : 1.0;
  return s;
}

PlateauError measure_plateau(const PlateauRegion& region, const PlateauScales& scales, const ExactReference& ref,
                             const Profile& run, double t) {
  PlateauError e;
  const std::size_t n = run.cells();
  if (n == 0) return e;
  // Step 1: the region in x at t; an end is where the material ends.
  const double first_node = run.x.front() - 0.5 * run.dx.front();
  const double last_node = run.x.back() + 0.5 * run.dx.back();
  const double x_lo = region.xi_lo == -kInf ? first_node : ref.x_event + region.xi_lo * t;
  const double x_hi = region.xi_hi == kInf ? last_node : ref.x_event + region.xi_hi * t;
  double dx_sum = 0.0;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (run.x[i] > x_lo && run.x[i] < x_hi) {
      dx_sum += run.dx[i];
      ++inside;
    }
  if (inside == 0) return e;
  // Step 2: the window, clear of the bounding waves' smeared tails.
  const double width = x_hi - x_lo;
  const double margin = std::max(static_cast<double>(kPlateauMinMarginCells) * dx_sum / static_cast<double>(inside),
                                 kPlateauMarginFraction * width);
  const double a = x_lo + margin, b = x_hi - margin;
  // Step 3: the errors, maximum over the window's cells.
  const ThermoState& w = region.state;
  const double s_scale = region.s_yield > 0.0 ? region.s_yield : scales.sigma;
  double deficit = -kInf;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(run.x[i] >= a && run.x[i] <= b)) continue;
    ++e.cells;
    e.u = std::max(e.u, std::abs(run[Field::u][i] - w.u) / scales.u);
    e.sigma = std::max(e.sigma, std::abs(run[Field::sigma][i] - w.sigma()) / scales.sigma);
    e.rho = std::max(e.rho, std::abs(run[Field::rho][i] - w.rho) / w.rho);
    e.s_xx = std::max(e.s_xx, std::abs(run[Field::s_xx][i] - w.s) / s_scale);
    if (region.plastic) deficit = std::max(deficit, 1.0 - std::abs(run[Field::s_xx][i]) / region.s_yield);
  }
  if (e.cells < kPlateauMinCells) return PlateauError{};
  if (region.plastic) e.yield_deficit = deficit;
  return e;
}

bool PlateauStudy::falling() const {
  std::vector<double> w;
  for (const auto& l : levels)
    if (l.cells > 0) w.push_back(l.worst());
  if (w.size() < 2) return false;
  if (w.back() <= kPlateauRoundOff) return true;
  // The asymptote: the last refinement lowers the error, and the finest is below the coarsest (a
  // pre-asymptotic rise between coarse levels, where a region spans a few cells, is allowed).
  return w.back() < w[w.size() - 2] && w.back() < w.front();
}

io::OrderedJson to_json(const PlateauStudy& p) {
  const PlateauRegion& r = p.region;
  io::OrderedJson j;
  j["region"] = r.index;
  j["between"] = {r.left, r.right};
  const auto finite_or_null = [](double v) { return std::isfinite(v) ? io::OrderedJson(v) : io::OrderedJson(nullptr); };
  j["xi"] = {finite_or_null(r.xi_lo), finite_or_null(r.xi_hi)};
  j["side"] = exact::side_name(r.side);
  j["state"] = {{"rho", r.state.rho}, {"u", r.state.u}, {"p", r.state.p}, {"s_xx", r.state.s}, {"sigma", r.state.sigma()}};
  j["plastic"] = r.plastic;
  if (r.yield_strain > 0.0) j["yield_strain"] = r.yield_strain;
  io::OrderedJson levels = io::OrderedJson::array();
  for (const auto& l : p.levels) {
    if (l.cells == 0) {
      levels.push_back(nullptr);
      continue;
    }
    io::OrderedJson o{{"cells", l.cells}, {"u", l.u}, {"sigma", l.sigma}, {"rho", l.rho}, {"s_xx", l.s_xx}};
    if (l.yield_deficit) o["yield_deficit"] = *l.yield_deficit;
    levels.push_back(o);
  }
  j["levels"] = levels;
  j["falling"] = p.falling();
  return j;
}

std::string plateau_markdown(const std::vector<PlateauStudy>& plateaus, const std::vector<std::size_t>& cells) {
  std::ostringstream md;
  md << "| region | between | u | sigma | rho | s_xx |";
  for (std::size_t n : cells) md << " worst, N = " << n << " |";
  md << " yield deficit (finest) | falling |\n|---|---|---:|---:|---:|---:|";
  for (std::size_t k = 0; k < cells.size(); ++k) md << "---:|";
  md << "---:|---|\n";
  for (const auto& p : plateaus) {
    const PlateauRegion& r = p.region;
    md << "| " << r.index << " (" << exact::side_name(r.side) << ") | " << r.left << " / " << r.right << " | "
       << sci(r.state.u) << " | " << sci(r.state.sigma()) << " | " << sci(r.state.rho) << " | " << sci(r.state.s) << " |";
    for (const auto& l : p.levels) md << " " << (l.cells ? sci(l.worst()) : "—") << " |";
    const PlateauError& fine = p.levels.back();
    md << " " << (fine.yield_deficit ? sci(*fine.yield_deficit) : "—") << " | " << (p.falling() ? "yes" : "**no**") << " |\n";
  }
  return md.str();
}

}  // namespace ep1d::harness
