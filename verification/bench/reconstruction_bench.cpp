// ns per reconstruction call: scalar weno3<W> (one face value) and weno3_faces<W> (both faces of a
// cell, four fields) for js / z / liu; the characteristic projection of one cell in closed form
// (characteristic_basis + to/from_characteristic) against the dense Eigen 4x4 matrices of
// eigensystem(), alone and with the WENO3 in between (the scheme's per-cell work). The states are
// a piston-like copper profile of 512 cells; time and ns_per_cell are per cell.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench_support.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/scheme/reconstruction.hpp"

namespace {
using namespace ep1d;
using scheme::Arr4;
using scheme::Vec4;

struct Profile {
  std::vector<State> w;
  std::vector<double> v;
  std::vector<Arr4> q;
  Medium<MieGruneisen> m;
  Profile() : m(bench::medium_of<MieGruneisen>(builtin_material("copper"))) {
    constexpr std::size_t n = 512;
    w.resize(n);
    v.resize(n);
    q.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = double(i) / double(n);
      const double behind = x < 0.5 ? 1.0 : 0.0;  // compressed and yielded behind the shock
      w[i] = {8930.0 * (1.0 + 0.004 * behind + 1e-4 * std::sin(40.0 * x)), 20.0 * behind, 1e5 + 1.4e9 * behind,
              -6e7 * behind};
      v[i] = w[i].rho;
      q[i] = scheme::conserved(m, w[i]).array();
    }
  }
  [[nodiscard]] double inner() const { return double(w.size() - 2); }
};

const Profile& profile() {
  static const Profile p;
  return p;
}

/// Per-cell counter (thread CPU time) and items/s.
template <class F>
void per_cell(benchmark::State& st, F&& sweep) {
  const Profile& p = profile();
  const double t0 = bench::thread_cpu_ns();
  for (auto _ : st) sweep(p);
  const double cells = double(st.iterations()) * p.inner();
  st.SetItemsProcessed(std::int64_t(cells));
  st.counters["ns_per_cell"] = (bench::thread_cpu_ns() - t0) / cells;
}

template <WenoWeights W>
void BM_Weno3Scalar(benchmark::State& st) {
  per_cell(st, [](const Profile& p) {
    double acc = 0.0;
    for (std::size_t i = 1; i + 1 < p.v.size(); ++i) acc += scheme::weno3<W>(p.v[i - 1], p.v[i], p.v[i + 1]);
    benchmark::DoNotOptimize(acc);
  });
}
template <WenoWeights W>
void BM_Weno3Faces(benchmark::State& st) {
  per_cell(st, [](const Profile& p) {
    Arr4 acc = Arr4::Zero();
    for (std::size_t i = 1; i + 1 < p.q.size(); ++i) {
      const scheme::FacePair f = scheme::weno3_faces<W>(p.q[i - 1], p.q[i], p.q[i + 1]);
      acc += f.minus + f.plus;
    }
    benchmark::DoNotOptimize(acc);
  });
}
BENCHMARK(BM_Weno3Scalar<WenoWeights::js>);
BENCHMARK(BM_Weno3Scalar<WenoWeights::z>);
BENCHMARK(BM_Weno3Scalar<WenoWeights::liu>);
BENCHMARK(BM_Weno3Faces<WenoWeights::js>);
BENCHMARK(BM_Weno3Faces<WenoWeights::z>);
BENCHMARK(BM_Weno3Faces<WenoWeights::liu>);

void BM_ProjectionAnalytic(benchmark::State& st) {
  per_cell(st, [](const Profile& p) {
    Arr4 acc = Arr4::Zero();
    for (std::size_t i = 1; i + 1 < p.w.size(); ++i) {
      const scheme::CharacteristicBasis b = scheme::characteristic_basis(p.m, p.w[i]);
      const Arr4 cm = b.to_characteristic(p.q[i - 1] - p.q[i]);
      const Arr4 cp = b.to_characteristic(p.q[i + 1] - p.q[i]);
      acc += b.from_characteristic(cm) + b.from_characteristic(cp);
    }
    benchmark::DoNotOptimize(acc);
  });
}
void BM_ProjectionDenseEigen(benchmark::State& st) {
  per_cell(st, [](const Profile& p) {
    Vec4 acc = Vec4::Zero();
    for (std::size_t i = 1; i + 1 < p.w.size(); ++i) {
      const scheme::EigenSystem es = scheme::eigensystem(p.m, p.w[i]);
      const Vec4 cm = es.left * (p.q[i - 1] - p.q[i]).matrix();
      const Vec4 cp = es.left * (p.q[i + 1] - p.q[i]).matrix();
      acc += es.right * cm + es.right * cp;
    }
    benchmark::DoNotOptimize(acc);
  });
}
void BM_CharacteristicWeno3Analytic(benchmark::State& st) {
  per_cell(st, [](const Profile& p) {
    Arr4 acc = Arr4::Zero();
    for (std::size_t i = 1; i + 1 < p.w.size(); ++i) {
      const scheme::CharacteristicBasis b = scheme::characteristic_basis(p.m, p.w[i]);
      const Arr4 cm = b.to_characteristic(p.q[i - 1] - p.q[i]);
      const Arr4 cp = b.to_characteristic(p.q[i + 1] - p.q[i]);
      const scheme::FacePair f = scheme::weno3_faces<WenoWeights::liu>(cm, Arr4::Zero(), cp);
      acc += b.from_characteristic(f.minus) + b.from_characteristic(f.plus);
    }
    benchmark::DoNotOptimize(acc);
  });
}
void BM_CharacteristicWeno3DenseEigen(benchmark::State& st) {
  per_cell(st, [](const Profile& p) {
    Vec4 acc = Vec4::Zero();
    for (std::size_t i = 1; i + 1 < p.w.size(); ++i) {
      const scheme::EigenSystem es = scheme::eigensystem(p.m, p.w[i]);
      const Arr4 cm = (es.left * (p.q[i - 1] - p.q[i]).matrix()).array();
      const Arr4 cp = (es.left * (p.q[i + 1] - p.q[i]).matrix()).array();
      const scheme::FacePair f = scheme::weno3_faces<WenoWeights::liu>(cm, Arr4::Zero(), cp);
      acc += es.right * f.minus.matrix() + es.right * f.plus.matrix();
    }
    benchmark::DoNotOptimize(acc);
  });
}
BENCHMARK(BM_ProjectionAnalytic);
BENCHMARK(BM_ProjectionDenseEigen);
BENCHMARK(BM_CharacteristicWeno3Analytic);
BENCHMARK(BM_CharacteristicWeno3DenseEigen);

}  // namespace

BENCHMARK_MAIN();
