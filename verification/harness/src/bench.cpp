// The headline performance figures (harness/bench.hpp): std::chrono, one thread, best and median.
#include "ep1d/harness/bench.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <tuple>
#include <time.h>

#include "ep1d/core/error.hpp"
#include "ep1d/core/suggest.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/harness/provenance.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/riemann/hllce.hpp"
#include "ep1d/riemann/mhllcep.hpp"
#include "ep1d/riemann/wave_speeds.hpp"
#include "ep1d/scheme/lagrangian.hpp"
#include "ep1d/scheme/reconstruction.hpp"

namespace ep1d::harness {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// ---- Keeping the optimiser honest (as benchmark::DoNotOptimize / ClobberMemory) ------------------
/// The compiler must assume v was read and written: inputs are reloaded every iteration, so a call
/// with loop-invariant arguments is not hoisted out of the loop.
template <class T>
inline void clobber(T& v) noexcept {
  asm volatile("" : "+m"(v) : : "memory");
}
/// The compiler must assume v is used: its computation is not removed. "r,m" lets a double stay in a
/// register: with "m" alone, keep(res.u_star) would take the address of the whole RiemannResult and
/// force every diagnostic field to be computed (measured: +20 to +30 ns per MHLLCEP call), which
/// the scheme's face loop never does.
template <class T>
inline void keep(const T& v) noexcept {
  asm volatile("" : : "r,m"(v) : "memory");
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// CPU time of the calling thread: unlike wall time, not inflated while the scheduler runs the
/// other developers' processes on this shared machine (load average ~5 on 2 cores).
double thread_cpu_s() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// Thread CPU and wall time since construction.
struct Stopwatch {
  Clock::time_point wall0 = Clock::now();
  double cpu0 = thread_cpu_s();
  [[nodiscard]] double cpu_s() const noexcept { return thread_cpu_s() - cpu0; }
  [[nodiscard]] double wall_s() const noexcept { return seconds_since(wall0); }
};

std::pair<double, double> best_median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return {v.front(), n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2])};
}

Timing summarise(const std::vector<double>& cpu_ns, const std::vector<double>& wall_ns, double units_per_rep) {
  Timing t;
  t.repetitions = cpu_ns.size();
  t.units_per_rep = units_per_rep;
  std::tie(t.best_ns, t.median_ns) = best_median(cpu_ns);
  std::tie(t.wall_best_ns, t.wall_median_ns) = best_median(wall_ns);
  return t;
}

/// body(n) performs n calls (each `units` units of work). Calibrates n so one repetition lasts about
/// target_s (the calibration runs are the warm-up), then times `reps` repetitions.
template <class Body>
Timing time_calls(Body&& body, double target_s, int reps, double units = 1.0) {
  std::size_t n = 1;
  for (;;) {
    const Stopwatch sw;
    body(n);
    const double dt = sw.cpu_s();
    if (dt >= 0.25 * target_s || n >= (std::size_t{1} << 28)) {
      n = std::max<std::size_t>(1, static_cast<std::size_t>(double(n) * target_s / std::max(dt, 1e-9)));
      break;
    }
    n *= 4;
  }
  std::vector<double> cpu, wall;
  for (int k = 0; k < reps; ++k) {
    const Stopwatch sw;
    body(n);
    cpu.push_back(sw.cpu_s() * 1e9 / (double(n) * units));
    wall.push_back(sw.wall_s() * 1e9 / (double(n) * units));
  }
  return summarise(cpu, wall, double(n) * units);
}

// ---- Scheme windows ----------------------------------------------------------------------------

struct Window {
  double cpu_s = 0.0, wall_s = 0.0;
  std::size_t steps = 0;
};

/// The step loop of scheme::run (stable_dt + step, last step shortened to land on t_stop), timed.
Window run_window(scheme::LagrangianScheme& s, double t_stop) {
  const Stopwatch sw;
  double t = 0.0;
  std::size_t steps = 0;
  while (t < t_stop) {
    double dt = s.stable_dt(steps, t);
    const bool last = t + dt >= t_stop;
    if (last) dt = t_stop - t;
    s.step(dt);
    t = last ? t_stop : t + dt;
    ++steps;
  }
  return {sw.cpu_s(), sw.wall_s(), steps};
}

/// Repetitions from a fresh scheme each (construction not timed): at least min_reps, more until
/// min_total_s of stepping; one untimed warm-up run first when a run is short.
SchemeFigure time_scheme(const scheme::Scene& scene, std::string_view scene_name, std::string_view variant,
                         bool full, int min_reps, double min_total_s) {
  const Options opts = bench_variant(variant);
  const double t_stop = full ? scene.t_end : scene.t_end / 16.0;
  SchemeFigure fig;
  fig.scene = std::string(scene_name);
  fig.variant = std::string(variant);
  fig.window = full ? "full" : "early";
  fig.cells = scene.total_cells();
  std::vector<double> cpu, wall;
  double total = 0.0;
  bool warmed = false;
  for (int k = 0; k < 2000; ++k) {
    scheme::LagrangianScheme s(scene, opts);
    const Window w = run_window(s, t_stop);
    if (!warmed && w.cpu_s < 0.5) {  // the first run of a short window warms caches and predictors
      warmed = true;
      continue;
    }
    fig.steps = w.steps;
    const double cell_steps = double(w.steps) * double(fig.cells);
    cpu.push_back(w.cpu_s * 1e9 / cell_steps);
    wall.push_back(w.wall_s * 1e9 / cell_steps);
    total += w.cpu_s;
    if (int(cpu.size()) >= min_reps && total >= min_total_s) break;
  }
  fig.timing = summarise(cpu, wall, double(fig.steps) * double(fig.cells));
  return fig;
}

