// ns per exact Riemann solve (ep1d::exact::solve_exact), shock-only and with fans; and MHLLCEP with
// exact-shock speeds for comparison. Targets (later issue): <= 3 us shock-only, <= 20 us with fans.
#include <benchmark/benchmark.h>

#include "ep1d/core/material.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/riemann/riemann.hpp"

namespace {
using namespace ep1d;

void BM_ExactShockOnly_PistonCu(benchmark::State& st) {
  const Material& cu = builtin_material("copper");
  const State l{8930.0, 40.0, 1e5, 0.0}, r{8930.0, 0.0, 1e5, 0.0};
  for (auto _ : st) benchmark::DoNotOptimize(exact::solve_exact(l, r, cu, cu).sigma_star);
}
BENCHMARK(BM_ExactShockOnly_PistonCu);

void BM_ExactShockOnly_CuAl(benchmark::State& st) {
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  const State l{8930.0, 60.0, 1e-12, 0.0}, r{2785.0, 0.0, 1e-12, 0.0};
  for (auto _ : st) benchmark::DoNotOptimize(exact::solve_exact(l, r, cu, al).sigma_star);
}
BENCHMARK(BM_ExactShockOnly_CuAl);

void BM_ExactFans_ElasticPlasticRelease(benchmark::State& st) {
  // both sides in tension beyond yield: elastic fan + plateau + plastic fan on each side
  const Material& cu = builtin_material("copper");
  const State l{8930.0, -40.0, 1e5, 0.0}, r{8930.0, 40.0, 1e5, 0.0};
  for (auto _ : st) benchmark::DoNotOptimize(exact::solve_exact(l, r, cu, cu).sigma_star);
}
BENCHMARK(BM_ExactFans_ElasticPlasticRelease);

void BM_ExactFans_Toro123(benchmark::State& st) {
  const Material gas{"ideal-gas", make_ideal_gas(1.4), Hydrodynamic{}};
  const State l{1.0, -2.0, 0.4, 0.0}, r{1.0, 2.0, 0.4, 0.0};
  for (auto _ : st) benchmark::DoNotOptimize(exact::solve_exact(l, r, gas, gas).sigma_star);
}
BENCHMARK(BM_ExactFans_Toro123);

void BM_MhllcepExactShock_PistonCu(benchmark::State& st) {
  const Material& cu = builtin_material("copper");
  const State l{8930.0, 40.0, 1e5, 0.0}, r{8930.0, 0.0, 1e5, 0.0};
  for (auto _ : st)
    benchmark::DoNotOptimize(solve_riemann(RiemannSolverKind::mhllcep, WaveSpeeds::exact_shock, l, r, cu, cu).sigma_star);
}
BENCHMARK(BM_MhllcepExactShock_PistonCu);

}  // namespace

BENCHMARK_MAIN();
