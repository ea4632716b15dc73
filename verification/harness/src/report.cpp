// The verification campaign (harness/report.hpp).
#include "ep1d/harness/report.hpp"
#include "ep1d/harness/riemann_checks.hpp"
#include "ep1d/harness/riemann_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iterator>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "ep1d/core/error.hpp"
#include "ep1d/harness/bench.hpp"
#include "ep1d/harness/compare.hpp"
#include "ep1d/harness/convergence.hpp"
#include "ep1d/harness/families.hpp"
#include "ep1d/harness/parallel.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/harness/stability.hpp"
#include "ep1d/harness/study.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/harness/provenance.hpp"
#include "ep1d/harness/scene_card.hpp"
#include "ep1d/harness/variants.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/riemann/riemann.hpp"

namespace ep1d::harness {
namespace {

namespace fs = std::filesystem;

std::string sci(double v, int digits = 2) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::scientific << std::setprecision(digits) << v;
  return os.str();
}
std::string fix(double v, int digits = 2) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}
std::string num(double v, int digits = 7) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::setprecision(digits) << (v == 0.0 ? 0.0 : v);
  return os.str();
}

void progress(const std::string& what) { std::cerr << "ep1d report: " << what << "\n"; }

void write(const fs::path& p, const std::string& text) { io::write_file_atomic(p.string(), text); }

// ---- Riemann level ----------------------------------------------------------------------------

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

double rel(double a, double b) { return std::abs(a - b) / std::fmax(std::abs(b), 1e-300); }

void riemann_section(const ReportSpec& spec, std::ostream& md, std::vector<std::string>& headline) {
  const auto cases = read_cases(spec.riemann_cases);
  progress("Riemann level (" + std::to_string(cases.size()) + " cases, error maps)");
  md << "## Riemann level\n\n### The paper's cases\n\nCases: `" << spec.riemann_cases
     << "` (the file `ep1d riemann --batch` reads). Errors are relative to the exact solver's u* (as a"
        " fraction of the velocity jump) and sigma*.\n\n";
  for (const Case& c : cases) {
    const RiemannResult ex = solve_riemann(RiemannSolverKind::exact, WaveSpeeds::paper, c.left, c.right,
                                           c.left_material, c.right_material);
    md << "**" << c.name << "** — exact: u* = " << num(ex.u_star, 10) << " m/s, σ* = " << num(ex.sigma_star, 10)
       << " Pa, plastic waves " << (ex.plastic_left ? "left " : "") << (ex.plastic_right ? "right" : "")
       << "\n\n| solver | wave speeds | u* (m/s) | σ*_L (Pa) | σ*_R (Pa) | err u* | err σ*_L | err σ*_R |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|\n";
    const double du = std::fmax(std::abs(c.left.u - c.right.u), 1.0);
    for (const auto& solver : kRiemannSolvers) {
      if (solver.value == RiemannSolverKind::exact) continue;
      for (const auto& ws : kWaveSpeeds) {
        const RiemannResult r = solve_riemann(solver.value, ws.value, c.left, c.right, c.left_material, c.right_material);
        md << "| " << solver.name << " | " << ws.name << " | " << num(r.u_star, 10) << " | " << num(r.sigma_star, 10)
           << " | " << num(r.sigma_star_right, 10) << " | " << sci(std::abs(r.u_star - ex.u_star) / du) << " | "
           << sci(rel(r.sigma_star, ex.sigma_star)) << " | " << sci(rel(r.sigma_star_right, ex.sigma_star)) << " |\n";
      }
    }
    md << "\n";
  }

  // Error maps: flyer at v onto a plate at rest, for every material pair and both initial yield
  // states (s = 0, or both sides on their compressive yield surface as after an impact).
  md << "### Error maps\n\nFlyer at speed v onto a plate at rest (p = 1e5 Pa). Entry: relative error of σ* against"
        " the exact solver (σ*_L for HLLCE), paper wave speeds. Rows: v; columns: material pair and initial"
        " yield state (rest: s = 0; yielded: both sides at s = −2Y0/3).\n\n";
  const char* metals[] = {"copper", "aluminium"};
  const double speeds[] = {10, 30, 60, 100, 200, 400, 800};
  double worst_sigma_jump[2] = {0, 0}, worst_p_jump[2] = {0, 0};
  for (const auto solver : {RiemannSolverKind::mhllcep, RiemannSolverKind::hllce}) {
    md << "**" << name_of(solver) << "**\n\n| v (m/s) |";
    for (const char* a : metals)
      for (const char* b : metals)
        for (const char* y : {"rest", "yielded"}) md << " " << a << "/" << b << " " << y << " |";
    md << "\n|---:|" << std::string(8, '-') << "";
    for (int k = 0; k < 8; ++k) md << "---:|";
    md << "\n";
    for (double v : speeds) {
      md << "| " << v << " |";
      for (const char* a : metals) {
        for (const char* b : metals) {
          for (double yf : {0.0, 1.0}) {
            const Material& ma = builtin_material(a);
            const Material& mb = builtin_material(b);
            const double ra = std::get<MieGruneisen>(ma.eos).rho0, rb = std::get<MieGruneisen>(mb.eos).rho0;
            const State l{ra, v, 1e5, -yf * 2.0 * ma.yield_strength() / 3.0};
            const State r{rb, 0.0, 1e5, -yf * 2.0 * mb.yield_strength() / 3.0};
            const RiemannResult res = solve_riemann(solver, WaveSpeeds::paper, l, r, ma, mb);
            std::string cell;
            try {
              const RiemannResult ex = solve_riemann(RiemannSolverKind::exact, WaveSpeeds::paper, l, r, ma, mb);
              cell = sci(rel(res.sigma_star, ex.sigma_star), 1);
            } catch (const std::exception&) {
              cell = "n/a";
            }
            md << " " << cell << " |";
            const std::size_t k = solver == RiemannSolverKind::mhllcep ? 0 : 1;
            const double scale = std::abs(res.sigma_star);
            worst_sigma_jump[k] = std::fmax(worst_sigma_jump[k], std::abs(res.left_star.sigma() - res.right_star.sigma()) / scale);
            worst_p_jump[k] = std::fmax(worst_p_jump[k], std::abs(res.left_star.p - res.right_star.p) / scale);
          }
        }
      }
      md << "\n";
    }
    md << "\n";
  }
  md << "### Which invariant each solver keeps\n\nOver the same grid, the largest jump across the contact relative"
        " to |σ*|:\n\n| solver | max \\|σ*_L − σ*_R\\| / \\|σ*\\| | max \\|p*_L − p*_R\\| / \\|σ*\\| |\n|---|---:|---:|\n"
     << "| mhllcep | " << sci(worst_sigma_jump[0]) << " | " << sci(worst_p_jump[0]) << " |\n"
     << "| hllce | " << sci(worst_sigma_jump[1]) << " | " << sci(worst_p_jump[1]) << " |\n\n"
     << "MHLLCEP keeps σ continuous by construction (eq. 3.18) and lets p jump where the deviators differ; HLLCE keeps"
        " p continuous and lets σ jump when the two sides clamp to different yield strengths (MODEL.md section 3).\n\n";
  headline.push_back("Riemann level: MHLLCEP's largest σ* jump at a contact over the impact grid " +
                     sci(worst_sigma_jump[0]) + " (round-off); HLLCE's " + sci(worst_sigma_jump[1]) + ".");
}