void progress(const std::string& what) { std::cerr << "ep1d bench: " << what << "\n"; }

std::string fmt(double v, int digits = 1) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

constexpr std::array<std::string_view, 7> kSceneNames{"piston", "piston-elastic", "piston-hypo-elastic", "piston-fluid",
                                                      "piston-two-material", "impact-elastic", "impact-plastic"};
constexpr std::array<std::string_view, 7> kVariantNames{"paper",   "hllce",       "primitive",      "weno-js",
                                                        "weno-z", "first-order", "first-order-rk3"};
constexpr std::array<std::size_t, 5> kSweepCells{64, 200, 400, 1600, 6400};

// ---- Per-call groups -----------------------------------------------------------------------------

/// The kernel view of a material whose EOS type is known (instantiates one EOS type, not all three).
template <LinearEos E>
Medium<E> medium_of(const Material& m) {
  return Medium<E>{std::get<E>(m.eos), m.shear_modulus(), m.yield_strength(), m.has_strength()};
}

template <class Solver, WaveSpeeds S, LinearEos E>
Timing time_riemann(const RiemannBenchCase& c, double target_s, int reps) {
  // Fixed once, outside the loop, as the scheme's sweeps do: solver, strategy and EOS types are types.
  const Medium<E> ml0 = medium_of<E>(c.left_material), mr0 = medium_of<E>(c.right_material);
  return time_calls(
      [&](std::size_t n) {
        // Locals whose address never escapes (only l and r are clobbered): the materials stay in
        // registers across the barriers, as in the scheme's face loop.
        const Medium<E> ml = ml0, mr = mr0;
        const Solver solver{};
        State l = c.left, r = c.right;
        for (std::size_t k = 0; k < n; ++k) {
          clobber(l);
          clobber(r);
          const RiemannResult res = solver(l, r, ml, mr, WaveSpeedsTag<S>{});
          keep(res.u_star);
          keep(res.sigma_star);
        }
      },
      target_s, reps);
}

template <class Solver, WaveSpeeds S>
Timing time_riemann(const RiemannBenchCase& c, double target_s, int reps) {
  if (std::holds_alternative<IdealGas>(c.left_material.eos)) return time_riemann<Solver, S, IdealGas>(c, target_s, reps);
  return time_riemann<Solver, S, MieGruneisen>(c, target_s, reps);
}

template <class Solver>
void riemann_figures_of(BenchResult& out, const RiemannBenchCase& c, double target_s, int reps) {
  const auto add = [&](std::string_view ws, Timing t) {
    out.calls.push_back({"riemann", std::string(Solver::name) + "/" + std::string(ws) + "/" + c.name, c.description, t});
  };
  add("paper", time_riemann<Solver, WaveSpeeds::paper>(c, target_s, reps));
  add("plastic-aware", time_riemann<Solver, WaveSpeeds::plastic_aware>(c, target_s, reps));
  // exact-shock runs a full exact solve per call: a shorter repetition is plenty.
  add("exact-shock", time_riemann<Solver, WaveSpeeds::exact_shock>(c, 0.5 * target_s, reps));
}

void riemann_figures(BenchResult& out, double target_s, int reps) {
  for (const RiemannBenchCase& c : riemann_bench_cases()) {
    const bool mg = std::holds_alternative<MieGruneisen>(c.left_material.eos) &&
                    std::holds_alternative<MieGruneisen>(c.right_material.eos);
    const bool gas = std::holds_alternative<IdealGas>(c.left_material.eos) &&
                     std::holds_alternative<IdealGas>(c.right_material.eos);
    if (!mg && !gas) throw InputError("riemann_bench_cases", c.name + ": EOS pair not timed here");
    riemann_figures_of<MhllcepSolver>(out, c, target_s, reps);
    riemann_figures_of<HllceSolver>(out, c, target_s, reps);
  }
}

void exact_figures(BenchResult& out, double target_s, int reps) {
  struct ExactCase {
    std::string name, note;
    State l, r;
    Material ml, mr;
  };
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const Material gas{"ideal-gas", make_ideal_gas(1.4), Hydrodynamic{}};
  const std::vector<ExactCase> cases{
      {"shock-only/piston-cu", "copper 40 m/s onto copper at rest: precursor + plastic shock each side",
       {8930.0, 40.0, 1e5, 0.0}, {8930.0, 0.0, 1e5, 0.0}, cu, cu},
      {"shock-only/cu-al", "copper 60 m/s onto aluminium: impact-plastic's interface", {8930.0, 60.0, 1e-12, 0.0},
       {2785.0, 0.0, 1e-12, 0.0}, cu, al},
      {"fans/elastic-plastic-release", "copper at -40 and +40 m/s: elastic + plastic fans each side",
       {8930.0, -40.0, 1e5, 0.0}, {8930.0, 40.0, 1e5, 0.0}, cu, cu},
      {"fans/toro-123", "ideal gas, Toro's 123 problem: two rarefactions", {1.0, -2.0, 0.4, 0.0},
       {1.0, 2.0, 0.4, 0.0}, gas, gas},
  };
  for (const ExactCase& c : cases) {
    State l = c.l, r = c.r;
    CallFigure fig{"exact", c.name, c.note, {}};
    fig.timing = time_calls(
        [&](std::size_t n) {
          for (std::size_t k = 0; k < n; ++k) {
            clobber(l);
            const exact::ExactSolution s = exact::solve_exact(l, r, c.ml, c.mr);
            keep(s.sigma_star);
          }
        },
        target_s, reps);
    out.calls.push_back(std::move(fig));
  }
}

