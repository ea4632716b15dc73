// ep1d report — the main job: runs the verification campaign and writes reports/ (Markdown).
//
// Sections so far: the Riemann level (the paper's cases for every solver and wave-speed strategy,
// against the exact solver where it is built, and the interface invariants each solver keeps over
// a grid of impacts). Regenerating gives identical files for the same commit: no timings or dates
// are written.
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/io/provenance.hpp"
#include "ep1d/riemann/riemann.hpp"

namespace ep1d::cli {
namespace {

constexpr std::array<OptionSpec, 2> kSpecs{{
    {"out-dir", true, false, "where to write the reports (default: reports)"},
    {"cases", true, false, "Riemann cases file (default: verification/scenes/riemann/paper-cases.jsonl)"},
}};

std::string num(double v, int digits = 7) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

std::string sci(double v, int digits = 2) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::scientific << std::setprecision(digits) << v;
  return os.str();
}

struct Case {
  std::string name;
  State left, right;
  Material left_material, right_material;
};

std::vector<Case> read_cases(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError("--cases", file + ": cannot open file");
  std::vector<Case> cases;
  std::string line;
  for (std::size_t lineno = 1; std::getline(in, line); ++lineno) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = file + ":" + std::to_string(lineno);
    const io::Json j = io::parse_json_text(line, where);
    io::ObjectReader r(j, where);
    Case c;
    c.name = r.string("name");
    const auto l = io::parse_state(r.at("left"), where + ": left");
    const auto rt = io::parse_state(r.at("right"), where + ": right");
    r.finish();
    c.left = l.state;
    c.right = rt.state;
    c.left_material = l.material;
    c.right_material = rt.material;
    cases.push_back(std::move(c));
  }
  return cases;
}

std::optional<RiemannResult> try_exact(const Case& c, std::string& why) {
  try {
    return solve_riemann(RiemannSolverKind::exact, WaveSpeeds::paper, c.left, c.right, c.left_material, c.right_material);
  } catch (const std::exception& e) {
    why = e.what();
    return std::nullopt;
  }
}

double rel(double a, double b) { return std::abs(a - b) / std::fmax(std::abs(b), 1e-300); }

