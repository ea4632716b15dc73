// The exact solution of a scene that is a Riemann or half-Riemann problem up to t_end (MODEL.md
// section 5): piston (a piston half problem), two layers (the impact), a free surface (the
// release half problem), sampled at the Eulerian cell centres; and the L1 errors asked
// for (L1 = sum over cells |q - q_exact| dx).
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "ep1d/exact/exact.hpp"
#include "ep1d/harness/convergence.hpp"
#include "ep1d/harness/reference.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d/scheme/scene.hpp"
#include "scheme_test_support.hpp"

namespace ep1d::test {

struct ExactReference {
  exact::ExactSolution solution;
  double origin = 0.0;  ///< x of the initial discontinuity (or of the boundary) at t = 0

  [[nodiscard]] ThermoState sample(double xi) const { return solution.sample(xi); }
};

/// The scene's single wave-emitting event and its exact solution (harness/reference.hpp decides:
/// a piston, an interface with a jump, or a stressed free surface; InputError otherwise).
inline ExactReference exact_reference(const scheme::Scene& sc) {
  harness::ExactReference h = harness::exact_reference(sc);
  return {std::move(h.solution), h.x_event};
}

/// L1 errors of (rho, u, p, s_xx): sum |q - q_exact(x_i)| dx_i, x_i the Eulerian cell centres.
struct L1Errors {
  std::array<double, 4> q{};  ///< rho [kg/m^2], u [m^2/s], p [Pa m], s_xx [Pa m]
};
inline constexpr std::array<const char*, 4> kFieldNames{"rho", "u", "p", "s_xx"};

inline L1Errors l1_errors(const scheme::RunResult& r, const ExactReference& ref) {
  const auto& c = r.cells;
  const std::size_t n = c.x.size();
  std::array<std::vector<double>, 4> ex;
  for (auto& v : ex) v.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ThermoState w = ref.sample((c.x[i] - ref.origin) / r.t);
    ex[0][i] = w.rho;
    ex[1][i] = w.u;
    ex[2][i] = w.p;
    ex[3][i] = w.s;
  }
  const std::array<const std::vector<double>*, 4> num{&c.rho, &c.u, &c.p, &c.s};
  L1Errors e;
  for (int k = 0; k < 4; ++k) e.q[k] = harness::error_norms(*num[k], ex[k], c.dx).L1;
  return e;
}

/// L1 errors of a scene (with overrides) at N cells against its exact solution.
inline L1Errors l1_errors_at(const std::string& scene, std::size_t n, std::span<const std::string> sets) {
  scheme::Scene sc = load_scene(scene, sets, n);
  return l1_errors(scheme::run(sc), exact_reference(sc));
}

}  // namespace ep1d::test