/// A piston-like profile of copper states (compressed, yielded behind the shock; at rest ahead).
std::vector<State> copper_profile(std::size_t n) {
  std::vector<State> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = double(i) / double(n);
    const double behind = x < 0.5 ? 1.0 : 0.0;
    w[i] = {8930.0 * (1.0 + 0.004 * behind + 1e-4 * std::sin(40.0 * x)), 20.0 * behind, 1e5 + 1.4e9 * behind,
            -6e7 * behind};
  }
  return w;
}

void eos_figures(BenchResult& out, double target_s, int reps) {
  constexpr std::size_t kBatch = 256;
  std::vector<double> rho(kBatch), e(kBatch), p(kBatch), s(kBatch);
  for (std::size_t i = 0; i < kBatch; ++i) {
    rho[i] = 8930.0 * (1.0 + 0.01 * double(i) / kBatch);
    e[i] = 100.0 + double(i);
    p[i] = 1e5 + 1e7 * double(i);
    s[i] = -1e6 * double(i % 7);
  }
  const Material& cu = builtin_material("copper");
  const Material gas{"ideal-gas", make_ideal_gas(1.4), Hydrodynamic{}};
  const auto batch = [&](const std::string& name, const std::string& note, auto&& one) {
    CallFigure fig{"eos", name, note, {}};
    fig.timing = time_calls(
        [&](std::size_t n) {
          for (std::size_t k = 0; k < n; ++k) {
            double acc = 0.0;
            for (std::size_t i = 0; i < kBatch; ++i) acc += one(i);
            keep(acc);
            clobber(rho);  // the batch is recomputed every repetition
          }
        },
        target_s, reps, double(kBatch));
    out.calls.push_back(std::move(fig));
  };
  for (const Material* mat : {&cu, &gas}) {
    const std::string eos = std::string(eos_type_name(mat->eos));
    with_medium(*mat, [&](const auto& m) {
      batch("pressure/" + eos, "p(rho, e), typed (as in the sweeps)",
            [&](std::size_t i) { return pressure(m.eos, rho[i], e[i]); });
      batch("internal_energy/" + eos, "e(rho, p), typed", [&](std::size_t i) { return internal_energy(m.eos, rho[i], p[i]); });
      batch("elastic_sound_speed2/" + eos, "c^2 (3.5), typed",
            [&](std::size_t i) { return elastic_sound_speed2(m, State{rho[i], 0.0, p[i], mat->has_strength() ? s[i] : 0.0}); });
    });
    batch("pressure-variant/" + eos, "p(rho, e) through the std::variant (a visit per call: not used in kernels)",
          [&](std::size_t i) { return pressure(mat->eos, rho[i], e[i]); });
  }
}

template <WenoWeights W>
void weno_figures(BenchResult& out, double target_s, int reps, const std::vector<double>& v,
                  const std::vector<scheme::Arr4>& v4) {
  const std::string wname(name_of(W));
  {
    CallFigure fig{"reconstruction", "weno3-scalar/" + wname, "one face value from a 3-cell stencil", {}};
    fig.timing = time_calls(
        [&](std::size_t n) {
          for (std::size_t k = 0; k < n; ++k) {
            double acc = 0.0;
            for (std::size_t i = 1; i + 1 < v.size(); ++i) acc += scheme::weno3<W>(v[i - 1], v[i], v[i + 1]);
            keep(acc);
          }
        },
        target_s, reps, double(v.size() - 2));
    out.calls.push_back(std::move(fig));
  }
  {
    CallFigure fig{"reconstruction", "weno3-faces/" + wname, "both faces of one cell, four fields (Arr4)", {}};
    fig.timing = time_calls(
        [&](std::size_t n) {
          for (std::size_t k = 0; k < n; ++k) {
            scheme::Arr4 acc = scheme::Arr4::Zero();
            for (std::size_t i = 1; i + 1 < v4.size(); ++i) {
              const scheme::FacePair f = scheme::weno3_faces<W>(v4[i - 1], v4[i], v4[i + 1]);
              acc += f.minus + f.plus;
            }
            keep(acc);
          }
        },
        target_s, reps, double(v4.size() - 2));
    out.calls.push_back(std::move(fig));
  }
}

