#include "ep1d/harness/reference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ep1d/core/error.hpp"
#include "ep1d/scheme/mesh.hpp"

namespace ep1d::harness {
namespace {

/// A free boundary next to |sigma| at or below this emits no wave of consequence (Pa). The paper's
/// impact scenes start at p = 1e-12 and 1e-6 Pa.
constexpr double kQuietStress = 1.0;

bool same_state(const State& a, const State& b) {
  return a.rho == b.rho && a.u == b.u && a.p == b.p && a.s == b.s;
}

State layer_state(const scheme::Layer& l, const std::string& path) {
  if (!l.initial.is_constant()) throw InputError(path, "the exact reference needs piecewise-constant initial data");
  return l.initial.at(0.5 * (l.x0 + l.x1));
}

}  // namespace

Profile profile_of(const scheme::RunResult& r) {
  Profile p;
  p.x = r.cells.x;
  p.dx = r.cells.dx;
  p.mass = r.mesh.mass;
  p.material = r.cells.material;
  p[Field::rho] = r.cells.rho;
  p[Field::u] = r.cells.u;
  p[Field::p] = r.cells.p;
  p[Field::s_xx] = r.cells.s;
  p[Field::sigma] = r.cells.sigma;
  return p;
}

Profile profile_of(const io::Json& doc, const std::string& what) {
  Profile p;
  try {
    const io::Json& c = doc.at("cells");
    p.x = c.at("x").get<std::vector<double>>();
    p.dx = c.at("dx").get<std::vector<double>>();
    const std::size_t n = p.x.size();
    for (const auto& f : kFields) {
      const std::string key(f.name);
      if (c.contains(key)) p[f.value] = c.at(key).get<std::vector<double>>();
      else if (f.value != Field::sigma) throw std::runtime_error("cells." + key + ": missing");
    }
    if (!c.contains("sigma")) {  // written by ep1d; an external code may leave it to s_xx - p
      p[Field::sigma].resize(std::min(p[Field::s_xx].size(), p[Field::p].size()));
      for (std::size_t i = 0; i < p[Field::sigma].size(); ++i) p[Field::sigma][i] = p[Field::s_xx][i] - p[Field::p][i];
    }
    if (p.dx.size() != n) throw std::runtime_error("cells.dx: " + std::to_string(p.dx.size()) + " values for " + std::to_string(n) + " cells");
    for (const auto& f : kFields) {
      const auto& v = p[f.value];
      if (v.size() != n)
        throw std::runtime_error("cells." + std::string(f.name) + ": " + std::to_string(v.size()) + " values for " + std::to_string(n) + " cells");
      for (double x : v)
        if (!std::isfinite(x)) throw std::runtime_error("cells." + std::string(f.name) + ": a non-finite value");
    }
    // Materials are written by name (ep1d run) or by index (one material when absent): names map to
    // indices in order of appearance.
    if (c.contains("material")) {
      std::vector<std::string> names;
      for (const auto& m : c.at("material")) {
        if (m.is_number()) {
          p.material.push_back(m.get<std::uint32_t>());
          continue;
        }
        const std::string name = m.get<std::string>();
        auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) it = names.insert(names.end(), name);
        p.material.push_back(static_cast<std::uint32_t>(it - names.begin()));
      }
      if (p.material.size() != n) throw std::runtime_error("cells.material: " + std::to_string(p.material.size()) + " entries for " + std::to_string(n) + " cells");
    } else {
      p.material.assign(n, 0);
    }
  } catch (const std::exception& e) {
    throw InputError(what, std::string("not an ep1d run output: ") + e.what());
  }
  p.mass.resize(p.x.size());
  for (std::size_t i = 0; i < p.x.size(); ++i) p.mass[i] = p[Field::rho][i] * p.dx[i];
  return p;
}

