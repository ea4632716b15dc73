// Building the Lagrangian mesh from a scene (scheme/mesh.hpp).
// References: the paper (4.3), (4.16); MODEL.md section 2 item 12 (Gauss-quadrature cell averages).
#include "ep1d/scheme/mesh.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "ep1d/core/error.hpp"

namespace ep1d::scheme {
namespace {

// 5-point Gauss-Legendre on [-1, 1] (exact for polynomials of degree 9).
constexpr std::array<double, 5> kGaussX{0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                        0.9061798459386640};
constexpr std::array<double, 5> kGaussW{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                        0.2369268850561891, 0.2369268850561891};

/// The checks of io::validate_state, repeated here so that the scheme does not depend on io.
void check_state(const State& w, const Material& mat, const std::string& path, double x) {
  const auto fail = [&](const std::string& what) {
    throw InputError(path, what + " at x = " + format_number(x) + " (rho = " + format_number(w.rho) + ", u = " + format_number(w.u) +
                               ", p = " + format_number(w.p) + ", s_xx = " + format_number(w.s) + ")");
  };
  if (!(std::isfinite(w.rho) && w.rho > 0)) fail("expected a finite density > 0");
  if (!std::isfinite(w.u) || !std::isfinite(w.p) || !std::isfinite(w.s)) fail("expected finite values");
  with_medium(mat, [&](const auto& m) {
    if (!(w.rho < m.eos.rho_max())) fail("density at or beyond the EOS singularity " + format_number(m.eos.rho_max()));
    if (!m.strength && w.s != 0.0) fail("s_xx must be 0 for a fluid");
    if (m.strength && std::abs(w.s) > m.s_yield() * (1.0 + 1e-9)) fail("|s_xx| beyond the yield surface 2 Y0 / 3");
    const double c2 = elastic_sound_speed2(m, w);
    if (!(c2 > 0.0) || !std::isfinite(c2)) fail("no real sound speed (c^2 = " + format_number(c2) + ")");
  });
}

}  // namespace

void rebuild_segments(Mesh& mesh) {
  mesh.segments.clear();
  const std::size_t n = mesh.cells();
  for (std::size_t i = 0; i < n; ++i) {
    if (mesh.segments.empty() || mesh.segments.back().material != mesh.material[i])
      mesh.segments.push_back({i, i + 1, mesh.material[i]});
    else
      mesh.segments.back().end = i + 1;
  }
}

Mesh build_mesh(const Scene& scene) {
  Mesh mesh;
  const std::size_t n = scene.total_cells();
  mesh.x.reserve(n + 1);
  mesh.mass.reserve(n);
  mesh.momentum.reserve(n);
  mesh.energy.reserve(n);
  mesh.s.reserve(n);
  mesh.material.reserve(n);
  for (std::size_t k = 0; k < scene.layers.size(); ++k) {
    const Layer& layer = scene.layers[k];
    const Material& mat = scene.materials.at(layer.material);
    const std::string path = "layers[" + std::to_string(k) + "].initial";
    const double h = (layer.x1 - layer.x0) / double(layer.cells);
    if (mesh.x.empty()) mesh.x.push_back(layer.x0);
    with_medium(mat, [&](const auto& m) {
      for (std::size_t j = 0; j < layer.cells; ++j) {
        const double xl = layer.x0 + double(j) * h;
        const double xr = j + 1 == layer.cells ? layer.x1 : layer.x0 + double(j + 1) * h;
        const double dx = xr - xl;
        double mass = 0.0, mom = 0.0, en = 0.0, s_int = 0.0;
        if (layer.initial.is_constant()) {
          const State w = layer.initial.at(xl);
          check_state(w, mat, path, 0.5 * (xl + xr));
          mass = w.rho * dx;
          mom = mass * w.u;
          en = mass * (internal_energy(m.eos, w.rho, w.p) + 0.5 * w.u * w.u);
          s_int = w.s * dx;
        } else {
          // Cell averages of the conserved variables and of s (MODEL.md 2.12).
          for (std::size_t g = 0; g < kGaussX.size(); ++g) {
            const double xg = 0.5 * (xl + xr) + 0.5 * dx * kGaussX[g];
            const double wg = 0.5 * dx * kGaussW[g];
            const State w = layer.initial.at(xg);
            check_state(w, mat, path, xg);
            mass += wg * w.rho;
            mom += wg * w.rho * w.u;
            en += wg * w.rho * (internal_energy(m.eos, w.rho, w.p) + 0.5 * w.u * w.u);
            s_int += wg * w.s;
          }
        }
        mesh.x.push_back(xr);
        mesh.mass.push_back(mass);
        mesh.momentum.push_back(mom);
        mesh.energy.push_back(en);
        mesh.s.push_back(s_int / dx);
        mesh.material.push_back(static_cast<std::uint32_t>(layer.material));
      }
    });
  }
  rebuild_segments(mesh);
  return mesh;
}

}  // namespace ep1d::scheme
