#include "ep1d/harness/study.hpp"

#include "ep1d/harness/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <thread>

#include "ep1d/core/error.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/io/scene_json.hpp"

namespace ep1d::harness {
namespace {

bool smooth(const scheme::Scene& s) {
  return std::any_of(s.layers.begin(), s.layers.end(), [](const scheme::Layer& l) { return !l.initial.is_constant(); });
}

double rho0_of(const scheme::Scene& s) {
  const Material& m = s.materials[s.layers.front().material];
  if (const auto* mg = std::get_if<MieGruneisen>(&m.eos)) return mg->rho0;
  return 0.0;
}

Norms paper_norms(const std::vector<double>& q, const std::vector<double>& ref, double scale) {
  Norms n;
  double l2 = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double e = std::abs(q[i] - ref[i]);
    n.L1 += e;
    l2 += e * e;
    n.Linf = std::max(n.Linf, e);
  }
  const double cells = static_cast<double>(q.size());
  return {n.L1 / cells / scale, std::sqrt(l2 / cells) / scale, n.Linf / scale};
}

std::string sci(double v) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::scientific << std::setprecision(3) << v;
  return os.str();
}
std::string fixed(double v) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << v;
  return os.str();
}

}  // namespace

StudyResult run_study(const StudySpec& spec) {
  if (spec.cells.size() < 2) throw InputError("--cells", "a study needs at least two resolutions");
  if (!std::is_sorted(spec.cells.begin(), spec.cells.end()) ||
      std::adjacent_find(spec.cells.begin(), spec.cells.end()) != spec.cells.end())
    throw InputError("--cells", "resolutions must increase strictly (coarse to fine)");
  scheme::Scene base;
  if (spec.scene_json) {
    base = io::load_scene(*spec.scene_json, spec.sets, 0, spec.scene_file);
  } else {
    base = io::load_scene(io::RunRequest{spec.scene_file, spec.sets});
  }
  StudyResult out;
  out.scene = base.name;
  out.cells = spec.cells;
  out.reference = spec.reference;
  out.normalisation = spec.normalisation.value_or(smooth(base) ? Normalisation::paper : Normalisation::absolute);
  const double length = base.layers.back().x1 - base.layers.front().x0;
  for (std::size_t n : spec.cells) out.h.push_back(length / static_cast<double>(n));

  // The reference first: a scene without one is bad input before any run.
  std::optional<ExactReference> exact;
  std::optional<Profile> stored;
  switch (spec.reference) {
    case ReferenceKind::exact:
      exact = exact_reference(base);
      out.reference_detail = exact->event;
      break;
    case ReferenceKind::fine_mesh:
      out.reference_detail = "N = " + std::to_string(spec.reference_cells) + ", same scheme";
      break;
    case ReferenceKind::file:
      stored = profile_of(io::read_json_file(spec.reference_file), spec.reference_file);
      out.reference_detail = spec.reference_file;
      break;
  }
  // The runs: every level, plus the fine mesh when that is the reference.
  std::vector<std::size_t> sizes = spec.cells;
  if (spec.reference == ReferenceKind::fine_mesh) {
    if (spec.reference_cells <= spec.cells.back())
      throw InputError("--reference-cells", "the reference mesh must be finer than the finest level");
    sizes.push_back(spec.reference_cells);
  }
  const LevelRunner builtin = [](const scheme::Scene& s, std::size_t) {
    const scheme::RunResult r = scheme::run(s);
    return LevelRun{profile_of(r), r.t, r.wall_s, r.ns_per_cell_step(), io::to_json(r.options)};
  };
  const LevelRunner& runner = spec.runner ? spec.runner : builtin;
  std::vector<LevelRun> runs(sizes.size());
  std::vector<std::function<void()>> jobs;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    jobs.emplace_back([&, k] {
      scheme::Scene s = base;
      scheme::scale_cells(s, sizes[k]);
      runs[k] = runner(s, sizes[k]);
    });
  }
  // Largest first, so the long run does not start last.
  std::reverse(jobs.begin(), jobs.end());
  run_parallel(jobs, spec.threads);
  out.options = runs.front().options;
  // The initial mass, where the layers are uniform (a smooth scene's mass check needs a quadrature
  // of its own; its error is then not reported).
  double initial_mass = 0.0;
  for (const auto& l : base.layers)
    initial_mass += l.initial.is_constant() ? l.initial.at(l.x0).rho * (l.x1 - l.x0) : std::nan("");

  std::vector<PlateauRegion> regions;
  PlateauScales scales;
  if (exact) {
    regions = plateau_regions(*exact);
    scales = plateau_scales(regions);
    for (const auto& r : regions) out.plateaus.push_back({r, {}});
  }
  const double rho0 = rho0_of(base);
  for (std::size_t k = 0; k < spec.cells.size(); ++k) {
    const Profile& prof = runs[k].profile;
    Profile ref;
    if (exact) ref = sample_exact(*exact, prof, runs[k].t);
    else if (stored) ref = project_in_mass(*stored, prof);
    else ref = project_in_mass(runs.back().profile, prof);
    for (const auto& f : kFields) {
      const auto& q = prof[f.value];
      const auto& r = ref[f.value];
      auto& fe = out.fields[static_cast<std::size_t>(f.value)];
      if (out.normalisation == Normalisation::paper) {
        double scale = 0.0;
        for (double v : r) scale = std::max(scale, std::abs(v));
        if (f.value == Field::rho && rho0 > 0.0) scale = rho0;
        fe.norms.push_back(paper_norms(q, r, scale > 0.0 ? scale : 1.0));
      } else {
        const Norms e = error_norms(q, r, prof.dx);
        fe.norms.push_back(e);
        fe.relative.push_back(relative(e, reference_norms(r, prof.dx)));
      }
    }
    for (auto& p : out.plateaus) p.levels.push_back(measure_plateau(p.region, scales, *exact, prof, runs[k].t));
    out.wall_s.push_back(runs[k].wall_s);
    out.ns_per_cell_step.push_back(runs[k].ns_per_cell_step);
    double mass = 0.0;
    for (double m : prof.mass) mass += m;
    out.mass_error.push_back((mass - initial_mass) / initial_mass);
  }
  return out;
}

