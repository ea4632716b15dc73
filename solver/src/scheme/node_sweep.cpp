// Step 3 of the operator L at every node (sweeps.hpp): the one dispatch on the Riemann solver and
// its wave speeds; the kernels are nodes.hpp's.
#include "sweeps.hpp"

#include "ep1d/riemann/solvers.hpp"
#include "nodes.hpp"

namespace ep1d::scheme::op {

void sweep_nodes(const Options& o, std::span<const Segment> segs, std::span<const Material> materials,
                 const Boundary& left, const Boundary& right, ConstFaces faces, const Cells& cells, Nodes out) {
  with_riemann_solver(o.riemann, [&](auto solver) {
    with_wave_speeds(o.wave_speeds, [&](auto ws) { solve_nodes(solver, ws, segs, materials, left, right, faces, cells, out); });
  });
}

}  // namespace ep1d::scheme::op
