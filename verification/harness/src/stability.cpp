// Robustness measurements of a scheme run and the stability report (harness/stability.hpp).
#include "ep1d/harness/stability.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/parallel.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"

namespace ep1d::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite_all(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

double nan_max(const std::array<double, 5>& a) {
  double m = kNaN;
  for (double v : a)
    if (std::isfinite(v)) m = std::isfinite(m) ? std::max(m, v) : v;
  return m;
}

std::string fmt(double v, const char* f = "%.2e") {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

double StabilityOutcome::max_overshoot() const noexcept { return nan_max(overshoot); }
double StabilityOutcome::max_l1_rel() const noexcept { return nan_max(l1_rel); }

StabilityOutcome assess_stability(const scheme::Scene& scene) {
  StabilityOutcome o;
  o.scene = scene.name;
  o.cells = scene.total_cells();
  o.cfl = scene.options.cfl;
  o.l1_rel.fill(kNaN);
  o.overshoot.fill(kNaN);

  std::optional<ExactReference> ref;
  try {
    ref = exact_reference(scene);
  } catch (const InputError&) {
    // Not Riemann-type up to t_end (e.g. the long Wilkins run): no exact comparison.
  } catch (const PhysicsError& e) {
    o.exact_error = e.what();  // Riemann-type, but the exact solver has no solution (cavitation)
  }

  const auto start = std::chrono::steady_clock::now();
  scheme::RunResult r;
  try {
    r = scheme::run(scene);
  } catch (const PhysicsError& e) {
    o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    o.diagnostic = e.what();
    return o;
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.reached_t_end = true;
  o.t = r.t;
  o.steps = r.steps;

  const auto& c = r.cells;
  o.all_finite = finite_all(c.x) && finite_all(c.dx) && finite_all(c.rho) && finite_all(c.u) && finite_all(c.p) &&
                 finite_all(c.s) && finite_all(c.sigma) && finite_all(c.e) && finite_all(r.node_x) &&
                 finite_all(r.node_u);
  o.min_rho = c.rho.empty() ? kNaN : *std::min_element(c.rho.begin(), c.rho.end());
  o.min_dx = c.dx.empty() ? kNaN : *std::min_element(c.dx.begin(), c.dx.end());

  // Conservation, as in verification/suites/scheme/conservation_test.cpp: mass relative to itself;
  // momentum and energy net of the boundary ledger, relative to the largest term.
  o.mass_defect_rel = (r.final.mass - r.initial.mass) / r.initial.mass;
  const double p_scale = std::max({std::abs(r.initial.momentum), std::abs(r.final.momentum),
                                   std::abs(r.boundary_work.momentum), r.final.mass * 1.0});
  const double e_scale =
      std::max({std::abs(r.initial.energy), std::abs(r.final.energy), std::abs(r.boundary_work.energy)});
  o.momentum_defect_rel = (r.final.momentum - r.initial.momentum - r.boundary_work.momentum) / p_scale;
  o.energy_defect_rel = (r.final.energy - r.initial.energy - r.boundary_work.energy) / e_scale;

  if (ref && o.all_finite) {
    o.has_exact = true;
    const Profile prof = profile_of(r);
    const Profile ex = sample_exact(*ref, prof, r.t);
    const double length = r.node_x.back() - r.node_x.front();
    const bool strength = std::any_of(scene.materials.begin(), scene.materials.end(),
                                      [](const Material& m) { return m.shear_modulus() > 0.0; });
    for (const auto& f : kFields) {
      const auto k = static_cast<std::size_t>(f.value);
      if (f.value == Field::s_xx && !strength) continue;
      const auto& q = prof[f.value];
      const auto& qe = ex[f.value];
      const auto [lo_it, hi_it] = std::minmax_element(qe.begin(), qe.end());
      const double lo = *lo_it, hi = *hi_it, range = hi - lo;
      const double scale = std::max(std::abs(lo), std::abs(hi));
      if (!(range > 1e-12 * scale) || range == 0.0) continue;
      double l1 = 0.0, over = 0.0;
      for (std::size_t i = 0; i < q.size(); ++i) {
        l1 += std::abs(q[i] - qe[i]) * prof.dx[i];
        over = std::max({over, q[i] - hi, lo - q[i]});
      }
      o.l1_rel[k] = l1 / (length * range);
      o.overshoot[k] = over / range;
    }
  }
  return o;
}

std::vector<StabilityCase> stability_cases() {
  // The report's N: the scenes' own counts (400 cells), except the fine piston: its N = 20000
  // (~90 s of CPU) is the slow test's; the report shows N = 10000 (~25 s).
  return {{"overdriven-al-al", 0}, {"overdriven-cu-al", 0}, {"separation-cu", 0}, {"tension-beyond-eos", 0},
          {"fluid-piston", 0},     {"sod", 0},              {"toro-1", 0},        {"toro-2", 0},
          {"toro-3", 0},           {"toro-4", 0},           {"toro-5", 0},        {"gas-drives-copper", 0},
          {"wilkins-walls", 0},    {"piston-cfl09", 0},     {"piston-fine", 10000}};
}

std::string stability_table(const std::vector<StabilityOutcome>& outcomes) {
  std::ostringstream md;
  md << "| scene | N | CFL | outcome | min ρ [kg/m³] | min dx [m] | L1_rel ρ / u / p / σ | max overshoot (field) |"
        " mass / momentum / energy defect | steps | wall [s] |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& o : outcomes) {
    md << "| " << o.scene << " | " << o.cells << " | " << fmt(o.cfl, "%.2g") << " | ";
    if (!o.reached_t_end) {
      md << "stopped: `" << o.diagnostic << "` | – | – | – | – | – | – | " << fmt(o.wall_s, "%.2f") << " |\n";
      continue;
    }
    md << (o.all_finite ? "stable" : "**non-finite output**") << " | " << fmt(o.min_rho, "%.4g") << " | "
       << fmt(o.min_dx, "%.3g") << " | ";
    if (o.has_exact) {
      md << fmt(o.l1_rel[0]) << " / " << fmt(o.l1_rel[1]) << " / " << fmt(o.l1_rel[2]) << " / " << fmt(o.l1_rel[4])
         << " | ";
      std::size_t arg = 0;
      for (std::size_t k = 0; k < o.overshoot.size(); ++k)
        if (std::isfinite(o.overshoot[k]) && (!std::isfinite(o.overshoot[arg]) || o.overshoot[k] > o.overshoot[arg]))
          arg = k;
      md << fmt(o.max_overshoot(), "%.3f") << " (" << kFields[arg].name << ") | ";
    } else {
      md << "no exact solution | – | ";
    }
    md << fmt(o.mass_defect_rel, "%.1e") << " / " << fmt(o.momentum_defect_rel, "%.1e") << " / "
       << fmt(o.energy_defect_rel, "%.1e") << " | " << o.steps << " | " << fmt(o.wall_s, "%.2f") << " |\n";
  }
  return md.str();
}

std::string stability_report(const std::string& scenes_dir, unsigned threads) {
  namespace fs = std::filesystem;
  const auto cases = stability_cases();
  std::vector<StabilityOutcome> outcomes(cases.size());
  std::vector<std::function<void()>> jobs;
  for (std::size_t k = 0; k < cases.size(); ++k)
    jobs.emplace_back([&, k] {
      const scheme::Scene sc =
          io::load_scene(io::RunRequest{(fs::path(scenes_dir) / "hard" / (cases[k].scene + ".json")).string(), {},
                                        cases[k].cells});
      outcomes[k] = assess_stability(sc);
    });
  // The longest first (the fine piston, then the long Wilkins run) so neither starts last.
  std::rotate(jobs.rbegin(), jobs.rbegin() + 1, jobs.rend());
  run_parallel(jobs, threads);

  std::ostringstream md;
  md << "Scenes `verification/scenes/hard/*.json`, each run to t_end with its own scheme options"
        " (MHLLCEP, characteristic WENO3, SSPRK3; CFL 0.5 unless the scene says otherwise). *L1_rel* is the L1"
        " error against the exact solution divided by (domain length × the exact solution's range of the field);"
        " *overshoot* is how far the run leaves the exact solution's range, as a fraction of that range (the"
        " largest over ρ, u, p, s_xx, σ). Conservation defects: mass relative to itself, momentum and energy net"
        " of the boundary ledger relative to the largest term. The pass/fail bounds are in"
        " `verification/suites/robustness/`.\n\n"
     << stability_table(outcomes);
  return md.str();
}

}  // namespace ep1d::harness