void reconstruction_figures(BenchResult& out, double target_s, int reps) {
  const std::vector<State> w = copper_profile(512);
  const Material& cu = builtin_material("copper");
  std::vector<double> v(w.size());
  std::vector<scheme::Arr4> v4(w.size());
  const Medium<MieGruneisen> m = medium_of<MieGruneisen>(cu);
  for (std::size_t i = 0; i < w.size(); ++i) {
    v[i] = w[i].rho;
    v4[i] = scheme::conserved(m, w[i]).array();
  }
  weno_figures<WenoWeights::js>(out, target_s, reps, v, v4);
  weno_figures<WenoWeights::z>(out, target_s, reps, v, v4);
  weno_figures<WenoWeights::liu>(out, target_s, reps, v, v4);

  // The characteristic projection of one cell (2 stencil differences in, 2 faces out), closed form
  // vs the dense 4x4 matrices of eigensystem(); and the whole characteristic reconstruction of a cell.
  {
    using scheme::Arr4;
    const double cells = double(w.size() - 2);
    {
      CallFigure fig{"reconstruction", "projection/analytic",
                     "characteristic_basis + 2 to_characteristic + 2 from_characteristic (per cell)", {}};
      fig.timing = time_calls(
          [&](std::size_t n) {
            for (std::size_t k = 0; k < n; ++k) {
              Arr4 acc = Arr4::Zero();
              for (std::size_t i = 1; i + 1 < w.size(); ++i) {
                const scheme::CharacteristicBasis b = scheme::characteristic_basis(m, w[i]);
                const Arr4 cm = b.to_characteristic(v4[i - 1] - v4[i]);
                const Arr4 cp = b.to_characteristic(v4[i + 1] - v4[i]);
                acc += b.from_characteristic(cm) + b.from_characteristic(cp);
              }
              keep(acc);
            }
          },
          target_s, reps, cells);
      out.calls.push_back(std::move(fig));
    }
    {
      CallFigure fig{"reconstruction", "projection/dense-eigen",
                     "eigensystem (Eigen fixed-size 4x4 L, R) + 2 L x dq + 2 R x w (per cell)", {}};
      fig.timing = time_calls(
          [&](std::size_t n) {
            for (std::size_t k = 0; k < n; ++k) {
              scheme::Vec4 acc = scheme::Vec4::Zero();
              for (std::size_t i = 1; i + 1 < w.size(); ++i) {
                const scheme::EigenSystem es = scheme::eigensystem(m, w[i]);
                const scheme::Vec4 cm = es.left * (v4[i - 1] - v4[i]).matrix();
                const scheme::Vec4 cp = es.left * (v4[i + 1] - v4[i]).matrix();
                acc += es.right * cm + es.right * cp;
              }
              keep(acc);
            }
          },
          target_s, reps, cells);
      out.calls.push_back(std::move(fig));
    }
    {
      CallFigure fig{"reconstruction", "characteristic-weno3/analytic",
                     "one cell: basis, project, weno3_increments<liu>, back (as the scheme's sweep)", {}};
      fig.timing = time_calls(
          [&](std::size_t n) {
            for (std::size_t k = 0; k < n; ++k) {
              Arr4 acc = Arr4::Zero();
              for (std::size_t i = 1; i + 1 < w.size(); ++i) {
                const scheme::CharacteristicBasis b = scheme::characteristic_basis(m, w[i]);
                const Arr4 cm = b.to_characteristic(v4[i - 1] - v4[i]);
                const Arr4 cp = b.to_characteristic(v4[i + 1] - v4[i]);
                const scheme::FacePair f = scheme::weno3_increments<WenoWeights::liu>(-cm, cp);
                acc += b.from_characteristic(f.minus) + b.from_characteristic(f.plus);
              }
              keep(acc);
            }
          },
          target_s, reps, cells);
      out.calls.push_back(std::move(fig));
    }
    {
      CallFigure fig{"reconstruction", "characteristic-weno3/dense-eigen",
                     "one cell: eigensystem, L x dq, weno3_increments<liu>, R x w", {}};
      fig.timing = time_calls(
          [&](std::size_t n) {
            for (std::size_t k = 0; k < n; ++k) {
              scheme::Vec4 acc = scheme::Vec4::Zero();
              for (std::size_t i = 1; i + 1 < w.size(); ++i) {
                const scheme::EigenSystem es = scheme::eigensystem(m, w[i]);
                const Arr4 cm = (es.left * (v4[i - 1] - v4[i]).matrix()).array();
                const Arr4 cp = (es.left * (v4[i + 1] - v4[i]).matrix()).array();
                const scheme::FacePair f = scheme::weno3_increments<WenoWeights::liu>(-cm, cp);
                acc += es.right * f.minus.matrix() + es.right * f.plus.matrix();
              }
              keep(acc);
            }
          },
          target_s, reps, cells);
      out.calls.push_back(std::move(fig));
    }
  }
}

}  // namespace

// ---- Configurations ------------------------------------------------------------------------------