ExactReference exact_reference(const scheme::Scene& scene) {
  std::vector<ExactReference> events;
  const auto& layers = scene.layers;
  if (scene.left.kind == scheme::BoundaryKind::periodic)
    throw InputError("scene", "a periodic scene has no exact Riemann reference");
  // Interfaces.
  for (std::size_t k = 0; k + 1 < layers.size(); ++k) {
    const State a = layer_state(layers[k], "layers[" + std::to_string(k) + "]");
    const State b = layer_state(layers[k + 1], "layers[" + std::to_string(k + 1) + "]");
    const Material& ma = scene.materials[layers[k].material];
    const Material& mb = scene.materials[layers[k + 1].material];
    if (same_state(a, b) && (layers[k].material == layers[k + 1].material || scheme::same_parameters(ma, mb))) continue;
    events.push_back({exact::solve_exact(a, b, ma, mb), layers[k].x1,
                      "interface between layers " + std::to_string(k) + " and " + std::to_string(k + 1)});
  }
  // Boundaries: (boundary, adjacent layer, which side of the boundary the material is on).
  const auto boundary = [&](const scheme::Boundary& bc, const scheme::Layer& layer, exact::Side material_side,
                            double x, const char* name) {
    const State w = layer_state(layer, std::string("boundaries.") + name);
    const Material& m = scene.materials[layer.material];
    switch (bc.kind) {
      case scheme::BoundaryKind::piston:
      case scheme::BoundaryKind::wall:
        if (bc.u != w.u)
          events.push_back({exact::solve_piston(w, m, material_side, bc.u), x, std::string("piston (") + name + ")"});
        break;
      case scheme::BoundaryKind::free:
        if (std::abs(w.sigma()) > kQuietStress)
          events.push_back({exact::solve_free_surface(w, m, material_side, 0.0), x, std::string("free surface (") + name + ")"});
        break;
      case scheme::BoundaryKind::transmissive:
      case scheme::BoundaryKind::periodic:
        break;
    }
  };
  boundary(scene.left, layers.front(), exact::Side::right, layers.front().x0, "left");
  boundary(scene.right, layers.back(), exact::Side::left, layers.back().x1, "right");
  if (events.size() != 1)
    throw InputError("scene", "not a single Riemann problem: " + std::to_string(events.size()) +
                                  " wave-emitting events (interfaces with a jump, moving pistons/walls, stressed free surfaces)");
  // The waves must stay inside the material until t_end: the outermost wave edges against the
  // domain ends, which move with the (undisturbed) velocity next to them. An end at the event
  // itself (a piston, a free surface) is the boundary of the half problem.
  ExactReference& ref = events.front();
  const double t = scene.t_end;
  double lo = 0.0, hi = 0.0;
  for (const auto& w : ref.solution.waves()) {
    lo = std::min({lo, w.head, w.tail});
    hi = std::max({hi, w.head, w.tail});
  }
  const double x0 = layers.front().x0, x1 = layers.back().x1;
  const auto end_at = [&](double x) { return x + ref.solution.sample((x - ref.x_event) / t).u * t; };
  const double scale = x1 - x0;
  if (std::abs(ref.x_event - x0) > 1e-12 * scale && ref.x_event + lo * t < end_at(x0))
    throw InputError("t_end", "the left-going waves of the " + ref.event + " reach the left end before t_end: "
                              "not a Riemann problem at t_end (use a fine-mesh reference)");
  if (std::abs(ref.x_event - x1) > 1e-12 * scale && ref.x_event + hi * t > end_at(x1))
    throw InputError("t_end", "the right-going waves of the " + ref.event + " reach the right end before t_end: "
                              "not a Riemann problem at t_end (use a fine-mesh reference)");
  return std::move(ref);
}

Profile sample_exact(const ExactReference& ref, const Profile& run, double t) {
  Profile out;
  out.x = run.x;
  out.dx = run.dx;
  out.mass = run.mass;
  out.material = run.material;
  for (auto& f : out.field) f.resize(run.cells());
  for (std::size_t i = 0; i < run.cells(); ++i) {
    const ThermoState w = ref.solution.sample((run.x[i] - ref.x_event) / t);
    out[Field::rho][i] = w.rho;
    out[Field::u][i] = w.u;
    out[Field::p][i] = w.p;
    out[Field::s_xx][i] = w.s;
    out[Field::sigma][i] = w.sigma();
  }
  return out;
}

