// ep1d/scheme/scene.hpp — a scene: materials, layers of initial data, boundaries, end time and the
// scheme options. The run-time description a JSON scene file (verification/scenes/*.json) parses
// into (io/scene_json.hpp); the scheme (scheme/run.hpp) runs it.
//
// References: the paper, section 5 (the test problems); MODEL.md section 5 (their completed setups),
// section 2 item 12 (smooth initial data as cell averages by Gauss quadrature).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/registry.hpp"

namespace ep1d::scheme {

/// One initial field: q(x) = mean + amplitude sin(2 pi x / wavelength + phase).
/// A constant has amplitude 0 (the common case); the sine form serves the smooth accuracy test (5.1).
struct Field {
  double mean = 0.0;
  double amplitude = 0.0;
  double wavelength = 1.0;  ///< m (> 0)
  double phase = 0.0;       ///< rad

  [[nodiscard]] bool is_constant() const noexcept { return amplitude == 0.0; }
  [[nodiscard]] double operator()(double x) const noexcept {
    return amplitude == 0.0 ? mean
                            : mean + amplitude * std::sin(2.0 * std::numbers::pi * x / wavelength + phase);
  }
};

struct InitialData {
  Field rho, u, p, s;
  [[nodiscard]] bool is_constant() const noexcept {
    return rho.is_constant() && u.is_constant() && p.is_constant() && s.is_constant();
  }
  [[nodiscard]] State at(double x) const noexcept { return {rho(x), u(x), p(x), s(x)}; }
};

struct Layer {
  std::size_t material = 0;  ///< index into Scene::materials
  double x0 = 0.0, x1 = 0.0;  ///< m, x0 < x1; layers are contiguous and ordered
  std::size_t cells = 0;      ///< >= 1
  InitialData initial;
};

enum class BoundaryKind { periodic, piston, wall, free, transmissive };
inline constexpr std::array<Choice<BoundaryKind>, 5> kBoundaryKinds{{
    {"periodic", BoundaryKind::periodic, "both ends are one node (both sides must say periodic)"},
    {"piston", BoundaryKind::piston, "node velocity imposed (\"u\", m/s); sigma* from the mirror Riemann problem"},
    {"wall", BoundaryKind::wall, "a piston at rest: u* = 0"},
    {"free", BoundaryKind::free, "sigma* = 0; u* from the one-sided (half) Riemann problem"},
    {"transmissive", BoundaryKind::transmissive, "zero-gradient ghost: the Riemann problem between the cell and its copy"},
}};
constexpr std::span<const Choice<BoundaryKind>> choices(BoundaryKind) noexcept { return kBoundaryKinds; }
constexpr std::string_view choice_kind(BoundaryKind) noexcept { return "boundary type"; }

struct Boundary {
  BoundaryKind kind = BoundaryKind::wall;
  double u = 0.0;  ///< the piston velocity (piston only; 0 for a wall)
};

struct Scene {
  std::string name;
  std::string description;
  std::vector<Material> materials;  ///< distinct materials (identical parameters share one entry)
  std::vector<Layer> layers;        ///< ordered left to right, contiguous
  Boundary left, right;
  double t_end = 0.0;  ///< s (> 0)
  Options options;     ///< the resolved scheme (Options{} defaults for keys the scene omits)

  [[nodiscard]] std::size_t total_cells() const noexcept {
    std::size_t n = 0;
    for (const auto& l : layers) n += l.cells;
    return n;
  }
};

/// `--cells N`: rescales every layer's cell count in proportion to its length so that the total is
/// exactly N (largest-remainder rounding, at least one cell per layer). Throws InputError("--cells")
/// when N is smaller than the number of layers.
void scale_cells(Scene& scene, std::size_t total);

/// True when two materials have identical EOS and strength parameters (names ignored): such
/// layers are one material to the interface marker (4.16).
[[nodiscard]] bool same_parameters(const Material& a, const Material& b);

}  // namespace ep1d::scheme