std::vector<RiemannBenchCase> riemann_bench_cases() {
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const Material gas{"ideal-gas", make_ideal_gas(1.4), Hydrodynamic{}};
  return {
      {"uniform", "copper at rest on both sides (most faces of a run)", {8930.0, 0.0, 1e5, 0.0},
       {8930.0, 0.0, 1e5, 0.0}, cu, cu},
      {"elastic", "copper, 1 m/s jump: elastic waves only", {8930.0, 1.0, 1e5, 0.0}, {8930.0, 0.0, 1e5, 0.0}, cu, cu},
      {"plastic", "copper, 40 m/s jump: elastic precursor + plastic wave each side", {8930.0, 40.0, 1e5, 0.0},
       {8930.0, 0.0, 1e5, 0.0}, cu, cu},
      {"cu-al", "copper 60 m/s onto aluminium (impact-plastic's interface: two materials)",
       {8930.0, 60.0, 1e-12, 0.0}, {2785.0, 0.0, 1e-12, 0.0}, cu, al},
      {"fluid", "Sod's problem, ideal gas 1.4 (Hydrodynamic: no deviator)", {1.0, 0.0, 1.0, 0.0},
       {0.125, 0.0, 0.1, 0.0}, gas, gas},
  };
}

std::span<const std::string_view> bench_scene_names() noexcept { return kSceneNames; }
std::span<const std::string_view> bench_variant_names() noexcept { return kVariantNames; }

std::string default_scenes_dir() {
  if (fs::exists("verification/scenes/piston.json")) return "verification/scenes";
  return (fs::path(source_dir()) / "verification" / "scenes").string();
}

scheme::Scene bench_scene(std::string_view name, const std::string& scenes_dir, std::size_t cells) {
  const auto file = [&](const char* f) { return (fs::path(scenes_dir) / f).string(); };
  scheme::Scene scene;
  if (name == "impact-elastic" || name == "impact-plastic") {
    scene = io::load_scene(file(name == "impact-elastic" ? "impact-elastic.json" : "impact-plastic.json"));
  } else if (name == "piston" || name == "piston-elastic" || name == "piston-hypo-elastic" || name == "piston-fluid" ||
             name == "piston-two-material") {
    scene = io::load_scene(file("piston.json"));
    Material& cu = scene.materials.at(scene.layers.at(0).material);
    if (name == "piston-elastic") {
      cu.name = "copper-elastic";
      cu.strength = make_strength(cu.shear_modulus(), 3e12);
    } else if (name == "piston-hypo-elastic") {
      cu.name = "copper-hypo-elastic";
      cu.strength = make_hypo_elastic(cu.shear_modulus());
    } else if (name == "piston-fluid") {
      cu.name = "copper-fluid";
      cu.strength = make_strength(0.0, 0.0);
    } else if (name == "piston-two-material") {
      // copper | copper': the Hugoniot slope 1e-9 larger (f(1) = 0, so the initial state is the
      // same); a distinct material, so the marker puts an interface at x = 0.5.
      Material twin = cu;
      twin.name = "copper-twin";
      auto& mg = std::get<MieGruneisen>(twin.eos);
      mg.hugoniot_slope *= 1.0 + 1e-9;
      scene.materials.push_back(twin);
      scheme::Layer right = scene.layers.at(0);
      scheme::Layer& left = scene.layers.at(0);
      const double mid = 0.5 * (left.x0 + left.x1);
      left.x1 = mid;
      left.cells /= 2;
      right.x0 = mid;
      right.cells -= left.cells;
      right.material = scene.materials.size() - 1;
      scene.layers.push_back(right);
    }
    scene.name = std::string(name);
  } else {
    throw InputError("scene", "unknown bench scene \"" + std::string(name) + "\"" + did_you_mean(name, kSceneNames));
  }
  scheme::scale_cells(scene, cells);
  return scene;
}

Options bench_variant(std::string_view name) {
  Options o;  // paper
  if (name == "paper") return o;
  if (name == "hllce") {
    o.riemann = RiemannSolverKind::hllce;
  } else if (name == "primitive") {
    o.variables = ReconVariables::primitive;
  } else if (name == "weno-js") {
    o.weights = WenoWeights::js;
  } else if (name == "weno-z") {
    o.weights = WenoWeights::z;
  } else if (name == "first-order") {
    o.reconstruction = Reconstruction::first_order;
    o.time = TimeIntegrator::euler;
  } else if (name == "first-order-rk3") {
    o.reconstruction = Reconstruction::first_order;
  } else {
    throw InputError("variant",
                     "unknown bench variant \"" + std::string(name) + "\"" + did_you_mean(name, kVariantNames));
  }
  return o;
}

const CallFigure* BenchResult::call(std::string_view name) const noexcept {
  for (const auto& c : calls)
    if (c.name == name) return &c;
  return nullptr;
}

const SchemeFigure* BenchResult::find(std::string_view scene, std::string_view variant, std::string_view window,
                                      std::size_t cells) const noexcept {
  for (const auto& s : this->scheme)
    if (s.scene == scene && s.variant == variant && s.window == window && s.cells == cells) return &s;
  return nullptr;
}

// ---- The run -----------------------------------------------------------------------------------

