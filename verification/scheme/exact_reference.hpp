// The exact solution of a scene that is a Riemann or half-Riemann problem up to t_end (NOTES
// section 5): piston (a piston half problem), two layers (the impact), a free surface (the
// release half problem), sampled at the Eulerian cell centres; and the L1 errors the issue asks
// for (L1 = sum over cells |q - q_exact| dx).
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "ep1d/exact/exact.hpp"
#include "ep1d/harness/convergence.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::test {

struct ExactReference {
  exact::ExactSolution solution;
  double origin = 0.0;  ///< x of the initial discontinuity (or of the boundary) at t = 0

  [[nodiscard]] ThermoState sample(double xi) const { return solution.sample(xi); }
};

/// piston: a one-layer scene with a piston on the left; free: a one-layer scene with a free left
/// surface and u = 0 (the release); otherwise the discontinuity between layers 0 and 1 (both
/// constant). Throws std::logic_error for a scene of another shape.
inline ExactReference exact_reference(const scheme::Scene& sc) {
  const auto state0 = [&](std::size_t k) { return sc.layers.at(k).initial.at(sc.layers[k].x0); };
  const auto& mat = [&](std::size_t k) -> const Material& { return sc.materials.at(sc.layers.at(k).material); };
  if (sc.layers.size() == 1 && sc.left.kind == scheme::BoundaryKind::piston)
    return {exact::solve_piston(state0(0), mat(0), exact::Side::right, sc.left.u), sc.layers[0].x0};
  if (sc.layers.size() == 1 && sc.left.kind == scheme::BoundaryKind::free)
    return {exact::solve_free_surface(state0(0), mat(0), exact::Side::right, 0.0), sc.layers[0].x0};
  if (sc.layers.size() == 2)
    return {exact::solve_exact(state0(0), state0(1), mat(0), mat(1)), sc.layers[0].x1};
  throw std::logic_error("scene " + sc.name + " is not a Riemann problem");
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

}  // namespace ep1d::test
