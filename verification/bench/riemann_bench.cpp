// ns per Riemann solve: MHLLCEP and HLLCE with each wave-speed strategy (paper, plastic-aware,
// exact-shock) on the states of harness::riemann_bench_cases() (uniform, elastic, plastic
// (precursor + plastic wave), Cu/Al, fluid). The solver, strategy and EOS types are fixed outside
// the loop (WaveSpeedsTag<S>, Medium<E>), as in the scheme's sweeps. Target: <= 40 ns
// per call for paper / plastic-aware; exact-shock runs a full exact solve per call.
// Counter "plastic": 1 when the solver reported a plastic wave on either side (checks the label).
#include <benchmark/benchmark.h>

#include <string>

#include "bench_support.hpp"
#include "ep1d/harness/bench.hpp"
#include "ep1d/riemann/hllce.hpp"
#include "ep1d/riemann/mhllcep.hpp"
#include "ep1d/riemann/wave_speeds.hpp"

namespace {
using namespace ep1d;

template <class Solver, WaveSpeeds S, LinearEos E>
void bm_riemann(benchmark::State& st, harness::RiemannBenchCase c) {
  const Medium<E> ml = bench::medium_of<E>(c.left_material), mr = bench::medium_of<E>(c.right_material);
  const Solver solver{};
  State l = c.left, r = c.right;
  RiemannResult res;
  for (auto _ : st) {
    benchmark::DoNotOptimize(l);
    benchmark::DoNotOptimize(r);
    res = solver(l, r, ml, mr, WaveSpeedsTag<S>{});
    benchmark::DoNotOptimize(res.u_star);
    benchmark::DoNotOptimize(res.sigma_star);
  }
  st.counters["plastic"] = (res.plastic_left || res.plastic_right) ? 1.0 : 0.0;
}

template <class Solver, WaveSpeeds S>
void register_one(const harness::RiemannBenchCase& c) {
  const std::string name = "BM_Riemann/" + std::string(Solver::name) + "/" + std::string(name_of(S)) + "/" + c.name;
  if (std::holds_alternative<IdealGas>(c.left_material.eos))
    benchmark::RegisterBenchmark(name.c_str(), bm_riemann<Solver, S, IdealGas>, c);
  else
    benchmark::RegisterBenchmark(name.c_str(), bm_riemann<Solver, S, MieGruneisen>, c);
}

template <class Solver>
void register_solver(const harness::RiemannBenchCase& c) {
  register_one<Solver, WaveSpeeds::paper>(c);
  register_one<Solver, WaveSpeeds::plastic_aware>(c);
  register_one<Solver, WaveSpeeds::exact_shock>(c);
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& c : ep1d::harness::riemann_bench_cases()) {
    register_solver<ep1d::MhllcepSolver>(c);
    register_solver<ep1d::HllceSolver>(c);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
