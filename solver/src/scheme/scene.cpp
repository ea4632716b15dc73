// Scene utilities (scheme/scene.hpp): --cells rescaling, material identity.
#include "ep1d/scheme/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <type_traits>

#include "ep1d/core/error.hpp"

namespace ep1d::scheme {

void scale_cells(Scene& scene, std::size_t total) {
  const std::size_t k = scene.layers.size();
  if (total < k)
    throw InputError("--cells", "expected at least one cell per layer (" + std::to_string(k) + " layers), got " +
                                    std::to_string(total));
  double length = 0.0;
  for (const auto& l : scene.layers) length += l.x1 - l.x0;
  // Largest remainder: floor of the ideal share (at least 1), then the leftover cells go to the
  // layers with the largest fractional parts (ties to the left).
  std::vector<double> ideal(k), frac(k);
  std::size_t used = 0;
  for (std::size_t i = 0; i < k; ++i) {
    ideal[i] = double(total) * (scene.layers[i].x1 - scene.layers[i].x0) / length;
    const auto base = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(ideal[i] + 1e-9)));
    scene.layers[i].cells = base;
    frac[i] = ideal[i] - double(base);
    used += base;
  }
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  while (used != total) {
    if (used < total) {
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return frac[a] > frac[b]; });
      ++scene.layers[order[0]].cells;
      frac[order[0]] -= 1.0;
      ++used;
    } else {
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return frac[a] < frac[b]; });
      for (std::size_t i : order)
        if (scene.layers[i].cells > 1) {
          --scene.layers[i].cells;
          frac[i] += 1.0;
          --used;
          break;
        }
    }
  }
}

bool same_parameters(const Material& a, const Material& b) {
  if (a.shear_modulus() != b.shear_modulus() || a.yield_strength() != b.yield_strength() ||
      a.has_strength() != b.has_strength() || a.eos.index() != b.eos.index())
    return false;
  return std::visit(
      [&](const auto& ea) {
        using E = std::remove_cvref_t<decltype(ea)>;
        const E& eb = std::get<E>(b.eos);
        if constexpr (std::is_same_v<E, MieGruneisen>)
          return ea.rho0 == eb.rho0 && ea.a0 == eb.a0 && ea.gamma0 == eb.gamma0 && ea.hugoniot_slope == eb.hugoniot_slope;
        else if constexpr (std::is_same_v<E, IdealGas>)
          return ea.gamma == eb.gamma;
        else
          return ea.gamma == eb.gamma && ea.p_inf == eb.p_inf;
      },
      a.eos);
}

}  // namespace ep1d::scheme
