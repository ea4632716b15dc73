// The two sweeps of the operator L that depend on the scheme's choices (lagrangian.cpp), each
// dispatched once per call on the options and compiled in its own translation unit:
//   sweep_faces  Step 2, the face states of every segment   (face_sweep.cpp, the kernels in faces.hpp)
//   sweep_nodes  Step 3, the Riemann problem at every node  (node_sweep.cpp, the kernels in nodes.hpp)
// Inside each, the loops over cells and faces are statically typed (the reconstruction, or the
// Riemann solver and its wave speeds, and the EOS of each segment as template arguments). The
// choices enter the two sweeps separately, so the reconstructions and the solver x wave-speed pairs
// are each instantiated once, not as their product.
#pragma once

#include <span>

#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "faces.hpp"
#include "sweep_data.hpp"

namespace ep1d::scheme::op {

/// Step 2: the face states of every segment from its cells and the ghosts beyond its ends (the
/// segment ends of `cells.material` and the boundaries): the reconstruction, weights, variables,
/// mesh coefficients and flattening of `o`. Reads the cells; uses the stencil as scratch; writes
/// every face (N + 1 each).
void sweep_faces(const Options& o, std::span<const Segment> segs, std::span<const Material> materials,
                 const Boundary& left, const Boundary& right, const Cells& cells, Stencil st, Faces out);

/// Step 3: every node's u* and sigma* (4.2) from the face states, with the Riemann solver and wave
/// speeds of `o`: inside the segments, at the interfaces (the two-material problem, 4.1.3) and at
/// the boundaries by their rules. Reads the faces and cells (a retry takes the cells' averages);
/// writes every node (N + 1 each).
void sweep_nodes(const Options& o, std::span<const Segment> segs, std::span<const Material> materials,
                 const Boundary& left, const Boundary& right, ConstFaces faces, const Cells& cells, Nodes out);

}  // namespace ep1d::scheme::op