ExactOnMesh exact_on_mesh(const ExactReference& ref, const scheme::Scene& scene, double t) {
  if (!(t > 0.0)) throw InputError("t_end", "the exact solution on the mesh needs t > 0");
  const scheme::Mesh mesh = scheme::build_mesh(scene);
  const exact::ExactSolution& sol = ref.solution;
  // Step 1: breakpoints in xi (every wave edge and the contact), then constant pieces in x.
  std::vector<double> xi;
  for (const auto& w : sol.waves()) {
    xi.push_back(w.head);
    xi.push_back(w.tail);
  }
  std::sort(xi.begin(), xi.end());
  xi.erase(std::unique(xi.begin(), xi.end()), xi.end());
  struct Piece {
    double x0, x1;
    ThermoState w;
  };
  std::vector<Piece> pieces;
  const double x_lo = mesh.x.front() + sol.sample((mesh.x.front() - ref.x_event) / t).u * t;
  const double x_hi = mesh.x.back() + sol.sample((mesh.x.back() - ref.x_event) / t).u * t;
  const auto x_of = [&](double z) { return ref.x_event + z * t; };
  const auto push = [&](double a, double b, const ThermoState& w) {
    a = std::max(a, x_lo);
    b = std::min(b, x_hi);
    if (b > a) pieces.push_back({a, b, w});
  };
  push(x_lo, xi.empty() ? x_hi : x_of(xi.front()), sol.sample(xi.empty() ? 0.0 : xi.front() - 1.0));
  for (std::size_t k = 0; k + 1 < xi.size(); ++k) {
    const double a = xi[k], b = xi[k + 1];
    const ThermoState q1 = sol.sample(a + 0.25 * (b - a)), q3 = sol.sample(a + 0.75 * (b - a));
    const bool fan = q1.rho != q3.rho || q1.u != q3.u;
    const int parts = fan ? 64 : 1;
    for (int m = 0; m < parts; ++m) {
      const double za = a + (b - a) * m / parts, zb = a + (b - a) * (m + 1) / parts;
      push(x_of(za), x_of(zb), fan ? sol.sample(0.5 * (za + zb)) : q1);
    }
  }
  if (!xi.empty()) push(x_of(xi.back()), x_hi, sol.sample(xi.back() + 1.0));

  // Step 2: faces where the cumulative exact mass reaches each cell's mass; cell averages.
  ExactOnMesh out;
  const std::size_t n = mesh.cells();
  out.node_x.assign(n + 1, x_lo);
  out.node_u.assign(n + 1, 0.0);
  auto& c = out.cells;
  c.mass = mesh.mass;
  c.material = mesh.material;
  for (auto& f : c.field) f.assign(n, 0.0);
  out.e.assign(n, 0.0);
  std::size_t k = 0;
  double pos = x_lo;  // current position inside pieces[k]
  out.node_u[0] = pieces.empty() ? 0.0 : pieces.front().w.u;
  for (std::size_t i = 0; i < n; ++i) {
    double need = mesh.mass[i];
    std::array<double, kFields.size()> acc{};
    double acc_e = 0.0;
    while (need > 0.0 && k < pieces.size()) {
      const Piece& pc = pieces[k];
      const double avail = (pc.x1 - pos) * pc.w.rho;
      const double take = std::min(avail, need);
      const double len = take / pc.w.rho;
      acc[static_cast<std::size_t>(Field::u)] += take * pc.w.u;
      acc[static_cast<std::size_t>(Field::p)] += take * pc.w.p;
      acc[static_cast<std::size_t>(Field::s_xx)] += len * pc.w.s;  // a volume average (see below)
      acc[static_cast<std::size_t>(Field::sigma)] += take * pc.w.sigma();
      acc_e += take * pc.w.e;
      need -= take;
      pos += len;
      if (take == avail || pos >= pc.x1) {
        ++k;
        if (k < pieces.size()) pos = pieces[k].x0;
      }
    }
    if (i + 1 == n) pos = x_hi;  // the last face is the right end (round-off in the accumulated mass)
    out.node_x[i + 1] = pos;
    out.node_u[i + 1] = k < pieces.size() ? pieces[k].w.u : pieces.back().w.u;
    const double dx = out.node_x[i + 1] - out.node_x[i];
    c.x.push_back(0.5 * (out.node_x[i] + out.node_x[i + 1]));
    c.dx.push_back(dx);
    c[Field::rho][i] = mesh.mass[i] / dx;
    // u, p, sigma and e by mass; s_xx by volume, as the scheme's cell value of s is its volume
    // average (solver/CONVENTIONS.md, "The deviator as a volume average").
    for (Field f : {Field::u, Field::p, Field::sigma}) c[f][i] = acc[static_cast<std::size_t>(f)] / mesh.mass[i];
    c[Field::s_xx][i] = acc[static_cast<std::size_t>(Field::s_xx)] / dx;
    out.e[i] = acc_e / mesh.mass[i];
  }
  return out;
}

