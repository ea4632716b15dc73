// ep1d/riemann/riemann.hpp — the one Riemann-solver signature, and its run-time dispatch.
//
// Every solver is a function object with
//   template <LinearEos EL, LinearEos ER>
//   RiemannResult operator()(const State& left, const State& right,
//                            const Medium<EL>& left_material, const Medium<ER>& right_material,
//                            WaveSpeeds wave_speeds) const;
// The scheme picks the solver type (and the EOS types) once per sweep with `with_riemann_solver` /
// `with_media`, so the face loop is statically typed and inlined. `solve_riemann` is the
// convenience entry for one problem (CLI, tests). The solver types and `with_riemann_solver`
// are in ep1d/riemann/solvers.hpp.
#pragma once

#include <cmath>
#include <limits>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/state.hpp"

namespace ep1d {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What every Riemann solver returns.
struct RiemannResult {
  double u_star = kNaN;            ///< velocity of the contact (= node velocity in the scheme)
  double sigma_star = kNaN;        ///< Cauchy stress on the left of the contact (the flux uses it)
  double sigma_star_right = kNaN;  ///< Cauchy stress on the right (== sigma_star for MHLLCEP, exact)
  ThermoState left_star;           ///< state between the left wave(s) and the contact
  ThermoState right_star;          ///< state between the contact and the right wave(s)
  double lambda_left = kNaN;       ///< speed of the left wave adjacent to the star region
  double lambda_right = kNaN;      ///< speed of the right wave adjacent to the star region
  bool plastic_left = false;       ///< a left plastic wave (a yield state ahead of the star state)
  bool plastic_right = false;
  ThermoState yield_left;          ///< state behind the left elastic precursor (diagnostic; valid when plastic_left)
  ThermoState yield_right;
  double lambda_precursor_left = kNaN;   ///< speed of the left elastic precursor (when plastic_left)
  double lambda_precursor_right = kNaN;
};

/// One problem, dispatched at run time (not for hot loops).
[[nodiscard]] RiemannResult solve_riemann(RiemannSolverKind kind, WaveSpeeds wave_speeds, const State& left,
                                          const State& right, const Material& left_material,
                                          const Material& right_material);

}  // namespace ep1d
