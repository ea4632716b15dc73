// ep1d/riemann/solvers.hpp — all Riemann solvers, and the once-per-sweep dispatch on their kind.
#pragma once

#include "ep1d/core/options.hpp"
#include "ep1d/riemann/hll.hpp"
#include "ep1d/riemann/hllce.hpp"
#include "ep1d/riemann/mhllcep.hpp"
#include "ep1d/riemann/riemann.hpp"
#include "ep1d/riemann/rusanov.hpp"
#include "ep1d/riemann/exact_adapter.hpp"

namespace ep1d {

template <class F>
decltype(auto) with_riemann_solver(RiemannSolverKind kind, F&& f) {
  switch (kind) {
    case RiemannSolverKind::hllce: return f(HllceSolver{});
    case RiemannSolverKind::exact: return f(ExactSolver{});
    case RiemannSolverKind::hll: return f(HllSolver{});
    case RiemannSolverKind::rusanov: return f(RusanovSolver{});
    case RiemannSolverKind::mhllcep: break;
  }
  return f(MhllcepSolver{});
}

}  // namespace ep1d