PerField l1_against_exact_averages(const scheme::RunResult& run, const scheme::Scene& scene) {
  const ExactOnMesh ex = exact_on_mesh(exact_reference(scene), scene, run.t);
  const Profile got = profile_of(run);
  if (ex.cells.cells() != got.cells())
    throw std::logic_error("l1_against_exact_averages: the run has " + std::to_string(got.cells()) + " cells, the scene " +
                           std::to_string(ex.cells.cells()));
  PerField out;
  for (const auto& c : kFields) {
    double sum = 0.0;
    for (std::size_t i = 0; i < got.cells(); ++i) sum += std::abs(got[c.value][i] - ex.cells[c.value][i]) * got.dx[i];
    out[c.value] = sum;
  }
  return out;
}

namespace {

/// The integral over [xi0, xi1] (units of the cell's mass, xi in [-1/2, 1/2]) of the parabola that
/// preserves the averages qm, q0, qp of a cell and its neighbours: a + b xi + c (xi^2 - 1/12).
double parabola_integral(double qm, double q0, double qp, double xi0, double xi1) {
  const double b = 0.5 * (qp - qm), c = 0.5 * (qp - 2.0 * q0 + qm);
  return q0 * (xi1 - xi0) + 0.5 * b * (xi1 * xi1 - xi0 * xi0) +
         c * ((xi1 * xi1 * xi1 - xi0 * xi0 * xi0) / 3.0 - (xi1 - xi0) / 12.0);
}

}  // namespace

Profile project_in_mass(const Profile& fine, const Profile& coarse) {
  constexpr auto kSxx = static_cast<std::size_t>(Field::s_xx);
  Profile out;
  out.x = coarse.x;
  out.dx = coarse.dx;
  out.mass = coarse.mass;
  out.material = coarse.material;
  for (auto& f : out.field) f.assign(coarse.cells(), 0.0);
  const std::size_t nf = fine.cells();
  const auto same = [&](std::size_t a, std::size_t b) {
    return fine.material.empty() || fine.material[a] == fine.material[b];
  };
  // Value of fine field q (or 1/rho when `volume`) in cell k, and the neighbours for the parabola.
  const auto value = [&](std::size_t f, bool volume, std::size_t k) {
    return volume ? 1.0 / fine[Field::rho][k] : fine.field.value[f][k];
  };
  const auto integral = [&](std::size_t f, bool volume, std::size_t j, double xi0, double xi1) {
    const double q0 = value(f, volume, j);
    if (xi0 <= -0.5 && xi1 >= 0.5) return q0;  // the whole cell: its average
    const bool has_m = j > 0 && same(j - 1, j), has_p = j + 1 < nf && same(j + 1, j);
    if (!has_m || !has_p) return q0 * (xi1 - xi0);  // at a boundary or interface: constant
    return parabola_integral(value(f, volume, j - 1), q0, value(f, volume, j + 1), xi0, xi1);
  };
  std::size_t j = 0;
  double fine_lo = 0.0;  // mass coordinate of the left face of fine cell j
  double coarse_lo = 0.0;
  for (std::size_t i = 0; i < coarse.cells(); ++i) {
    const double coarse_hi = coarse_lo + coarse.mass[i];
    double w_sum = 0.0, volume = 0.0, s_vol = 0.0;
    std::array<double, kFields.size()> acc{};
    while (j < nf) {
      const double m = fine.mass[j];
      const double fine_hi = fine_lo + m;
      const double lo = std::max(fine_lo, coarse_lo), hi = std::min(fine_hi, coarse_hi);
      if (hi > lo) {
        const double xi0 = (lo - fine_lo) / m - 0.5, xi1 = (hi - fine_lo) / m - 0.5;
        const bool whole = lo == fine_lo && hi == fine_hi;
        const double a = whole ? -0.5 : xi0, b = whole ? 0.5 : xi1;
        w_sum += hi - lo;
        volume += m * integral(0, true, j, a, b);
        for (std::size_t f = 0; f < kFields.size(); ++f) acc[f] += m * integral(f, false, j, a, b);
        // s_xx is a volume average: the fine cell's part weighted by its volume (its mass over its rho)
        s_vol += m * integral(kSxx, false, j, a, b) / fine[Field::rho][j];
      }
      if (fine_hi > coarse_hi) break;  // this fine cell continues into the next coarse cell
      fine_lo = fine_hi;
      ++j;
    }
    if (!(w_sum > 0.0)) throw InputError("reference", "the fine mesh does not cover coarse cell " + std::to_string(i));
    for (std::size_t f = 0; f < kFields.size(); ++f) out.field.value[f][i] = acc[f] / w_sum;
    out[Field::rho][i] = w_sum / volume;
    out[Field::s_xx][i] = s_vol / volume;
    coarse_lo = coarse_hi;
  }
  return out;
}

}  // namespace ep1d::harness