BenchResult run_bench(const BenchSpec& spec) {
  const auto t0 = Clock::now();
  BenchResult out;
  out.quick = spec.quick;
  const double target_s = spec.quick ? 1e-3 : 3e-3;  // one per-call repetition
  const int reps = spec.quick ? 5 : 9;

  progress("Riemann solvers (2 solvers x 3 wave-speed strategies x 5 states)");
  riemann_figures(out, target_s, reps);
  progress("exact solver");
  exact_figures(out, target_s, spec.quick ? 3 : 5);
  progress("EOS calls");
  eos_figures(out, target_s, reps);
  progress("reconstruction");
  reconstruction_figures(out, target_s, reps);

  // Full runs at N = 400: every scene with the paper's scheme; the piston with every variant; the
  // impacts with HLLCE too.
  const int full_reps = spec.quick ? 2 : 5;
  const double full_min_s = spec.quick ? 0.2 : 0.5;
  progress("scheme: full runs at N = 400");
  for (std::string_view name : kSceneNames) {
    const scheme::Scene scene = bench_scene(name, spec.scenes_dir, 400);
    // The headline (piston, paper) gets twice the repetitions: CPU time on this shared machine still
    // varies by ~10 % between runs (caches shared with the other processes).
    const bool headline = name == "piston";
    out.scheme.push_back(time_scheme(scene, name, "paper", true, headline ? 2 * full_reps : full_reps,
                                     headline ? 2 * full_min_s : full_min_s));
    if (name == "piston") {
      for (std::string_view v : kVariantNames)
        if (v != "paper") out.scheme.push_back(time_scheme(scene, name, v, true, full_reps, full_min_s));
    } else if (name == "impact-plastic" || name == "impact-elastic") {
      out.scheme.push_back(time_scheme(scene, name, "hllce", true, full_reps, full_min_s));
    }
  }
  // Flatness: the early window at every N (the same physical state), and full runs up to 1600.
  progress("scheme: flatness sweep N = 64 ... 6400 (early window t_end/16)");
  for (std::size_t n : kSweepCells) {
    const scheme::Scene scene = bench_scene("piston", spec.scenes_dir, n);
    // quick: still two repetitions at least (one alone made the spread noisy: 14 % once).
    out.scheme.push_back(time_scheme(scene, "piston", "paper", false, spec.quick ? 2 : 3, spec.quick ? 0.2 : 0.3));
    if (n != 400)  // 400 is above
      if (n <= 1600) out.scheme.push_back(time_scheme(scene, "piston", "paper", true, spec.quick ? 1 : 2, spec.quick ? 0.1 : 0.3));
    if (!spec.quick)
      out.scheme.push_back(time_scheme(scene, "piston", "first-order", false, 3, 0.2));
  }
  out.total_s = seconds_since(t0);
  return out;
}

// ---- Output ------------------------------------------------------------------------------------

namespace {

io::OrderedJson timing_json(const Timing& t) {
  return {{"best_ns", t.best_ns},           {"median_ns", t.median_ns},
          {"wall_best_ns", t.wall_best_ns}, {"wall_median_ns", t.wall_median_ns},
          {"repetitions", t.repetitions}, {"units_per_repetition", t.units_per_rep}};
}

/// Flatness over the early-window sweep: (max - min) / min of the best figures.
double flatness(const BenchResult& r, std::string_view variant, std::string_view window) {
  double lo = INFINITY, hi = 0.0;
  for (const auto& s : r.scheme)
    if (s.scene == "piston" && s.variant == variant && s.window == window) {
      lo = std::min(lo, s.timing.best_ns);
      hi = std::max(hi, s.timing.best_ns);
    }
  return hi > 0.0 ? (hi - lo) / lo : NAN;
}

std::string row_call(const CallFigure& c, bool with_target, double target = NAN) {
  std::string s = "| " + c.name + " | " + fmt(c.timing.best_ns) + " | " + fmt(c.timing.median_ns) + " |";
  if (with_target) s += !std::isfinite(target) ? " — |" : c.timing.best_ns <= target ? " yes |" : " no |";
  return s + " " + c.note + " |\n";
}

void call_tables(std::ostream& md, const BenchResult& r) {
  md << "Times are the calling thread's CPU time (best and median of the repetitions); wall time is in the JSON"
        " and, for the scheme, in the tables.\n\n";
  md << "### Riemann solvers (ns per call; target ≤ " << fmt(kTargetRiemannNs, 0)
     << " ns for paper / plastic-aware)\n\n| solver/wave speeds/state | best | median | ≤ 40 ns | state |\n|---|---:|---:|:---:|---|\n";
  for (const auto& c : r.calls)
    if (c.group == "riemann")
      md << row_call(c, true, c.name.find("exact-shock") == std::string::npos ? kTargetRiemannNs : NAN);
  md << "\nexact-shock runs a full exact Riemann solve per call (a verification strategy, not a hot-loop path).\n\n";
  md << "### Exact solver (ns per solve; targets ≤ 3000 shock-only, ≤ 20000 with fans)\n\n"
        "| case | best | median | within target | problem |\n|---|---:|---:|:---:|---|\n";
  for (const auto& c : r.calls)
    if (c.group == "exact")
      md << row_call(c, true, c.name.rfind("fans", 0) == 0 ? kTargetExactFansNs : kTargetExactShockNs);
  md << "\n### EOS (ns per call)\n\n| call/EOS | best | median | note |\n|---|---:|---:|---|\n";
  for (const auto& c : r.calls)
    if (c.group == "eos") md << row_call(c, false);
  md << "\n### Reconstruction (ns per face value / per cell)\n\n| variant | best | median | what one call is |\n|---|---:|---:|---|\n";
  for (const auto& c : r.calls)
    if (c.group == "reconstruction") md << row_call(c, false);
  const CallFigure* pa = r.call("projection/analytic");
  const CallFigure* pd = r.call("projection/dense-eigen");
  if (pa && pd)
    md << "\nCharacteristic projection: the closed form takes " << fmt(pa->timing.best_ns) << " ns per cell, the dense "
       << "Eigen 4x4 matrices " << fmt(pd->timing.best_ns) << " ns: the "
       << (pa->timing.best_ns <= pd->timing.best_ns ? "closed form" : "dense form") << " is faster by "
       << fmt(std::max(pa->timing.best_ns, pd->timing.best_ns) / std::min(pa->timing.best_ns, pd->timing.best_ns), 2)
       << "x.\n";
  md << "\n";
}

void scheme_tables(std::ostream& md, const BenchResult& r) {
  md << "### Scheme: full runs, N = 400 (ns per cell-step; t = 0 to t_end)\n\n"
        "| scene | variant | steps | best | median | wall best | vs paper/piston |\n|---|---|---:|---:|---:|---:|---:|\n";
  const SchemeFigure* base = r.find("piston", "paper", "full", 400);
  for (const auto& s : r.scheme)
    if (s.window == "full" && s.cells == 400)
      md << "| " << s.scene << " | " << s.variant << " | " << s.steps << " | " << fmt(s.timing.best_ns) << " | "
         << fmt(s.timing.median_ns) << " | " << fmt(s.timing.wall_best_ns) << " | " << (base ? fmt(s.timing.best_ns / base->timing.best_ns, 2) : "—") << " |\n";
  md << "\nfirst-order: forward Euler, one stage per step; every other variant is SSPRK3 (three operator evaluations per step).\n\n";
  md << "### Scheme: flatness in N (piston, ns per cell-step)\n\n| N | window | variant | steps | best | median | wall best |\n|---:|---|---|---:|---:|---:|---:|\n";
  for (std::size_t n : kSweepCells)
    for (const auto& s : r.scheme)
      if (s.scene == "piston" && s.cells == n && (s.variant == "paper" || s.variant == "first-order") &&
          !(s.window == "full" && s.variant != "paper"))
        md << "| " << n << " | " << s.window << " | " << s.variant << " | " << s.steps << " | " << fmt(s.timing.best_ns)
           << " | " << fmt(s.timing.median_ns) << " | " << fmt(s.timing.wall_best_ns) << " |\n";
  md << "\nSpread (max - min) / min of the best figures: early window " << fmt(100.0 * flatness(r, "paper", "early"))
     << " % (N = 64 ... 6400), full runs " << fmt(100.0 * flatness(r, "paper", "full"))
     << " % (N = 64 ... 1600); target ≤ 10 %.\n\n";
}

}  // namespace

