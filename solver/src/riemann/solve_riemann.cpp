// The run-time entry for one Riemann problem: dispatch on the solver kind and on both EOS types.
#include "ep1d/riemann/solvers.hpp"

namespace ep1d {

RiemannResult solve_riemann(RiemannSolverKind kind, WaveSpeeds wave_speeds, const State& left, const State& right,
                            const Material& left_material, const Material& right_material) {
  return with_riemann_solver(kind, [&](auto solver) {
    return with_media(left_material, right_material,
                      [&](const auto& ml, const auto& mr) { return solver(left, right, ml, mr, wave_speeds); });
  });
}

}  // namespace ep1d