// ---- Studies ---------------------------------------------------------------------------------

/// The scheme-level studies' variants (harness/variants.hpp), in the reports' row order.
constexpr std::string_view kSceneLevelVariants[] = {"mhllcep",    "hllce",    "paper",
                                                    "mhllcep-z4", "hllce-z4", "mhllcep-first-order",
                                                    "hllce-first-order"};

struct SceneStudy {
  std::string scene;
  std::string variant;
  std::string config;  ///< the variant's label
  StudyResult result;
};

/// The section "Against the authors' code" of mhllcep-vs-hllce.md: every card's authors table
/// (scene_card.hpp, AuthorsTable) in its own measure (reference.hpp, l1_against_exact_averages),
/// for the default, z4, the paper's configuration and HLLCE; the default's worst ratio per card
/// goes to the headline.
void authors_section(const ReportSpec& spec, const std::vector<SceneCard>& cards, std::ostream& md,
                     std::vector<std::string>& headline) {
  const std::string_view compared[] = {"default", "mhllcep-z4", "paper", "hllce"};
  std::vector<const SceneCard*> tabled;
  for (const auto& card : cards)
    if (card.authors) tabled.push_back(&card);
  if (tabled.empty()) return;
  progress("the authors' tables");
  md << "## Against the authors' code\n\nThe scene cards' tables of the authors' own code's L1 errors"
        " (`verification/scenes/cards/SCENE.json`, `authors`), against the exact cell averages on matched masses"
        " (the measure of `harness/reference.hpp`, `l1_against_exact_averages`), and ours divided by theirs:"
        " below 1 is ahead of the authors (in bold: behind). The project requires the default to be at most 1"
        " at every N and field on these scenes (the cards' `authors.bounds`, held by"
        " verification/suites/scheme/exact_comparison_test.cpp).\n\n";
  for (const SceneCard* card : tabled) {
    const AuthorsTable& t = *card->authors;
    const std::string file = (fs::path(spec.scenes_dir) / (card->scene + ".json")).string();
    // ratio[v][k][f]: variant v at level k, field f of the table
    std::vector<std::vector<std::vector<double>>> ratio(
        std::size(compared), std::vector<std::vector<double>>(t.cells.size(), std::vector<double>(t.l1.size())));
    std::vector<std::function<void()>> runs;
    for (std::size_t v = 0; v < std::size(compared); ++v)
      for (std::size_t k = 0; k < t.cells.size(); ++k)
        runs.emplace_back([&, v, k] {
          const scheme::Scene sc = io::load_scene(io::RunRequest{file, variant_sets(compared[v], "variant"), t.cells[k]});
          const PerField e = l1_against_exact_averages(scheme::run(sc), sc);
          for (std::size_t f = 0; f < t.l1.size(); ++f) ratio[v][k][f] = e[t.l1[f].field] / t.l1[f].values[k];
        });
    run_parallel(runs, spec.threads);
    md << "### " << card->scene << "\n\n" << t.source << ".\n\n| N | field | the authors' L1 |";
    for (const auto v : compared) md << " " << find_variant(v, "variant").label << " |";
    md << "\n|---:|---|---:|";
    for (std::size_t v = 0; v < std::size(compared); ++v) md << "---:|";
    md << "\n";
    for (std::size_t k = 0; k < t.cells.size(); ++k)
      for (std::size_t f = 0; f < t.l1.size(); ++f) {
        md << "| " << t.cells[k] << " | " << name_of(t.l1[f].field) << " | " << sci(t.l1[f].values[k], 3) << " |";
        for (std::size_t v = 0; v < std::size(compared); ++v) {
          const double r = ratio[v][k][f];
          md << " " << (r > 1.0 ? "**" + fix(r, 3) + "**" : fix(r, 3)) << " |";
        }
        md << "\n";
      }
    md << "\n";
    double worst = 0.0;  // the default's largest ratio: the headline
    for (const auto& level : ratio[0])
      for (double r : level) worst = std::max(worst, r);
    headline.push_back(card->scene + " against the authors' code (the card's table, N = " + std::to_string(t.cells.front()) +
                       " ... " + std::to_string(t.cells.back()) + "): the default's L1 at most " + fix(worst, 3) +
                       " of theirs in every field (" + (worst <= 1.0 ? "never behind" : "BEHIND") + ").");
  }
}

io::OrderedJson study_json(const StudyResult& r, const std::string& label) {
  io::OrderedJson j = to_json(r);
  j["label"] = label;
  return j;
}

double field_l1(const StudyResult& r, Field f, std::size_t level) {
  return r.fields[static_cast<std::size_t>(f)].norms[level].L1;
}

// ---- Profiles ----------------------------------------------------------------------------------

io::OrderedJson profile_json(const Profile& p, const std::string& label) {
  io::OrderedJson j;
  j["label"] = label;
  j["x"] = p.x;
  for (const auto& f : kFields) j[std::string(f.name)] = p[f.value];
  return j;
}

