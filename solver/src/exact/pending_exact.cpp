// Placeholder until the exact solver (issue "Exact elastic-plastic Riemann solver") lands:
// the entry points exist so that every solver kind and strategy links, and they refuse clearly.
#include "ep1d/core/error.hpp"
#include "ep1d/riemann/exact_adapter.hpp"
#include "ep1d/riemann/hllce.hpp"
#include "ep1d/riemann/mhllcep.hpp"

namespace ep1d {

RiemannResult exact_riemann_result(const State&, const State&, const Material&, const Material&) {
  throw InputError("solver", "the exact Riemann solver is not part of this build yet");
}
RiemannResult mhllcep_exact_shock(const State&, const State&, const Material&, const Material&) {
  throw InputError("wave_speeds", "the exact-shock strategy needs the exact solver, not part of this build yet");
}
RiemannResult hllce_exact_shock(const State&, const State&, const Material&, const Material&) {
  throw InputError("wave_speeds", "the exact-shock strategy needs the exact solver, not part of this build yet");
}

}  // namespace ep1d