io::OrderedJson to_json(const StudyResult& r) {
  io::OrderedJson j;
  j["scene"] = r.scene;
  j["options"] = r.options;
  j["cells"] = r.cells;
  j["h"] = r.h;
  j["reference"] = {{"kind", name_of(r.reference)}, {"detail", r.reference_detail}};
  j["normalisation"] = name_of(r.normalisation);
  io::OrderedJson fields;
  for (const auto& f : kFields) {
    const FieldErrors& fe = r.fields[static_cast<std::size_t>(f.value)];
    io::OrderedJson o;
    std::vector<double> l1, l2, linf;
    for (const Norms& n : fe.norms) {
      l1.push_back(n.L1);
      l2.push_back(n.L2);
      linf.push_back(n.Linf);
    }
    const auto orders = [&](const std::vector<double>& e) { return io::OrderedJson(pairwise_orders(e, r.h)); };
    o["L1"] = l1;
    o["L1_order"] = orders(l1);
    o["L2"] = l2;
    o["L2_order"] = orders(l2);
    o["Linf"] = linf;
    o["Linf_order"] = orders(linf);
    const PowerFit fit = fit_power_law(l1, r.h);
    o["fit_order"] = fit.order;
    o["fit_r2"] = fit.r_squared;
    if (l1.size() >= 3) {
      const std::size_t n = l1.size();
      const Richardson rich = richardson(l1[n - 1], l1[n - 2], l1[n - 3], r.h[n - 1], r.h[n - 2], r.h[n - 3]);
      o["gci"] = {{"kind", name_of(rich.kind)},
                  {"order", std::isfinite(rich.order) ? io::OrderedJson(rich.order) : io::OrderedJson(nullptr)},
                  {"gci_fine", std::isfinite(rich.gci_fine) ? io::OrderedJson(rich.gci_fine) : io::OrderedJson(nullptr)}};
    } else {
      o["gci"] = nullptr;
    }
    if (!fe.relative.empty()) {
      std::vector<double> rl1, rl2, rlinf;
      for (const Norms& n : fe.relative) {
        rl1.push_back(n.L1);
        rl2.push_back(n.L2);
        rlinf.push_back(n.Linf);
      }
      o["relative"] = {{"L1", rl1}, {"L2", rl2}, {"Linf", rlinf}};
    }
    fields[std::string(f.name)] = o;
  }
  j["fields"] = fields;
  if (!r.plateaus.empty()) {
    io::OrderedJson plateaus = io::OrderedJson::array();
    for (const auto& p : r.plateaus) plateaus.push_back(to_json(p));
    j["plateaus"] = plateaus;
  }
  j["timing"] = {{"wall_s", r.wall_s}, {"ns_per_cell_step", r.ns_per_cell_step}};
  j["mass_error"] = r.mass_error;
  // JSON has no NaN: replace non-finite orders by null.
  std::function<void(io::OrderedJson&)> clean = [&](io::OrderedJson& x) {
    if (x.is_number_float() && !std::isfinite(x.get<double>())) x = nullptr;
    else if (x.is_structured()) for (auto& y : x) clean(y);
  };
  clean(j);
  return j;
}

std::string to_markdown(const StudyResult& r) {
  std::ostringstream md;
  md << "Scene `" << r.scene << "`, reference " << name_of(r.reference) << " (" << r.reference_detail
     << "), normalisation " << name_of(r.normalisation) << ".\n\n"
     << "| field | N | L1 | L1 order | L2 | L2 order | Linf | Linf order |\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& f : kFields) {
    const FieldErrors& fe = r.fields[static_cast<std::size_t>(f.value)];
    std::vector<double> l1, l2, linf;
    for (const Norms& n : fe.norms) {
      l1.push_back(n.L1);
      l2.push_back(n.L2);
      linf.push_back(n.Linf);
    }
    const auto o1 = pairwise_orders(l1, r.h), o2 = pairwise_orders(l2, r.h), oi = pairwise_orders(linf, r.h);
    for (std::size_t k = 0; k < r.cells.size(); ++k) {
      md << "| " << (k == 0 ? std::string(f.name) : "") << " | " << r.cells[k] << " | " << sci(l1[k]) << " | "
         << (k ? fixed(o1[k - 1]) : "—") << " | " << sci(l2[k]) << " | " << (k ? fixed(o2[k - 1]) : "—") << " | "
         << sci(linf[k]) << " | " << (k ? fixed(oi[k - 1]) : "—") << " |\n";
    }
  }
  if (std::all_of(r.mass_error.begin(), r.mass_error.end(), [](double m) { return std::isfinite(m); })) {
    md << "\nMass (total of the output against the initial layers', relative):";
    for (std::size_t k = 0; k < r.cells.size(); ++k) md << " N = " << r.cells[k] << ": " << sci(r.mass_error[k]) << (k + 1 < r.cells.size() ? ";" : ".\n");
  }
  if (!r.plateaus.empty())
    md << "\nPlateaus (every constant state of the exact solution; worst relative error of u, sigma, rho, s_xx "
          "over the region's interior, harness/plateau.hpp):\n\n"
       << plateau_markdown(r.plateaus, r.cells);
  return md.str();
}

}  // namespace ep1d::harness
