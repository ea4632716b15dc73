// The step loop allocates nothing (MODEL.md section 7): a counting global operator new /
// delete (replaced in this test executable only) watches 20 steps (stable_dt + step) after one
// warm-up step, for every solver x reconstruction combination on a single-material scene (piston),
// a fluid one (piston-fluid) and a two-material one (impact-plastic). Each call is counted on its
// own, so a failure names the call that allocates.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <ostream>
#include <string>

#include "ep1d/harness/bench.hpp"
#include "ep1d/scheme/lagrangian.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_allocations{0};

void* counted_alloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* counted_aligned_alloc(std::size_t size, std::align_val_t al) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(al);
  const std::size_t rounded = (size + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded ? rounded : a)) return p;
  throw std::bad_alloc();
}
}  // namespace

// The replaceable global allocation functions ([new.delete]), all routed through the counter.
void* operator new(std::size_t size) { return counted_alloc(size); }
void* operator new[](std::size_t size) { return counted_alloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_alloc(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_alloc(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t al) { return counted_aligned_alloc(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) { return counted_aligned_alloc(size, al); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {
using namespace ep1d;

/// Allocations made by f().
template <class F>
std::size_t allocations_in(F&& f) {
  const std::size_t before = g_allocations.load();
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations.load() - before;
}

TEST(CountingAllocator, SeesAVectorAllocation) {
  // The counter itself can fail: a std::vector of 100 doubles is one allocation.
  const std::size_t n = allocations_in([] {
    std::vector<double> v(100, 1.0);
    volatile double x = v[7];
    (void)x;
  });
  EXPECT_EQ(n, 1u);
}

struct Combination {
  const char* scene;
  RiemannSolverKind riemann;
  Reconstruction reconstruction;
  ReconVariables variables;
  TimeIntegrator time;
};

std::string combination_name(const testing::TestParamInfo<Combination>& info) {
  const Combination& c = info.param;
  // Appended piece by piece (a chain of operator+ trips GCC 12's bogus -Wrestrict).
  std::string s(c.scene);
  for (std::string_view part : {name_of(c.riemann), name_of(c.reconstruction),
                                c.reconstruction == Reconstruction::weno3 ? name_of(c.variables) : std::string_view{},
                                name_of(c.time)}) {
    if (part.empty()) continue;
    s += '_';
    s += part;
  }
  for (char& ch : s)
    if (ch == '-') ch = '_';
  return s;
}

void PrintTo(const Combination& c, std::ostream* os) {
  *os << c.scene << " " << name_of(c.riemann) << " " << name_of(c.reconstruction) << " " << name_of(c.variables) << " "
      << name_of(c.time);
}

class StepLoop : public testing::TestWithParam<Combination> {};

TEST_P(StepLoop, AllocatesNothing) {
  const Combination& c = GetParam();
  const scheme::Scene scene = harness::bench_scene(c.scene, EP1D_SCENES_DIR, 400);
  Options o;
  o.riemann = c.riemann;
  o.reconstruction = c.reconstruction;
  o.variables = c.variables;
  o.time = c.time;
  scheme::LagrangianScheme s(scene, o);
  double t = 0.0;
  std::size_t step = 0;
  {  // warm-up: one step outside the window
    const double dt = s.stable_dt(step, t);
    s.step(dt);
    t += dt;
    ++step;
  }
  std::size_t in_dt = 0, in_step = 0;
  for (int k = 0; k < 20; ++k) {
    double dt = 0.0;
    in_dt += allocations_in([&] { dt = s.stable_dt(step, t); });
    in_step += allocations_in([&] { s.step(dt); });
    t += dt;
    ++step;
  }
  EXPECT_EQ(in_dt, 0u) << "LagrangianScheme::stable_dt allocated " << in_dt << " times in 20 calls";
  EXPECT_EQ(in_step, 0u) << "LagrangianScheme::step allocated " << in_step << " times in 20 calls";
  EXPECT_GT(t, 0.0);
}

std::vector<Combination> combinations() {
  std::vector<Combination> out;
  for (const char* scene : {"piston", "piston-fluid", "impact-plastic"})
    for (RiemannSolverKind r : {RiemannSolverKind::mhllcep, RiemannSolverKind::hllce}) {
      out.push_back({scene, r, Reconstruction::first_order, ReconVariables::characteristic, TimeIntegrator::euler});
      out.push_back({scene, r, Reconstruction::first_order, ReconVariables::characteristic, TimeIntegrator::ssprk3});
      out.push_back({scene, r, Reconstruction::weno3, ReconVariables::characteristic, TimeIntegrator::ssprk3});
      out.push_back({scene, r, Reconstruction::weno3, ReconVariables::primitive, TimeIntegrator::ssprk3});
    }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Perf, StepLoop, testing::ValuesIn(combinations()), combination_name);

}  // namespace