/// families.md: every family of verification/families, checked with the default scheme (its full
/// tier, to the finest N), the paper's configuration and HLLCE (on the full ladder less its finest
/// level, to keep the campaign within minutes), as maps over material pair x impact speed and a table
/// of the other classes; and the default on the family's deep tier, when it has one.
std::string families_report(const ReportSpec& spec, const std::string& stamp, const fs::path& data) {
  struct FamilyConfig {
    std::string label;
    std::vector<std::string> sets;
    bool full;  ///< the full tier's ladder (else without its finest level)
  };
  const auto config = [](std::string label, std::string_view variant, bool full) {
    return FamilyConfig{std::move(label), variant_sets(variant, "variant"), full};
  };
  const std::vector<FamilyConfig> cfgs = {
      config("default (MHLLCEP, z-hybrid weights, flattening at strong shocks)", "default", true),
      config("the paper's configuration (MHLLCEP, liu weights, uniform-mesh coefficients, rate form)", "paper", false),
      config("HLLCE (z-hybrid weights, flattening at strong shocks)", "hllce", false),
      config("MHLLCEP, z-hybrid weights, no flattening (the former default)", "mhllcep-no-flattening", false),
      config("MHLLCEP, z4 weights, flattening at strong shocks", "mhllcep-z4", false),
      config("MHLLCEP, z-squared weights (z-hybrid's shock-side factors alone), flattening at strong shocks", "mhllcep-z-squared", false),
  };
  const fs::path dir = fs::path(spec.scenes_dir).parent_path() / "families";
  std::vector<fs::path> files;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::ostringstream md;
  md << "# Scene families\n\n" << stamp
     << "Every family of `verification/families` (harness/families.hpp): seeded Riemann-type scenes, each with its exact"
        " solution. For every constant state of the exact solution the *plateau error* is the worst relative error of"
        " u, σ, ρ and s_xx over the state's interior (harness/plateau.hpp); behind a plastic wave the *yield deficit* is"
        " 1 − |s_xx| / (2Y0/3). Orders are least-squares fits of the L1 errors over the ladder. The criteria are the"
        " family's (its file): a member passes when it meets them, or misses only by a recorded shortfall.\n\n";
  io::OrderedJson all = io::OrderedJson::array();
  for (const fs::path& file : files) {
    const FamilySpec fam = load_family(file.string());
    const std::vector<FamilyMember> members = generate_family(fam);
    const FamilyTier& full = fam.tier("full");
    const std::vector<std::size_t> short_ladder(full.cells.begin(), full.cells.end() - 1);
    std::vector<std::vector<MemberCheck>> checks(cfgs.size(), std::vector<MemberCheck>(members.size()));
    std::size_t runs = 0;
    for (const auto& c : cfgs) runs += members.size() * (c.full ? full.cells.size() : short_ladder.size());
    Progress bar("ep1d report: family " + fam.name, runs);
    std::mutex m;
    std::vector<std::function<void()>> jobs;
    for (std::size_t c = 0; c < cfgs.size(); ++c)
      for (std::size_t k = 0; k < members.size(); ++k)
        jobs.emplace_back([&, c, k] {
          const auto& ladder = cfgs[c].full ? full.cells : short_ladder;
          checks[c][k] = check_member(members[k], fam, full, cfgs[c].sets, cfgs[c].full ? std::vector<std::size_t>{} : ladder, 1);
          std::lock_guard<std::mutex> lock(m);
          bar.advance(ladder.size());
        });
    // The default's full ladders (the longest runs) first.
    run_parallel(jobs, spec.threads);
    bar.finish();

    md << "## Family `" << fam.name << "` (seed " << fam.seed << ", " << members.size() << " members)\n\n"
       << fam.description << "\n\nCriteria at the finest N: plateau errors ≤ " << sci(full.criteria.plateau_max)
       << " and falling with N, yield deficit ≤ " << sci(full.criteria.yield_deficit_max) << ", L1 orders u ≥ "
       << fix(full.criteria.order_u) << ", σ ≥ " << fix(full.criteria.order_sigma) << ", s_xx ≥ " << fix(full.criteria.order_s_xx)
       << ".\n\n| configuration | ladder | members meeting every criterion | … with s_xx read as strain |"
          " passing with the recorded shortfalls | plateau ≤ criterion | yield ≤ criterion | orders met |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t c = 0; c < cfgs.size(); ++c) {
      std::size_t meet = 0, as_strain = 0, pass = 0, plateau = 0, yield = 0, orders = 0;
      for (const auto& x : checks[c]) {
        if (!x.study) continue;
        meet += x.misses.empty();
        as_strain += x.clean_with_s_as_strain(full.criteria);
        pass += x.passed();
        plateau += x.worst_plateau <= full.criteria.plateau_max;
        yield += x.worst_yield_deficit <= full.criteria.yield_deficit_max;
        orders += x.order_u >= full.criteria.order_u && x.order_sigma >= full.criteria.order_sigma &&
                  x.order_s_xx >= full.criteria.order_s_xx;
      }
      const auto& ladder = cfgs[c].full ? full.cells : short_ladder;
      md << "| " << cfgs[c].label << " | " << ladder.front() << "–" << ladder.back() << " | " << meet << " / " << members.size()
         << " | " << as_strain << " / " << members.size() << " | " << (cfgs[c].sets.empty() ? std::to_string(pass) + " / " + std::to_string(members.size()) : std::string("—"))
         << " | " << plateau << " | " << yield << " | " << orders << " |\n";
    }
    md << "\n*With s_xx read as strain* is a measurement, not a criterion: along a particle path s changes by"
          " −(4/3)μ d ln ρ (paper (3.26)), so an s_xx error of k·(2Y0/3) is the deviator of a density change of"
          " k·Y0/(2μ) relative (Y0/(2μ) ~ 1e-3 for these metals). Read that way, each plateau and yield miss is held to"
          " the plateau bound (the bound on ρ, itself a strain) and the orders are unchanged; the column counts the"
          " members that would then meet every criterion (harness/plateau.hpp, \"The same s_xx error as a strain\").\n"
          "\nThe shortfalls (the family file's `shortfalls`: measured, with their reasons) are the default scheme's; the"
          " other configurations are held to the criteria alone. Only the default's figures are at the finest N; the"
          " others stop one level short, where plateau errors are larger, so their counts against the finest-N criteria"
          " are lower bounds of what they would reach.\n\n";
    // The default's shortfalls, grouped by their diagnosis (the family file is their one home).
    if (!fam.shortfalls.empty()) md << "### The default's recorded shortfalls, by diagnosis\n\n" << shortfalls_markdown(fam) << "\n";
    // Maps: impact pairs x speeds, worst plateau error / yield deficit / s_xx order, per configuration.
    std::vector<std::string> pairs;
    for (const auto& mem : members)
      if (mem.klass == FamilyClass::impact) {
        const std::string p = mem.left + " → " + mem.right;
        if (std::find(pairs.begin(), pairs.end(), p) == pairs.end()) pairs.push_back(p);
      }
    for (std::size_t c = 0; c < cfgs.size(); ++c) {
      md << "### Impacts, " << cfgs[c].label << "\n\nEach cell: worst plateau error / yield deficit / fitted s_xx order"
            " (— : the member was left out: a constant state narrower than the family's minimum).\n\n| pair |";
      for (const auto& sp : fam.impact_speeds) md << " " << sp << " |";
      md << "\n|---|";
      for (std::size_t k = 0; k < fam.impact_speeds.size(); ++k) md << "---|";
      md << "\n";
      for (const auto& p : pairs) {
        md << "| " << p << " |";
        for (const auto& sp : fam.impact_speeds) {
          const auto it = std::find_if(members.begin(), members.end(), [&](const FamilyMember& mem) {
            return mem.klass == FamilyClass::impact && mem.left + " → " + mem.right == p && mem.speed == sp;
          });
          if (it == members.end()) {
            md << " — |";
            continue;
          }
          const MemberCheck& x = checks[c][static_cast<std::size_t>(it - members.begin())];
          if (!x.study) {
            md << " failed |";
            continue;
          }
          const bool ok = x.passed();
          md << " " << (ok ? "" : "**") << sci(x.worst_plateau, 1) << " / " << sci(x.worst_yield_deficit, 1) << " / "
             << fix(x.order_s_xx) << (ok ? "" : "**") << " |";
        }
        md << "\n";
      }
      md << "\n";
    }
    md << "### Every member, " << cfgs[0].label << "\n\n" << family_markdown(checks[0]) << "\n";
    md << "### Every member, " << cfgs[1].label << "\n\n" << family_markdown(checks[1]) << "\n";
    // The deep tier: the default on its named members past the full tier's finest N.
    std::vector<MemberCheck> deep_checks;
    if (const FamilyTier* d = fam.find_tier("deep")) {
      const std::vector<FamilyMember> deep_members = tier_members(members, *d);
      deep_checks.resize(deep_members.size());
      Progress deep_bar("ep1d report: family " + fam.name + ", deep tier", deep_members.size() * d->cells.size());
      std::vector<std::function<void()>> deep_jobs;
      for (std::size_t k = 0; k < deep_members.size(); ++k)
        deep_jobs.emplace_back([&, k] {
          deep_checks[k] = check_member(deep_members[k], fam, *d, {}, {}, 1);
          std::lock_guard<std::mutex> lock(m);
          deep_bar.advance(d->cells.size());
        });
      run_parallel(deep_jobs, spec.threads);
      deep_bar.finish();
      md << "### The deep tier, " << cfgs[0].label << "\n\nThe family's `deep` members on N = ";
      for (std::size_t k = 0; k < d->cells.size(); ++k) md << (k ? ", " : "") << d->cells[k];
      md << ", past the full tier's finest N: a defect that sets in after a fixed number of cells of shock travel (a"
            " plateau that falls to N = " << full.cells.back() << " and rises after) shows only here. Worst plateau error"
            " of the member at each N:\n\n| member |";
      for (std::size_t n : d->cells) md << " N = " << n << " |";
      md << " result |\n|---|";
      for (std::size_t k = 0; k < d->cells.size(); ++k) md << "---:|";
      md << "---|\n";
      for (const MemberCheck& x : deep_checks) {
        md << "| " << x.member << " |";
        for (std::size_t l = 0; l < d->cells.size(); ++l) {
          double worst = 0.0;
          if (x.study)
            for (const PlateauStudy& p : x.study->plateaus)
              if (l < p.levels.size()) worst = std::max(worst, p.levels[l].worst());
          md << " " << (x.study ? sci(worst, 1) : std::string("failed")) << " |";
        }
        md << " " << (x.passed() ? "pass" : "**fail**") << " |\n";
      }
      md << "\n";
    }
    io::OrderedJson j{{"family", fam.name}, {"seed", fam.seed}};
    const auto summaries = [](const std::vector<MemberCheck>& cs) {
      io::OrderedJson list = io::OrderedJson::array();
      for (const auto& x : cs) {
        io::OrderedJson e = to_json(x);
        e.erase("study");  // the per-member studies are in the slow tests' output, not the report's
        list.push_back(e);
      }
      return list;
    };
    if (!deep_checks.empty()) j["deep tier, " + cfgs[0].label] = summaries(deep_checks);
    for (std::size_t c = 0; c < cfgs.size(); ++c) j[cfgs[c].label] = summaries(checks[c]);
    all.push_back(j);
  }
  write(data / "families.json", io::OrderedJson{{"families", all}}.dump(1));  // a table's data: no "kind", no figure
  return md.str();
}

}  // namespace

