// ep1d/scheme/mesh.hpp — the Lagrangian mesh: node positions and, per cell, mass, momentum, total
// energy, deviatoric stress and a material marker. Structure of arrays.
//
// References: the paper, section 4 ((4.3): cell averages; (4.10): V_i = x_{i+1/2} - x_{i-1/2};
// (4.16): the material marker Mrk); MODEL.md section 2 item 12 (third-order initial data: cell
// averages of rho, rho u, rho E and s by Gauss quadrature).
//
// Storage is integrated over the cell (mass m_i, momentum m_i u_i, energy m_i E_i), so the update
// (4.4) is d(m u)_i/dt = sigma*_{i+1/2} - sigma*_{i-1/2} and the mass never changes. Cells of one
// material form contiguous segments (Lagrangian: the marker never moves); the scheme dispatches on
// the EOS once per segment and treats segment ends as interfaces (4.1.3) or boundaries.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ep1d/scheme/scene.hpp"

namespace ep1d::scheme {

/// Cells [begin, end) of one material (index into Scene::materials).
struct Segment {
  std::size_t begin = 0, end = 0;
  std::size_t material = 0;
};

struct Mesh {
  std::vector<double> x;         ///< N + 1 node positions, m
  std::vector<double> mass;      ///< N cell masses per unit area, kg/m^2 (constant)
  std::vector<double> momentum;  ///< N, m_i u_i
  std::vector<double> energy;    ///< N, m_i E_i (E = e + u^2/2; elastic energy excluded)
  std::vector<double> s;         ///< N, deviatoric stress s_xx (cell average)
  std::vector<std::uint32_t> material;  ///< N, the marker (4.16)
  std::vector<Segment> segments;        ///< maximal runs of one material, left to right

  [[nodiscard]] std::size_t cells() const noexcept { return mass.size(); }
  [[nodiscard]] double dx(std::size_t i) const noexcept { return x[i + 1] - x[i]; }
};

/// Nodes uniform within each layer; cell averages exact for constant data and by 5-point
/// Gauss-Legendre quadrature of (rho, rho u, rho E, s) for the sine form (MODEL.md 2.12; the
/// quadrature error, O(dx^10) relative, is far below the scheme's). Validates every cell's
/// state (io-independent checks: rho > 0, c^2 > 0, |s| within yield) and throws InputError naming
/// "layers[k].initial" for a bad one.
[[nodiscard]] Mesh build_mesh(const Scene& scene);

/// Rebuilds the segment list from the marker (after building a mesh by hand, e.g. in tests).
void rebuild_segments(Mesh& mesh);

}  // namespace ep1d::scheme
