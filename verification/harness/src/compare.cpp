#include "ep1d/harness/compare.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "ep1d/core/error.hpp"
#include "ep1d/io/scene_json.hpp"

namespace ep1d::harness {
namespace {

std::string sci(double v) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::scientific << std::setprecision(3) << v;
  return os.str();
}

}  // namespace

double interface_sigma_jump(const scheme::RunResult& r) {
  double jump = 0.0;
  for (std::size_t i = 0; i + 1 < r.cells.material.size(); ++i)
    if (r.cells.material[i] != r.cells.material[i + 1]) jump = std::max(jump, std::abs(r.cells.sigma[i] - r.cells.sigma[i + 1]));
  return jump;
}

CompareResult compare(const CompareSpec& spec) {
  CompareResult out;
  std::optional<ExactReference> exact;
  std::optional<Profile> stored;
  for (RiemannSolverKind solver : spec.solvers) {
    std::vector<std::string> sets = spec.sets;
    sets.push_back("scheme.riemann=" + std::string(name_of(solver)));
    const scheme::Scene scene = io::load_scene(io::RunRequest{spec.scene_file, sets, spec.cells});
    if (out.scene.empty()) {
      out.scene = scene.name;
      out.cells = scene.total_cells();
      try {
        exact = exact_reference(scene);
        out.reference = "exact (" + exact->event + ")";
      } catch (const InputError&) {
        if (!spec.reference_file.empty() && std::filesystem::exists(spec.reference_file)) {
          stored = profile_of(io::read_json_file(spec.reference_file), spec.reference_file);
          out.reference = spec.reference_file;
        } else {
          out.reference = "none (not a Riemann-type scene, and no reference file)";
        }
      }
    }
    const scheme::RunResult run = scheme::run(scene);
    CompareRow row{solver, std::nullopt, interface_sigma_jump(run), run.wall_s, run.ns_per_cell_step(), run.steps};
    if (exact || stored) {
      const Profile p = profile_of(run);
      const Profile ref = exact ? sample_exact(*exact, p, run.t) : project_in_mass(*stored, p);
      std::array<Norms, kFields.size()> e;
      for (const auto& f : kFields) e[static_cast<std::size_t>(f.value)] = error_norms(p[f.value], ref[f.value], p.dx);
      row.errors = e;
    }
    out.rows.push_back(row);
  }
  return out;
}

std::string to_markdown(const CompareResult& r) {
  std::ostringstream md;
  md << "Scene `" << r.scene << "`, N = " << r.cells << ", reference: " << r.reference
     << ". L1 = Σ|q − q_ref| dx (SI units × m).\n\n"
     << "| solver | L1 ρ | L1 u | L1 p | L1 s_xx | L1 σ | interface σ jump (Pa) | steps | wall (s) | ns/cell-step |\n"
     << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& row : r.rows) {
    md << "| " << name_of(row.solver) << " |";
    for (const auto& f : kFields)
      md << " " << (row.errors ? sci((*row.errors)[static_cast<std::size_t>(f.value)].L1) : "—") << " |";
    md << " " << sci(row.sigma_jump) << " | " << row.steps << " | " << sci(row.wall_s) << " | "
       << std::fixed << std::setprecision(0) << row.ns_per_cell_step << std::defaultfloat << " |\n";
  }
  return md.str();
}

}  // namespace ep1d::harness