std::vector<std::string> write_reports(const ReportSpec& spec) {
  const fs::path out(spec.out_dir), data = out / "data";
  // The callgrind counts are read (and checked) before anything is written, and copied verbatim.
  std::optional<std::string> callgrind;
  if (!spec.callgrind.empty()) {
    if (!io::read_json_file(spec.callgrind).contains("points"))
      throw InputError(spec.callgrind, "not callgrind counts: no \"points\" (ctest/callgrind-cell-step.sh writes them)");
    std::ifstream in(spec.callgrind, std::ios::binary);
    callgrind = std::string(std::istreambuf_iterator<char>(in), {});
  }
  fs::create_directories(data);
  const auto& prov = provenance();
  const std::string stamp = "Generated by `ep1d report` from commit `" + prov.git_sha + "`" +
                            (prov.git_dirty ? " (with uncommitted changes)" : "") + ", " + prov.compiler + ", " +
                            prov.build_type + " build. Scenes: `" + spec.scenes_dir + "/*.json`.\n\n";
  std::vector<std::string> headline;
  const SceneCard accuracy_card = load_scene_card(spec.scenes_dir, "accuracy");
  if (!accuracy_card.published)
    throw InputError(scene_card_path(spec.scenes_dir, "accuracy"), "the accuracy scene's card has no published table");

  // 1. Accuracy (Table 5.1).
  progress("accuracy ladders (Table 5.1)");
  struct AccStudy {
    std::string label;
    StudySpec spec;
    StudyResult result;
  };
  // The accuracy card's ladders and the variants' overrides; the paper's normalisation, one thread each.
  // Every variant but the default runs without the flattening at strong shocks, as the suite's
  // accuracy ladders do (verification/suites/harness/CMakeLists.txt): it also flattens this scene's
  // wave at N = 50 (solver/MODEL.md 4.1), which would mix a first-order coarsest level into the
  // orders of the choice a row names. The default's rows keep it.
  const auto acc_study = [&](std::string label, std::string_view ladder, std::string_view variant) {
    StudySpec st = card_study(spec.scenes_dir, spec.golden_dir, accuracy_card, accuracy_card.ladder(ladder), variant);
    const bool names_flattening = std::ranges::any_of(st.sets, [](const std::string& s) { return s.starts_with("scheme.flattening="); });
    if (variant != "default" && !names_flattening) st.sets.emplace_back("scheme.flattening=none");
    st.normalisation = Normalisation::paper;
    st.threads = 1;
    return AccStudy{std::move(label), std::move(st), {}};
  };
  std::vector<AccStudy> acc = {
      acc_study("primitive, liu weights, ref N=2000", "table", "mhllcep-primitive-liu"),
      acc_study("characteristic, liu weights (the paper's configuration), ref N=2000", "table", "mhllcep-liu"),
      acc_study("characteristic, z4 weights, ref N=2000", "table", "mhllcep-z4"),
      acc_study("primitive, liu weights, ref N=8000", "table-8000", "mhllcep-primitive-liu"),
      acc_study("characteristic, z-hybrid weights (the default), ref N=2000", "table", "default"),
      acc_study("characteristic, z-squared weights, ref N=2000", "table", "mhllcep-z-squared"),
  };

  // 1b. Every field to N = 1600 against an integer-ratio reference (N = 6400), with the reference's
  // own error estimated from the two finest levels.
  std::vector<AccStudy> smooth = {
      acc_study("characteristic, liu weights (the paper's weights), cell-width coefficients, average-rate", "smooth-1600", "mhllcep-liu"),
      acc_study("characteristic, z4 weights", "smooth-1600", "mhllcep-z4"),
      acc_study("the paper's scheme as printed: liu weights, uniform-mesh coefficients, rate form (4.15)", "smooth-1600", "paper"),
      acc_study("primitive variables (p of a cell the average of p), z4 weights", "smooth-1600", "mhllcep-primitive-z4"),
      acc_study("primitive-eos (p of a cell the EOS of its averages), z4 weights", "smooth-1600", "mhllcep-primitive-eos-z4"),
      acc_study("the default (z-hybrid weights)", "smooth-1600", "default"),
      acc_study("characteristic, z-squared weights", "smooth-1600", "mhllcep-z-squared"),
  };

  // 2. Scheme-level studies: every scene whose card puts it in the scheme-level section, on its
  // card's ladder against the ladder's reference (exact, or an approved golden: Wilkins to 5 us
  // against its fine-mesh reference golden, skipped when that golden is missing), in card rank.
  std::vector<SceneCard> report_cards;
  for (auto& c : load_scene_cards(spec.scenes_dir))
    if (c.report) report_cards.push_back(std::move(c));
  std::ranges::stable_sort(report_cards, {}, [](const SceneCard& c) { return c.report.value().rank; });
  std::vector<SceneStudy> studies;
  std::vector<StudySpec> specs;
  std::vector<std::string> profile_scenes;  // 3. profiles at N = 400 for both solvers (WENO3), every scene
  std::map<std::string, const SceneCard*> card_of;
  for (const auto& card : report_cards) {
    if (!card.report->covers("scheme-level")) continue;
    const Ladder& ladder = card.ladder(card.report->ladder);
    bool have_reference = true;
    for (std::string_view v : kSceneLevelVariants) {
      StudySpec st = card_study(spec.scenes_dir, spec.golden_dir, card, ladder, v);
      st.normalisation = Normalisation::absolute;
      st.threads = 1;
      if (st.reference == ReferenceKind::file && !fs::exists(st.reference_file)) {
        have_reference = false;
        break;
      }
      studies.push_back({card.scene, std::string(v), std::string(find_variant(v, "variant").label), {}});
      specs.push_back(std::move(st));
    }
    if (!have_reference) continue;
    profile_scenes.push_back(card.scene);
    card_of[card.scene] = &card;
  }
  std::map<std::pair<std::string, std::string>, scheme::RunResult> profile_runs;
  std::mutex profile_mutex;

  std::vector<std::function<void()>> jobs;
  for (auto& a : smooth) jobs.emplace_back([&a] { a.result = run_study(a.spec); });  // the longest first
  for (auto& a : acc) jobs.emplace_back([&a] { a.result = run_study(a.spec); });
  for (std::size_t k = 0; k < studies.size(); ++k) jobs.emplace_back([&, k] { studies[k].result = run_study(specs[k]); });
  for (const auto& scene : profile_scenes)
    for (const char* solver : {"mhllcep", "hllce"})
      jobs.emplace_back([&, scene, solver] {
        const auto sc = io::load_scene(io::RunRequest{(fs::path(spec.scenes_dir) / (scene + ".json")).string(),
                                                      variant_sets(solver, "variant"), 400});
        scheme::RunResult r = scheme::run(sc);
        std::lock_guard<std::mutex> lock(profile_mutex);
        profile_runs.emplace(std::make_pair(scene, std::string(solver)), std::move(r));
      });
  progress(std::to_string(jobs.size()) + " independent runs and studies on " + std::to_string(spec.threads) + " threads");
  // The most expensive first (the N = 6400 and N = 8000 accuracy references), so they do not start last.
  std::swap(jobs[smooth.size()], jobs[smooth.size() + 3]);  // (each job writes its own result: only the start order changes)
  run_parallel(jobs, spec.threads);

  // ---- accuracy.md ----
  {
    std::ostringstream md;
    md << "# Accuracy: Table 5.1 side by side\n\n" << stamp
       << "Scene `accuracy.json` (paper 5.1): smooth periodic copper, t = 1e-4 s. Errors in the paper's normalisation"
          " (MODEL.md section 2 item 9): ρ errors / ρ0, s_xx errors / max|s_xx,ref|, L1 = mean over cells, L∞ = max."
          " The reference is the same scheme on a fine mesh, projected in the mass coordinate. Primitive-variable"
          " WENO3 (liu weights) is the configuration that reproduces the paper's table (MODEL.md 2.9); the paper's own"
          " configuration, characteristic variables (paper 4.1.1) with the liu weights, is shown too, with ep1d's"
          " four-point weights (`scheme.weights=z4`: third order here, but ringing behind strong plastic shocks:"
          " families.md), with the `z-squared` weights (one-sided through strong shocks, but SECOND order on this"
          " smooth problem, with errors 100-200 times z4's at N = 400-800), and with the default weights (`z-hybrid`:"
          " z4 where no stencil crosses a strong jump, so z4's errors here; half z4's and half z-squared's factors in a"
          " material with a strong jump). All"
          " with the default cell-width coefficients and average-rate stress update (solver/CONVENTIONS.md); the"
          " paper's scheme as printed is in the section below.\n\n";
    // The paper's figures: the accuracy scene's card (verification/scenes/cards/accuracy.json).
    const PublishedTable& paper = *accuracy_card.published;
    const Field fields[2] = {Field::rho, Field::s_xx};
    for (const auto& a : acc) {
      md << "## " << a.label << "\n\n| field | N | paper L1 | ours L1 | paper order | ours order | paper L∞ | ours L∞ |"
                                 " paper order | ours order |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
      for (int f = 0; f < 2; ++f) {
        const auto& fe = a.result.fields[static_cast<std::size_t>(fields[f])];
        std::vector<double> l1, linf;
        for (const auto& n : fe.norms) {
          l1.push_back(n.L1);
          linf.push_back(n.Linf);
        }
        const auto o1 = pairwise_orders(l1, a.result.h), oi = pairwise_orders(linf, a.result.h);
        const PublishedField& pf = paper.at(fields[f]);
        for (std::size_t k = 0; k < l1.size(); ++k) {
          const auto lv = paper.find_level(a.result.cells[k]);
          const auto paper_value = [&](const std::vector<double>& e) { return lv ? sci(e[*lv]) : std::string("—"); };
          const auto paper_order = [&](const std::vector<double>& e) {
            if (!lv || *lv == 0) return std::string("—");
            return fix(std::log(e[*lv - 1] / e[*lv]) /
                       std::log(double(paper.cells[*lv]) / double(paper.cells[*lv - 1])));
          };
          md << "| " << (k == 0 ? name_of(fields[f]) : "") << " | " << a.result.cells[k] << " | "
             << paper_value(pf.L1) << " | " << sci(l1[k]) << " | " << paper_order(pf.L1) << " | "
             << (k ? fix(o1[k - 1]) : "—") << " | " << paper_value(pf.Linf) << " | " << sci(linf[k])
             << " | " << paper_order(pf.Linf) << " | " << (k ? fix(oi[k - 1]) : "—") << " |\n";
        }
      }
      md << "\n";
    }
    md << "![convergence](accuracy.png)\n\nThe dashed line is a third-order guide. The paper's orders are computed"
          " from its printed errors.\n\n";
    md << "# Every field to N = 1600\n\nρ, u, p and s_xx against the same scheme at N = 6400 (an integer ratio, 4 from"
          " the finest level). The reference's own error is estimated from the two finest levels as"
          " e(1600) / 4^p, p their observed L1 order (Richardson): the share of the finest level's error that is the"
          " reference's. solver/CONVENTIONS.md explains the cell-width coefficients and the average-rate stress"
          " update; `ep1d list` states each choice's order on this problem.\n\n";
    for (const auto& a : smooth) {
      md << "## " << a.label << "\n\n| field | N | L1 | L1 order | L∞ | L∞ order |\n|---|---:|---:|---:|---:|---:|\n";
      std::string ref_note;
      for (Field f : {Field::rho, Field::u, Field::p, Field::s_xx}) {
        const auto& fe = a.result.fields[static_cast<std::size_t>(f)];
        std::vector<double> l1, linf;
        for (const auto& n : fe.norms) {
          l1.push_back(n.L1);
          linf.push_back(n.Linf);
        }
        const auto o1 = pairwise_orders(l1, a.result.h), oi = pairwise_orders(linf, a.result.h);
        for (std::size_t k = 0; k < l1.size(); ++k)
          md << "| " << (k == 0 ? name_of(f) : "") << " | " << a.result.cells[k] << " | " << sci(l1[k]) << " | "
             << (k ? fix(o1[k - 1]) : "—") << " | " << sci(linf[k]) << " | " << (k ? fix(oi[k - 1]) : "—") << " |\n";
        if (!o1.empty() && o1.back() > 0.0) {
          const double share = std::pow(double(a.spec.reference_cells) / double(a.result.cells.back()), -o1.back());
          ref_note += std::string(ref_note.empty() ? "" : ", ") + std::string(name_of(f)) + " " + sci(share * l1.back()) + " (" +
                      fix(100.0 * share, 1) + " %)";
        }
      }
      md << "\nReference error estimate at N = 1600 (L1): " << ref_note << ".\n\n";
    }
    write(out / "accuracy.md", md.str());
    io::OrderedJson plot{{"kind", "convergence"}, {"title", "Table 5.1: L1 errors (paper normalisation)"},
                         {"fields", {"rho", "s_xx"}}, {"norm", "L1"}, {"guide_order", 3}, {"studies", io::OrderedJson::array()}};
    for (const auto& a : acc) plot["studies"].push_back(study_json(a.result, a.label));
    write(data / "accuracy.json", plot.dump(1));
    const auto& p = acc[0].result;  // primitive vs 2000
    const auto orders = [&](Field f) {
      std::vector<double> l1;
      for (std::size_t k = 0; k < 4; ++k) l1.push_back(field_l1(p, f, k));
      std::string o;
      for (double x : pairwise_orders(l1, std::vector<double>(p.h.begin(), p.h.begin() + 4))) o += (o.empty() ? "" : ", ") + fix(x);
      return o;
    };
    const auto paper_orders = [&](Field field) {
      const auto& e = paper.at(field).L1;
      std::vector<double> h;
      for (std::size_t n : paper.cells) h.push_back(1.0 / double(n));
      std::string o;
      for (double x : pairwise_orders(e, h)) o += (o.empty() ? "" : ", ") + fix(x);
      return o;
    };
    const std::size_t at400 = paper.level(400);
    headline.push_back("Table 5.1 (primitive WENO3, ref N = 2000): L1 at N = 400 ρ " + sci(field_l1(p, Field::rho, 3)) +
                       " (paper " + sci(paper.at(Field::rho).L1[at400]) + "), s_xx " + sci(field_l1(p, Field::s_xx, 3)) +
                       " (paper " + sci(paper.at(Field::s_xx).L1[at400]) + "); L1 orders ρ " + orders(Field::rho) + " (paper " +
                       paper_orders(Field::rho) + "), s_xx " + orders(Field::s_xx) + " (paper " + paper_orders(Field::s_xx) + ").");
  }

  // ---- mhllcep-vs-hllce.md ----
  {
    std::ostringstream md;
    md << "# MHLLCEP against HLLCE\n\n" << stamp;
    riemann_section(spec, md, headline);
    md << "## Scheme level\n\nEvery Riemann-type scene against its exact solution (`ep1d exact`, sampled at the"
          " Eulerian cell centres); Wilkins to 5 µs against its fine-mesh reference golden (N = 8000). L1 = Σ|q − q_ref| dx"
          " (SI units ×m). Profiles at N = 400, WENO3.\n\n";
    for (const auto& scene : profile_scenes) {
      md << "### " << scene << "\n\n| configuration | N | L1 ρ | L1 u | L1 p | L1 s_xx | order u |\n|---|---:|---:|---:|---:|---:|---:|\n";
      for (const auto& s : studies) {
        if (s.scene != scene) continue;
        const auto& r = s.result;
        std::vector<double> lu;
        for (std::size_t k = 0; k < r.cells.size(); ++k) lu.push_back(field_l1(r, Field::u, k));
        const auto ou = pairwise_orders(lu, r.h);
        for (std::size_t k = 0; k < r.cells.size(); ++k)
          md << "| " << (k == 0 ? s.config : "") << " | " << r.cells[k] << " | " << sci(field_l1(r, Field::rho, k)) << " | "
             << sci(field_l1(r, Field::u, k)) << " | " << sci(field_l1(r, Field::p, k)) << " | "
             << sci(field_l1(r, Field::s_xx, k)) << " | " << (k ? fix(ou[k - 1]) : "—") << " |\n";
      }
      const auto& rm = profile_runs.at({scene, "mhllcep"});
      const auto& rh = profile_runs.at({scene, "hllce"});
      const bool multi = std::adjacent_find(rm.cells.material.begin(), rm.cells.material.end(), std::not_equal_to<>()) != rm.cells.material.end();
      if (multi) {
        md << "\nσ jump between the two cells at the interface, N = 400: MHLLCEP " << sci(interface_sigma_jump(rm))
           << " Pa, HLLCE " << sci(interface_sigma_jump(rh)) << " Pa (exact: 0).\n";
        if (scene == "impact-plastic")
          headline.push_back("impact-plastic (N = 400): σ jump at the Cu/Al interface MHLLCEP " + sci(interface_sigma_jump(rm)) +
                             " Pa, HLLCE " + sci(interface_sigma_jump(rh)) + " Pa.");
      }
      // Profile data (reference: exact on a fine sampling, or the reference golden).
      io::OrderedJson plot{{"kind", "profiles"}, {"title", scene + ": N = 400, WENO3"},
                           {"fields", {"rho", "u", "p", "s_xx", "sigma"}}, {"runs", io::OrderedJson::array()}};
      plot["runs"].push_back(profile_json(profile_of(rm), "MHLLCEP"));
      plot["runs"].push_back(profile_json(profile_of(rh), "HLLCE"));
      const scheme::Scene sc = io::load_scene(io::RunRequest{(fs::path(spec.scenes_dir) / (scene + ".json")).string(), {}, 0});
      const double length = sc.layers.back().x1 - sc.layers.front().x0;
      double zoom_center = 0.0;
      const CardReference& reference = card_of.at(scene)->ladder(card_of.at(scene)->report->ladder).reference;
      if (reference.kind == ReferenceKind::file) {
        const std::string ref_file = (fs::path(spec.golden_dir) / scene / (reference.golden + ".json")).string();
        const Profile ref = profile_of(io::read_json_file(ref_file), ref_file);
        plot["reference"] = profile_json(ref, std::string(find_variant(reference.golden, "variant").label));
        const scheme::Scene s400 = io::load_scene(io::RunRequest{(fs::path(spec.scenes_dir) / (scene + ".json")).string(), {}, 400});
        zoom_center = rm.node_x[s400.layers.front().cells];  // the first interface (Wilkins: flyer / target)
      } else {
        const ExactReference ex = exact_reference(sc);
        Profile fine;
        const double x0 = rm.node_x.front(), x1 = rm.node_x.back();
        for (int i = 0; i < 4000; ++i) fine.x.push_back(x0 + (x1 - x0) * (i + 0.5) / 4000.0);
        fine.dx.assign(fine.x.size(), (x1 - x0) / 4000.0);
        fine.mass.assign(fine.x.size(), 0.0);
        plot["reference"] = profile_json(sample_exact(ex, fine, rm.t), "exact");
        zoom_center = multi ? ex.x_event + ex.solution.u_star * rm.t
                            : ex.x_event + rm.t * ex.solution.waves().back().head;
      }
      plot["zoom"] = {zoom_center - length / 20, zoom_center + length / 20};
      write(data / ("profiles-" + scene + ".json"), plot.dump());
      md << "\n![" << scene << "](profiles-" << scene << ".png)\n\n";
    }
    // Observed orders at the fronts against the acceptance band of each scene's card (orders.acceptance).
    const SceneCard* band_card = nullptr;
    for (const auto& scene : profile_scenes)
      if (!band_card && card_of.at(scene)->acceptance) band_card = card_of.at(scene);
    std::string band_range = "—", band_levels = "", band_text = "stated by no card";
    if (band_card) {
      const Ladder& l = band_card->ladder(band_card->acceptance->ladder);
      const char* words[] = {"", "one", "two", "three", "four", "five", "six", "seven", "eight"};
      band_range = "N = " + std::to_string(l.cells.front()) + " ... " + std::to_string(l.cells.back());
      band_levels = l.cells.size() < std::size(words) ? std::string(words[l.cells.size()]) : std::to_string(l.cells.size());
      band_text.clear();
      auto mins = band_card->acceptance->min_order;  // the highest order first: "0.8 for weno3 and 0.4 for first-order"
      std::stable_sort(mins.begin(), mins.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      for (std::size_t i = 0; i < mins.size(); ++i)
        band_text += (i == 0 ? "" : i + 1 == mins.size() ? " and " : ", ") + fix(mins[i].second, 1) + " for " +
                     std::string(name_of(mins[i].first));
    }
    md << "## Observed orders (fitted L1, " << band_range << ")\n\nLeast-squares slope of log L1 against log h over"
          " the " << band_levels << " levels, per field; the acceptance band (the scene cards' `orders.acceptance`) is "
       << band_text << ". The paper's"
          " weights (`liu`, absolute eps = 1e-6) leave the weak elastic fronts, whose characteristic amplitudes are"
          " ~1e-3, nearly unlimited; `z4` (reconstruction.hpp) limits them at any amplitude and keeps Table 5.1."
          " impact-plastic's coarse levels are pre-asymptotic (copper's precursor and plastic shock are 3 cells"
          " apart at N = 100); its card's order bands (checked by verification/suites/scheme/convergence_test.cpp) hold"
          " it over N = 200 ... 1600 as well."
          " HLLCE does not converge on the plastic Cu/Al impacts at all: its σ* jumps at the contact (the defect"
          " MHLLCEP removes; the σ jumps above).\n\n"
          "| scene | configuration | ρ | u | p | s_xx | band |\n|---|---|---:|---:|---:|---:|---|\n";
    for (const auto& s : studies) {
      const auto& acceptance = card_of.at(s.scene)->acceptance;
      if (!acceptance) continue;  // no acceptance band on the card (Wilkins against its reference golden)
      const auto& r = s.result;
      const std::optional<double> required = acceptance->for_reconstruction(
          parse_choice<Reconstruction>(r.options.at("reconstruction").get<std::string>(), "options.reconstruction"));
      double worst = INFINITY;
      md << "| " << s.scene << " | " << s.config;
      for (Field f : {Field::rho, Field::u, Field::p, Field::s_xx}) {
        std::vector<double> e;
        for (std::size_t k = 0; k < r.cells.size(); ++k) e.push_back(field_l1(r, f, k));
        const double o = fit_power_law(e, r.h).order;
        worst = std::fmin(worst, o);
        md << " | " << fix(o);
      }
      md << " | " << (!required ? std::string("—") : worst >= *required ? "met" : "below " + fix(*required, 1)) << " |\n";
    }
    md << "\n";
    const auto find = [&](const std::string& scene, const std::string& variant) -> const StudyResult& {
      for (const auto& s : studies)
        if (s.scene == scene && s.variant == variant) return s.result;
      throw std::logic_error("no study " + scene + " " + variant);
    };
    authors_section(spec, report_cards, md, headline);
    // The headline: the piston's L1 errors at N = 400.
    if (card_of.count("piston")) {
      const auto& pm = find("piston", "mhllcep");
      const std::size_t at400 = static_cast<std::size_t>(std::find(pm.cells.begin(), pm.cells.end(), 400) - pm.cells.begin());
      if (at400 < pm.cells.size())
        headline.push_back("piston N = 400 (MHLLCEP, WENO3) vs exact: L1(u) " + sci(field_l1(pm, Field::u, at400)) +
                           " m²/s, L1(p) " + sci(field_l1(pm, Field::p, at400)) + " Pa·m.");
    }
    write(out / "mhllcep-vs-hllce.md", md.str());

    // ---- work-precision.md ----
    std::ostringstream wp;
    wp << "# Work against precision\n\n" << stamp
       << "L1 error of u (of ρ for the accuracy scene) against the run's wall time (one thread; two runs in parallel on"
          " two cores, so the times are comparable with each other, not with an idle machine). Timings vary between"
          " runs; everything else in this file is reproducible.\n\n";
    io::OrderedJson wpd{{"kind", "work-precision"}, {"title", "L1 error against CPU time"}, {"points", io::OrderedJson::array()},
                        {"error_label", "L1 error (u: m²/s; accuracy: ρ, paper normalisation)"}};
    std::vector<std::string> wp_scenes;  // the cards with the work-precision section, in rank
    for (const auto& c : report_cards)
      if (c.report->covers("work-precision")) wp_scenes.push_back(c.scene);
    for (const auto& scene : wp_scenes) {
      bool any = false;
      for (const auto& s : studies) any = any || s.scene == scene;
      if (!any) continue;
      wp << "## " << scene << "\n\n| configuration | N | L1 u | time (s) | ns per cell-step |\n|---|---:|---:|---:|---:|\n";
      double target = NAN;
      for (const auto& s : studies) {
        if (s.scene != scene) continue;
        const auto& r = s.result;
        if (s.variant == "mhllcep") target = field_l1(r, Field::u, 2);
        for (std::size_t k = 0; k < r.cells.size(); ++k) {
          wp << "| " << (k == 0 ? s.config : "") << " | " << r.cells[k] << " | " << sci(field_l1(r, Field::u, k)) << " | "
             << sci(r.wall_s[k]) << " | " << fix(r.ns_per_cell_step[k], 0) << " |\n";
          wpd["points"].push_back({{"series", scene + ": " + s.config}, {"label", std::to_string(r.cells[k])},
                                   {"cpu_s", r.wall_s[k]}, {"error", field_l1(r, Field::u, k)}});
        }
      }
      // Efficiency: time each configuration needs for the target error (log-log interpolation).
      wp << "\nTime to reach L1(u) = " << sci(target) << " (MHLLCEP WENO3 at N = 400), interpolated in log-log:\n\n"
            "| configuration | time (s) |\n|---|---:|\n";
      std::string best;
      double best_t = INFINITY;
      for (const auto& s : studies) {
        if (s.scene != scene) continue;
        const auto& r = s.result;
        double t_need = NAN;
        for (std::size_t k = 0; k + 1 < r.cells.size(); ++k) {
          const double e0 = field_l1(r, Field::u, k), e1 = field_l1(r, Field::u, k + 1);
          if ((e0 - target) * (e1 - target) <= 0.0 && e0 != e1) {
            const double a = std::log(target / e0) / std::log(e1 / e0);
            t_need = std::exp(std::log(r.wall_s[k]) + a * (std::log(r.wall_s[k + 1]) - std::log(r.wall_s[k])));
            break;
          }
        }
        wp << "| " << s.config << " | " << (std::isfinite(t_need) ? sci(t_need) : "not reached by N = " + std::to_string(r.cells.back())) << " |\n";
        if (std::isfinite(t_need) && t_need < best_t) {
          best_t = t_need;
          best = s.config;
        }
      }
      wp << "\nCheapest for this target: **" << (best.empty() ? "—" : best) << "**.\n\n";
    }
    for (const auto& a : acc) {
      if (a.spec.reference_cells != 2000) continue;
      for (std::size_t k = 0; k < a.result.cells.size(); ++k)
        wpd["points"].push_back({{"series", "accuracy: " + a.label}, {"label", std::to_string(a.result.cells[k])},
                                 {"cpu_s", a.result.wall_s[k]}, {"error", field_l1(a.result, Field::rho, k)}});
    }
    wp << "![work-precision](work-precision.png)\n";
    write(out / "work-precision.md", wp.str());
    write(data / "work-precision.json", wpd.dump(1));
  }

  // ---- stability.md (harness/stability.hpp: the hard scenes) ----
  progress("hard scenes (stability.md)");
  write(out / "stability.md", "# Stability: the hard scenes\n\n" + stamp + stability_report(spec.scenes_dir, spec.threads));

  // ---- performance.md: ep1d bench --quick, plus data/callgrind.json when present ----
  progress("performance figures (ep1d bench --quick, one thread)");
  const BenchResult bench = run_bench(BenchSpec{true, spec.scenes_dir});
  if (callgrind) write(data / "callgrind.json", *callgrind);
  write(data / "performance.json", to_json(bench).dump(1));
  write(out / "performance.md", performance_report(bench, (data / "callgrind.json").string()));

  // ---- families.md (harness/families.hpp: every family in verification/families) ----
  progress("scene families (families.md)");
  const std::string families_md = families_report(spec, stamp, data);
  write(out / "families.md", families_md);

  // ---- riemann-league.md (harness/riemann_checks.hpp): every built-in solver and the worked
  // external example through the Riemann protocol, side by side ----
  progress("Riemann league (riemann-league.md)");
  {
    std::vector<RiemannCard> cards;
    for (const SolverConfig& c : league_builtins()) {
      VerifyOptions o;
      o.claims = builtin_claims(c.solver, c.wave_speeds);
      cards.push_back(verify_riemann(*builtin_subject(c.solver, c.wave_speeds), o));
    }
    const fs::path example = fs::path(spec.scenes_dir).parent_path() / "examples" / "python-hll";
    if (fs::exists(example / "hll_riemann.py") && fs::exists("/usr/bin/python3")) {
      VerifyOptions o;
      const io::Json caps = io::read_json_file((example / "capabilities.json").string());
      for (const auto& c : caps.at("claims")) o.claims.push_back(c.get<std::string>());
      auto subject = command_subject("/usr/bin/python3 '" + (example / "hll_riemann.py").string() + "'", 120.0);
      cards.push_back(verify_riemann(*subject, o));
      cards.back().solver = "python-hll (external, verification/examples/python-hll)";
    }
    write(data / "riemann-league.json", league_json(cards).dump(1));
    write(out / "riemann-league.md", league_markdown(cards).insert(std::string("# Riemann solvers side by side\n\n").size(), stamp));
    for (const RiemannCard& c : cards)
      if (c.broken()) headline.push_back("Riemann league: a claimed check FAILS for " + c.solver);
    const auto impact_fast = [](const RiemannCard& c) {
      for (const auto& a : c.accuracy)
        if (a.label.find("800") != std::string::npos && a.label.find("1500") != std::string::npos) return a.sigma_median;
      return 0.0;
    };
    std::string line = "Riemann league: median σ* error against exact on impacts of 800–1500 m/s:";
    for (const RiemannCard& c : cards) line += " " + c.solver.substr(0, c.solver.find(" (external")) + " " + sci(impact_fast(c)) + ";";
    line.back() = '.';
    headline.push_back(line);
  }

  // ---- index.md ----
  std::ostringstream index;
  index << "# ep1d verification report\n\n" << stamp
        << "| report | contents |\n|---|---|\n"
        << "| [accuracy.md](accuracy.md) | Table 5.1 side by side, against N = 2000 and N = 8000; convergence plot |\n"
        << "| [mhllcep-vs-hllce.md](mhllcep-vs-hllce.md) | Riemann level (paper cases, error maps, invariants) and scheme"
           " level (every scene: L1 against N, profiles, the interface σ jump) |\n"
        << "| [work-precision.md](work-precision.md) | L1 error against time, efficiency tables |\n"
        << "| [stability.md](stability.md) | the hard scenes: outcome, min ρ, overshoot, error vs exact, conservation |\n"
        << "| [performance.md](performance.md) | ns per call and per cell-step, callgrind instructions, the authors' anchor |\n"
        << "| [families.md](families.md) | the scene families: plateau errors, yield deficits and orders over material pair x"
           " impact speed for the default, the paper's configuration and HLLCE |\n"
        << "| [riemann-league.md](riemann-league.md) | every Riemann solver (and the Python example, through the protocol):"
           " invariants held, σ* and u* errors against exact by problem class and impact speed, cost |\n";
  // mutants.md is verification/mutants/run_mutants.py's (a campaign of rebuilds, not part of this run):
  // linked when it sits beside this report.
  if (fs::exists(out / "mutants.md"))
    index << "| [mutants.md](mutants.md) | planted bugs in the physics and in the harness, and the correctness tests that kill"
             " each (written by `verification/mutants/run_mutants.py`, not by this command; its commit is its own) |\n";
  index << "\n## Headline figures\n\n";
  for (const auto& h : headline) index << "- " << h << "\n";
  index << "\nThe test suite (`ctest --preset release`) is the pass/fail record; this report shows the figures.\n";
  write(out / "index.md", index.str());

  // ---- plots ----
  if (fs::exists(spec.plot_script)) {
    progress("plots (" + spec.plot_script + ")");
    const std::string cmd = "/usr/bin/python3 '" + spec.plot_script + "' '" + out.string() + "'";
    if (std::system(cmd.c_str()) != 0) throw PhysicsError("the plot script failed: " + cmd);
  }
  return headline;
}

}  // namespace ep1d::harness
