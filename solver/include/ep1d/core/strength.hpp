// ep1d/core/strength.hpp — strength models (deviatoric response), as value types, and the
// radial return.
//
// References: the paper, eqs. (2.5)-(2.9) (hypo-elastic Hooke law, von Mises in 1D),
// (3.26) (s along a wave), (3.40) (the return map Upsilon), (3.49) (yield densities).
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>
#include <variant>

namespace ep1d {

/// No shear stiffness and no yield: s = 0 always (fluids; the Euler limit).
struct Hydrodynamic {
  static constexpr std::string_view type_name = "hydrodynamic";
};

/// Hypo-elastic, perfectly plastic, von Mises: ds/dt = (4/3) mu du/dx, |s| <= 2 Y0 / 3.
struct ElasticPerfectlyPlastic {
  static constexpr std::string_view type_name = "elastic-perfectly-plastic";
  double shear_modulus = 0.0;   ///< mu, Pa (> 0)
  double yield_strength = 0.0;  ///< Y0, Pa (>= 0), yield stress in simple tension
};

/// Hypo-elastic without yield: ds/dt = (4/3) mu du/dx, no yield surface (Y0 = +infinity). A scene
/// that never yields declares it (a material with shear_modulus and no yield_strength), and every
/// yield check is skipped for it: the choice is made once per run (Medium::plastic()).
struct HypoElastic {
  static constexpr std::string_view type_name = "hypo-elastic";
  double shear_modulus = 0.0;  ///< mu, Pa (> 0)
};

using Strength = std::variant<Hydrodynamic, ElasticPerfectlyPlastic, HypoElastic>;

/// The radial return (3.40): clamp s to the von Mises surface |s| <= 2 Y0 / 3.
[[nodiscard]] constexpr double radial_return(double s, double yield_strength) noexcept {
  const double s_yield = 2.0 * yield_strength / 3.0;
  return std::clamp(s, -s_yield, s_yield);
}

/// ln(rho_to / rho_from) without forming the ratio: 2 atanh(z), z = (rho_to - rho_from) / (rho_to +
/// rho_from), summed as its series when |z| <= 1/16 (|ln| <= 0.125: every elastic path in a metal,
/// where (4/3) mu |ln| <= 2 Y0 / 3 keeps |ln| below ~1e-2), std::log otherwise. With z^2 <= 2^-8 the
/// terms through z^13/13 leave a remainder below 2^-56 / 15 relative, so the result is as accurate as
/// std::log of the ratio, and more so near 1: no rounding of rho_to / rho_from (whose error, times
/// (4/3) mu, was the mu eps scale of the log law). About a third of std::log's cost (the scheme calls
/// it twice per face). verification/suites/core/strength_test.cpp checks it against long-double log.
[[nodiscard]] inline double log_ratio(double to, double from) noexcept {
  const double z = (to - from) / (to + from);
  if (!(std::abs(z) <= 0.0625)) return std::log(to / from);  // also NaN and non-positive inputs
  const double z2 = z * z;
  const double series =
      1.0 + z2 * (1.0 / 3 + z2 * (1.0 / 5 + z2 * (1.0 / 7 + z2 * (1.0 / 9 + z2 * (1.0 / 11 + z2 * (1.0 / 13))))));
  return 2.0 * z * series;
}

/// s after an elastic (no yield) density change rho_from -> rho_to (3.26):
///   s = s_from - (4/3) mu ln(rho_to / rho_from).
[[nodiscard]] inline double elastic_deviator(double s_from, double rho_from, double rho_to,
                                             double shear_modulus) noexcept {
  return s_from - (4.0 / 3.0) * shear_modulus * log_ratio(rho_to, rho_from);
}

/// Density at which an elastic path from (rho_from, s_from) reaches s_target (inverse of (3.26)):
///   rho = rho_from exp(3 (s_from - s_target) / (4 mu)).  With s_target = -+2Y0/3 this is (3.49).
[[nodiscard]] inline double elastic_density_at(double s_target, double s_from, double rho_from,
                                               double shear_modulus) noexcept {
  return rho_from * std::exp(0.75 * (s_from - s_target) / shear_modulus);
}

}  // namespace ep1d