/// The Riemann-level report; returns the headline lines for index.md.
std::vector<std::string> riemann_report(const std::vector<Case>& cases, const std::string& cases_file,
                                        std::ostream& md) {
  std::vector<std::string> headline;
  md << "# Riemann level: MHLLCEP and HLLCE on the paper's cases\n\n"
     << "Cases: `" << cases_file << "` (the same file `ep1d riemann --batch` reads). "
     << "Relative errors are against the exact solver (`--solver exact`).\n\n";
  bool exact_available = true;
  for (const Case& c : cases) {
    std::string why;
    const auto exact = try_exact(c, why);
    exact_available = exact_available && exact.has_value();
    md << "## " << c.name << "\n\n";
    md << "| solver | wave speeds | u* (m/s) | σ*_L (Pa) | σ*_R (Pa) | plastic L/R | rel. err u* | rel. err σ* |\n"
       << "|---|---|---:|---:|---:|---|---:|---:|\n";
    if (exact) {
      md << "| exact | — | " << num(exact->u_star, 10) << " | " << num(exact->sigma_star, 10) << " | "
         << num(exact->sigma_star_right, 10) << " | " << (exact->plastic_left ? "yes" : "no") << "/"
         << (exact->plastic_right ? "yes" : "no") << " | — | — |\n";
    }
    for (const auto& solver : kRiemannSolvers) {
      if (solver.value == RiemannSolverKind::exact) continue;
      for (const auto& ws : kWaveSpeeds) {
        RiemannResult r;
        try {
          r = solve_riemann(solver.value, ws.value, c.left, c.right, c.left_material, c.right_material);
        } catch (const std::exception& e) {
          md << "| " << solver.name << " | " << ws.name << " | not available: " << e.what() << " |||||\n";
          continue;
        }
        const double scale_u = std::fmax(std::abs(c.left.u - c.right.u), 1.0);
        md << "| " << solver.name << " | " << ws.name << " | " << num(r.u_star, 10) << " | " << num(r.sigma_star, 10)
           << " | " << num(r.sigma_star_right, 10) << " | " << (r.plastic_left ? "yes" : "no") << "/"
           << (r.plastic_right ? "yes" : "no") << " | "
           << (exact ? sci(std::abs(r.u_star - exact->u_star) / scale_u) : "—") << " | "
           << (exact ? sci(rel(r.sigma_star, exact->sigma_star)) : "—") << " |\n";
      }
    }
    md << "\n";
    if (!exact) md << "Exact solution not available: " << why << "\n\n";
  }
  md << "Velocity errors are relative to the velocity jump |u_L − u_R|.\n\n";

  // Interface invariants over a grid of impacts: which solver keeps sigma* or p* continuous.
  md << "## Interface invariants over a grid of impacts\n\n"
     << "Flyer at speed v onto a plate at rest (p = 1e5 Pa, s = 0), v in {10, 30, 60, 100, 200, 400, 800} m/s,"
     << " for every material pair. Columns: the largest jump of σ* and of p* across the contact, relative to |σ*|.\n\n"
     << "| solver | pair | max \\|σ*_L − σ*_R\\| / \\|σ*\\| | max \\|p*_L − p*_R\\| / \\|σ*\\| |\n|---|---|---:|---:|\n";
  const char* metals[] = {"copper", "aluminium"};
  double worst_mhllcep_sigma = 0.0, worst_hllce_sigma = 0.0;
  for (const auto& solver : {RiemannSolverKind::mhllcep, RiemannSolverKind::hllce}) {
    for (const char* a : metals) {
      for (const char* b : metals) {
        const Material& ma = builtin_material(a);
        const Material& mb = builtin_material(b);
        double dsig = 0.0, dp = 0.0;
        for (double v : {10.0, 30.0, 60.0, 100.0, 200.0, 400.0, 800.0}) {
          const double ra = std::get<MieGruneisen>(ma.eos).rho0, rb = std::get<MieGruneisen>(mb.eos).rho0;
          // The states one step after impact: both sides already at their yield deviators, as the
          // scheme presents them to the solver (the HLLCE sigma jump needs s != 0 on entry).
          for (double s_frac : {0.0, 1.0}) {
            const State l{ra, v, 1e5, -s_frac * 2.0 * ma.yield_strength() / 3.0};
            const State r{rb, 0.0, 1e5, -s_frac * 2.0 * mb.yield_strength() / 3.0};
            const RiemannResult res = solve_riemann(solver, WaveSpeeds::paper, l, r, ma, mb);
            const double scale = std::abs(res.sigma_star);
            dsig = std::fmax(dsig, std::abs(res.left_star.sigma() - res.right_star.sigma()) / scale);
            dp = std::fmax(dp, std::abs(res.left_star.p - res.right_star.p) / scale);
          }
        }
        (solver == RiemannSolverKind::mhllcep ? worst_mhllcep_sigma : worst_hllce_sigma) =
            std::fmax(solver == RiemannSolverKind::mhllcep ? worst_mhllcep_sigma : worst_hllce_sigma, dsig);
        md << "| " << name_of(solver) << " | " << a << " / " << b << " | " << sci(dsig) << " | " << sci(dp) << " |\n";
      }
    }
  }
  md << "\nMHLLCEP keeps σ continuous by construction (eq. 3.18) and lets p jump where the two sides' deviators"
        " differ; HLLCE keeps p continuous and so lets σ jump whenever the two sides clamp to different yield"
        " strengths (NOTES section 3).\n";
  headline.push_back("MHLLCEP: largest σ* jump at a contact over the impact grid " + sci(worst_mhllcep_sigma) +
                     " (round-off); HLLCE: " + sci(worst_hllce_sigma) + ".");
  if (!exact_available) headline.push_back("The exact solver is not in this build: errors against exact are not reported yet.");
  return headline;
}

}  // namespace

int cmd_report(std::span<const std::string> argv) {
  const Args args(argv, kSpecs, 0);
  namespace fs = std::filesystem;
  const fs::path out_dir = args.value("out-dir").value_or("reports");
  const std::string cases_file = args.value("cases").value_or("verification/scenes/riemann/paper-cases.jsonl");
  const std::vector<Case> cases = read_cases(cases_file);
  fs::create_directories(out_dir);
  const auto& prov = io::provenance();
  const std::string stamp = "Generated by `ep1d report` from commit `" + prov.git_sha + "`" +
                            (prov.git_dirty ? " (with uncommitted changes)" : "") + ", " + prov.compiler + ", " +
                            prov.build_type + " build.\n\n";

  std::cerr << "ep1d report: Riemann level (" << cases.size() << " cases)\n";
  std::ostringstream riemann;
  riemann << stamp;
  const std::vector<std::string> riemann_headline = riemann_report(cases, cases_file, riemann);
  io::write_file_atomic((out_dir / "riemann.md").string(), riemann.str());

  std::ostringstream index;
  index << "# ep1d verification report\n\n" << stamp
        << "| report | contents |\n|---|---|\n"
        << "| [riemann.md](riemann.md) | MHLLCEP and HLLCE (all wave-speed strategies) on the paper's Riemann cases;"
           " interface invariants |\n\n## Headline figures\n\n";
  for (const auto& h : riemann_headline) index << "- " << h << "\n";
  io::write_file_atomic((out_dir / "index.md").string(), index.str());

  std::cout << "ep1d report: wrote " << (out_dir / "index.md").string() << ", " << (out_dir / "riemann.md").string()
            << "\n";
  for (const auto& h : riemann_headline) std::cout << "  " << h << "\n";
  return kExitOk;
}

}  // namespace ep1d::cli
