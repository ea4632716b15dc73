// One full time step of the Lagrangian scheme (stable_dt + step, as scheme::run), ns per cell-step,
// for the scenes and variants of harness::bench_scene / bench_variant (the same configurations
// `ep1d bench` times): the piston (one material, plastic) at N = 64, 200, 400, 1600, 6400; its
// elastic, fluid (mu = 0, Y0 = 0) and two-material twins; impact-elastic / impact-plastic (Cu/Al);
// variants paper (MHLLCEP, characteristic WENO3 liu, SSPRK3), hllce, primitive, weno-js/z,
// first-order (Euler), first-order-rk3.
// Each iteration is one step; the scheme is rebuilt (timer paused) when t reaches t_end, so a long
// benchmark averages over whole runs. Counters: ns_per_cell_step (thread CPU time) and
// wall_ns_per_cell_step (steady clock), both per iteration and cell.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#include "bench_support.hpp"
#include "ep1d/harness/bench.hpp"
#include "ep1d/scheme/lagrangian.hpp"

namespace {
using namespace ep1d;

void bm_step(benchmark::State& st, std::string scene_name, std::string variant, std::size_t cells) {
  const scheme::Scene scene = harness::bench_scene(scene_name, harness::default_scenes_dir(), cells);
  const Options opts = harness::bench_variant(variant);
  auto s = std::make_unique<scheme::LagrangianScheme>(scene, opts);
  double t = 0.0;
  std::size_t steps = 0;
  // Warm-up: one step (first touch of the work arrays).
  {
    const double dt = s->stable_dt(steps, t);
    s->step(dt);
    t += dt;
    ++steps;
  }
  const double cpu0 = bench::thread_cpu_ns();
  const auto wall0 = std::chrono::steady_clock::now();
  double paused_cpu = 0.0, paused_wall = 0.0;
  for (auto _ : st) {
    if (t >= scene.t_end) {
      st.PauseTiming();
      const double c0 = bench::thread_cpu_ns();
      const auto w0 = std::chrono::steady_clock::now();
      s = std::make_unique<scheme::LagrangianScheme>(scene, opts);
      t = 0.0;
      steps = 0;
      paused_cpu += bench::thread_cpu_ns() - c0;
      paused_wall += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - w0).count();
      st.ResumeTiming();
    }
    double dt = s->stable_dt(steps, t);
    if (t + dt > scene.t_end) dt = scene.t_end - t;
    s->step(dt);
    t += dt;
    ++steps;
    if (scene.t_end - t < 1e-12 * scene.t_end) t = scene.t_end;
  }
  const double cpu = bench::thread_cpu_ns() - cpu0 - paused_cpu;
  const double wall =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - wall0).count() - paused_wall;
  const double cell_steps = double(st.iterations()) * double(cells);
  st.counters["ns_per_cell_step"] = cpu / cell_steps;
  st.counters["wall_ns_per_cell_step"] = wall / cell_steps;
  st.counters["cells"] = double(cells);
  st.SetItemsProcessed(std::int64_t(cell_steps));
}

void add(const std::string& scene, const std::string& variant, std::size_t cells) {
  const std::string name = "BM_Step/" + scene + "/" + variant + "/" + std::to_string(cells);
  benchmark::RegisterBenchmark(name.c_str(), bm_step, scene, variant, cells)->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
  // The flatness sweep: the paper's scheme and first-order on the piston.
  for (std::size_t n : {64, 200, 400, 1600, 6400}) {
    add("piston", "paper", n);
    add("piston", "first-order", n);
  }
  // Variants on the piston at N = 400.
  for (const char* v : {"hllce", "primitive", "weno-js", "weno-z", "first-order-rk3"}) add("piston", v, 400);
  // Model only what a scene needs: fluid / elastic / plastic, one material / two.
  for (const char* sc : {"piston-fluid", "piston-elastic", "piston-two-material", "impact-elastic", "impact-plastic"})
    add(sc, "paper", 400);
  add("impact-plastic", "hllce", 400);
  add("piston-fluid", "first-order", 400);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