io::OrderedJson to_json(const BenchResult& r) {
  io::OrderedJson j;
  j["tool"] = "ep1d bench";
  j["provenance"] = to_json(provenance());
  j["quick"] = r.quick;
  j["method"] =
      "one thread; best_ns/median_ns: thread CPU time (CLOCK_THREAD_CPUTIME_ID), wall_*: steady_clock; best (minimum)"
      " and median over repetitions";
  j["total_s"] = r.total_s;
  io::OrderedJson calls = io::OrderedJson::array();
  for (const auto& c : r.calls)
    calls.push_back({{"group", c.group}, {"name", c.name}, {"note", c.note}, {"ns_per_call", timing_json(c.timing)}});
  j["calls"] = calls;
  io::OrderedJson sch = io::OrderedJson::array();
  for (const auto& s : r.scheme)
    sch.push_back({{"scene", s.scene},
                   {"variant", s.variant},
                   {"window", s.window},
                   {"cells", s.cells},
                   {"steps", s.steps},
                   {"ns_per_cell_step", timing_json(s.timing)}});
  j["scheme"] = sch;
  j["flatness"] = {{"early_window_spread", flatness(r, "paper", "early")},
                   {"full_run_spread", flatness(r, "paper", "full")}};
  return j;
}

std::string to_markdown(const BenchResult& r) {
  std::ostringstream md;
  call_tables(md, r);
  scheme_tables(md, r);
  md << "Total " << fmt(r.total_s) << " s" << (r.quick ? " (quick)" : "") << ".\n";
  return md.str();
}

