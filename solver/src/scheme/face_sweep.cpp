// Step 2 of the operator L over every segment (sweeps.hpp): the one dispatch on the reconstruction,
// then each segment's EOS; the kernels are faces.hpp's.
#include "sweeps.hpp"

namespace ep1d::scheme::op {

void sweep_faces(const Options& o, std::span<const Segment> segs, std::span<const Material> materials,
                 const Boundary& left, const Boundary& right, const Cells& cells, Stencil st, Faces out) {
  with_reconstruction(o, [&](auto recon) {
    for (const Segment& seg : segs)
      with_medium(materials[seg.material], [&](const auto& m) {
        reconstruct(m, cells, seg, segment_end(cells.material, seg, Side::left, left, right),
                    segment_end(cells.material, seg, Side::right, left, right), st, o.flattening, out, recon);
      });
  });
}

}  // namespace ep1d::scheme::op
