// ns per EOS call: pressure, internal_energy, elastic_sound_speed2 for Mie-Grueneisen (copper) and
// the ideal gas, typed (as in the sweeps) and, for pressure, through the std::variant (a visit per
// call, which the kernels never do). Each iteration is a batch of 256 densities; the reported time
// is per call (items_per_second is calls per second).
#include <benchmark/benchmark.h>

#include <vector>

#include "bench_support.hpp"
#include "ep1d/core/eos.hpp"
#include "ep1d/core/material.hpp"

namespace {
using namespace ep1d;
constexpr std::size_t kBatch = 256;

struct Inputs {
  std::vector<double> rho, e, p, s;
  Inputs() : rho(kBatch), e(kBatch), p(kBatch), s(kBatch) {
    for (std::size_t i = 0; i < kBatch; ++i) {
      rho[i] = 8930.0 * (1.0 + 0.01 * double(i) / kBatch);
      e[i] = 100.0 + double(i);
      p[i] = 1e5 + 1e7 * double(i);
      s[i] = -1e6 * double(i % 7);
    }
  }
};

const Material& copper() { return builtin_material("copper"); }
const Material& gas() {
  static const Material g{"ideal-gas", make_ideal_gas(1.4), Hydrodynamic{}};
  return g;
}

template <class F>
void batch(benchmark::State& st, F&& one) {
  Inputs in;
  const double t0 = bench::thread_cpu_ns();
  for (auto _ : st) {
    double acc = 0.0;
    for (std::size_t i = 0; i < kBatch; ++i) acc += one(in, i);
    benchmark::DoNotOptimize(acc);
    benchmark::ClobberMemory();
  }
  const double calls = double(st.iterations()) * double(kBatch);
  st.SetItemsProcessed(std::int64_t(calls));
  st.counters["ns_per_call"] = (bench::thread_cpu_ns() - t0) / calls;  // thread CPU time
}

template <LinearEos E>
void BM_Pressure(benchmark::State& st, const Material* m) {
  const E eos = std::get<E>(m->eos);
  batch(st, [&](const Inputs& in, std::size_t i) { return pressure(eos, in.rho[i], in.e[i]); });
}
template <LinearEos E>
void BM_InternalEnergy(benchmark::State& st, const Material* m) {
  const E eos = std::get<E>(m->eos);
  batch(st, [&](const Inputs& in, std::size_t i) { return internal_energy(eos, in.rho[i], in.p[i]); });
}
template <LinearEos E>
void BM_ElasticSoundSpeed2(benchmark::State& st, const Material* m) {
  const Medium<E> md = bench::medium_of<E>(*m);
  batch(st, [&](const Inputs& in, std::size_t i) {
    return elastic_sound_speed2(md, State{in.rho[i], 0.0, in.p[i], md.strength ? in.s[i] : 0.0});
  });
}
void BM_PressureVariant(benchmark::State& st, const Material* m) {
  batch(st, [&](const Inputs& in, std::size_t i) { return pressure(m->eos, in.rho[i], in.e[i]); });
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ep1d;
  benchmark::RegisterBenchmark("BM_Pressure/mie_gruneisen", BM_Pressure<MieGruneisen>, &copper());
  benchmark::RegisterBenchmark("BM_InternalEnergy/mie_gruneisen", BM_InternalEnergy<MieGruneisen>, &copper());
  benchmark::RegisterBenchmark("BM_ElasticSoundSpeed2/mie_gruneisen", BM_ElasticSoundSpeed2<MieGruneisen>, &copper());
  benchmark::RegisterBenchmark("BM_PressureVariant/mie_gruneisen", BM_PressureVariant, &copper());
  benchmark::RegisterBenchmark("BM_Pressure/ideal_gas", BM_Pressure<IdealGas>, &gas());
  benchmark::RegisterBenchmark("BM_InternalEnergy/ideal_gas", BM_InternalEnergy<IdealGas>, &gas());
  benchmark::RegisterBenchmark("BM_ElasticSoundSpeed2/ideal_gas", BM_ElasticSoundSpeed2<IdealGas>, &gas());
  benchmark::RegisterBenchmark("BM_PressureVariant/ideal_gas", BM_PressureVariant, &gas());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