std::string performance_report(const BenchResult& r, const std::string& callgrind_json) {
  std::ostringstream md;
  const auto& prov = provenance();
  md << "# Performance\n\nGenerated by `ep1d report` or `ep1d bench --report` (the figures of `ep1d bench"
     << (r.quick ? " --quick" : "") << "`) from commit `" << prov.git_sha << "`" << (prov.git_dirty ? " (with uncommitted changes)" : "") << ", "
     << prov.compiler << ", " << prov.build_type
     << " build, one thread, on the shared 2-core machine. Times are the thread's CPU time, best of several"
        " repetitions (the median beside it shows the noise); wall time, which also counts the time the"
        " scheduler gives to the other developers' processes, is shown beside it where it matters."
        " Instruction counts (callgrind) do not depend on the load.\n\n";

  // The anchor side by side.
  const SchemeFigure* ours = r.find("piston", "paper", "full", 400);
  double ir = NAN, ir_steps = NAN;
  io::Json cg;
  if (!callgrind_json.empty() && fs::exists(callgrind_json)) {
    cg = io::read_json_file(callgrind_json);
    if (cg.contains("points"))
      for (const auto& p : cg["points"])
        if (p.value("cells", 0) == 400) {
          ir = p.value("instructions_per_cell_step", NAN);
          ir_steps = p.value("steps", NAN);
        }
  }
  md << "## The anchor: piston (copper, 20 m/s), N = 400, to t = 150 us\n\n"
        "| | authors' Fortran (WENO3 + RK3 + HLLC-EP) | ep1d (characteristic WENO3 + MHLLCEP + SSPRK3) | target | moonshot |\n"
        "|---|---:|---:|---:|---:|\n"
     << "| time per cell-step (us; ours: thread CPU time, best) | 0.46 | "
     << (ours ? fmt(ours->timing.best_ns / 1000.0, 3) : "—") << " | ≤ 0.1 | |\n"
     << "| wall time per cell-step (us; ours: best, loaded machine) | 0.46 | "
     << (ours ? fmt(ours->timing.wall_best_ns / 1000.0, 3) : "—") << " | ≤ 0.1 | |\n"
     << "| instructions per cell-step (callgrind, whole process) | 5000 | "
     << (std::isfinite(ir) ? fmt(ir, 0) : "— (run ctest/callgrind-cell-step.sh)") << " | ≤ 1000 | ≤ 500 |\n"
     << "| steps | 573 | " << (ours ? std::to_string(ours->steps) : "—") << " | | |\n\n";
  if (std::isfinite(ir))
    md << "Instruction counts from `" << callgrind_json << "` (commit `" << cg.value("git_sha", std::string("?"))
       << "`; " << fmt(ir_steps, 0) << " steps at N = 400).\n\n";
  if (cg.contains("points") && cg["points"].size() > 1) {
    md << "| N | steps | instructions (Ir) | per cell-step |\n|---:|---:|---:|---:|\n";
    for (const auto& p : cg["points"])
      md << "| " << p.value("cells", 0) << " | " << p.value("steps", 0) << " | " << fmt(p.value("instructions", 0.0), 0)
         << " | " << fmt(p.value("instructions_per_cell_step", NAN), 0) << " |\n";
    md << "\n";
  }

  if (cg.contains("points"))
    for (const auto& p : cg["points"])
      if (p.value("cells", 0) == 400 && p.contains("top")) {
        md << "Where the instructions go at N = 400 (callgrind self cost, per cell-step; functions with their"
              " inlined callees):\n\n| function | instructions per cell-step |\n|---|---:|\n";
        for (const auto& t : p["top"])
          md << "| `" << t.value("function", std::string("?")) << "` | " << fmt(t.value("instructions_per_cell_step", NAN), 0)
             << " |\n";
        md << "\n";
      }

  // Model only what a scene needs.
  md << "## Model only what a scene needs (paper scheme, full runs, N = 400)\n\n"
        "| scene | physics | ns per cell-step | vs piston |\n|---|---|---:|---:|\n";
  const std::array<std::pair<std::string_view, std::string_view>, 7> physics{{
      {"piston-fluid", "one material, fluid (mu = 0: no deviator, no yield logic)"},
      {"piston-elastic", "one material, elastic (Y0 = 3e12: never yields, but checks)"},
      {"piston-hypo-elastic", "one material, hypo-elastic (no yield surface: the radial returns compiled out)"},
      {"piston", "one material, plastic (precursor + plastic shock)"},
      {"piston-two-material", "two materials (copper, copper'), plastic: interface ghosts + two-material Riemann"},
      {"impact-elastic", "two materials (Cu, Al), elastic"},
      {"impact-plastic", "two materials (Cu, Al), plastic"},
  }};
  for (const auto& [scene, what] : physics)
    if (const SchemeFigure* s = r.find(scene, "paper", "full", 400))
      md << "| " << scene << " | " << what << " | " << fmt(s->timing.best_ns) << " | "
         << (ours ? fmt(s->timing.best_ns / ours->timing.best_ns, 2) : "—") << " |\n";
  md << "\nRiemann level (ns per call, paper speeds): ";
  for (std::string_view st : {"fluid", "uniform", "elastic", "plastic", "cu-al"})
    if (const CallFigure* c = r.call("mhllcep/paper/" + std::string(st)))
      md << "MHLLCEP " << st << " " << fmt(c->timing.best_ns) << "; ";
  md << "\n\n## Figures\n\n" << to_markdown(r);
  md << "\n## How to reproduce\n\n- `ep1d bench [--quick] [--out FILE]`: these tables, and JSON.\n"
        "- `build/release/verification/bench/ep1d_{riemann,reconstruction,eos,scheme,exact}_bench`: the Google Benchmark suite"
        " (counter `ns_per_cell_step` for the scheme).\n"
        "- `ctest/callgrind-cell-step.sh [N...]`: instructions per cell-step under callgrind (writes reports/data/callgrind.json).\n"
        "- `ctest -L perf`: the zero-allocation step-loop test (fast) and the callgrind regression bound (slow).\n";
  return md.str();
}

}  // namespace ep1d::harness
