// ep1d/core/state.hpp — the primitive state of a 1D elastic-plastic solid.
//
// References: Liu, Cheng & Li (2019), "the paper": eqs. (2.1)-(2.3). Conventions: solver/CONVENTIONS.md.
//   sigma = -p + s   (2.3), Cauchy stress along x, tension positive; s is the deviatoric stress s_xx.
#pragma once

namespace ep1d {

/// Primitive state W = (rho, u, p, s). SI units: kg/m^3, m/s, Pa, Pa.
struct State {
  double rho = 0.0;  ///< density
  double u = 0.0;    ///< velocity
  double p = 0.0;    ///< hydrostatic pressure
  double s = 0.0;    ///< deviatoric stress s_xx (never anything else)

  /// Cauchy stress sigma = -p + s (2.3).
  [[nodiscard]] constexpr double sigma() const noexcept { return -p + s; }
  friend constexpr bool operator==(const State&, const State&) = default;
};

/// A state together with its specific internal energy e (J/kg), as Riemann solvers report star states.
struct ThermoState {
  double rho = 0.0;
  double u = 0.0;
  double p = 0.0;
  double s = 0.0;
  double e = 0.0;
  [[nodiscard]] constexpr double sigma() const noexcept { return -p + s; }
  [[nodiscard]] constexpr State primitive() const noexcept { return {rho, u, p, s}; }
};

}  // namespace ep1d
