// ep1d/core/eos.hpp — equations of state, as value types.
//
// References: the paper, eq. (2.4) (Mie-Grueneisen) and (3.5) (a^2); solver/MODEL.md
// section 1 (f and f'). Toro (2009), section 1.2 (ideal and stiffened gas).
//
// Every EOS here is linear in the specific internal energy:  p(rho, e) = A(rho) + B(rho) e.
// The exact Hugoniot and the exact solver rely on that form, so it is exposed as `linear(rho)`.
// Kernels are templates over the concrete EOS type; `Eos` (a std::variant) is visited once per
// sweep, never per face. Parameters are validated by the factories in material.hpp, never here.
#pragma once

#include <cmath>
#include <concepts>
#include <limits>
#include <string_view>
#include <type_traits>
#include <variant>

namespace ep1d {

/// p = A + B e, with the rho-derivatives the Jacobian needs.
struct LinearInE {
  double A = 0.0;       ///< Pa
  double B = 0.0;       ///< (dp/de)_rho = rho * Grueneisen Gamma, kg/m^3
  double dA_drho = 0.0;
  double dB_drho = 0.0;
};

/// Mie-Grueneisen (2.4): p = rho0 a0^2 f(eta) + rho0 Gamma0 e, eta = rho/rho0,
///   f(eta)  = (eta-1)(eta - Gamma0(eta-1)/2) / (eta - s(eta-1))^2,
///   f'(eta) = (eta + (s-Gamma0)(eta-1)) / (eta - s(eta-1))^3          (MODEL.md section 1).
/// `hugoniot_slope` is the paper's s (U_s = a0 + s u_p); the name `s` is kept for deviatoric stress.
/// Singular where eta - s(eta-1) = 0, i.e. rho = rho0 s/(s-1) (for s > 1): `rho_max()`.
struct MieGruneisen {
  static constexpr std::string_view type_name = "mie-gruneisen";
  double rho0 = 0.0;            ///< reference density, kg/m^3
  double a0 = 0.0;              ///< bulk sound speed at rho0, m/s
  double gamma0 = 0.0;          ///< Grueneisen coefficient at rho0
  double hugoniot_slope = 0.0;  ///< s in U_s = a0 + s u_p

  [[nodiscard]] double f(double rho) const noexcept {
    const double eta = rho / rho0;
    const double d = eta - hugoniot_slope * (eta - 1.0);
    return (eta - 1.0) * (eta - 0.5 * gamma0 * (eta - 1.0)) / (d * d);
  }
  [[nodiscard]] double df_deta(double rho) const noexcept {
    const double eta = rho / rho0;
    const double d = eta - hugoniot_slope * (eta - 1.0);
    return (eta + (hugoniot_slope - gamma0) * (eta - 1.0)) / (d * d * d);
  }
  /// f and f' share eta - 1 and one reciprocal of the denominator (the kernels' most frequent call).
  [[nodiscard]] LinearInE linear(double rho) const noexcept {
    const double eta = rho / rho0;
    const double x = eta - 1.0;
    const double inv_d = 1.0 / (eta - hugoniot_slope * x);
    const double inv_d2 = inv_d * inv_d;
    return {rho0 * a0 * a0 * (x * (eta - 0.5 * gamma0 * x)) * inv_d2, rho0 * gamma0,
            a0 * a0 * (eta + (hugoniot_slope - gamma0) * x) * (inv_d2 * inv_d), 0.0};
  }
  [[nodiscard]] double rho_max() const noexcept {
    return hugoniot_slope > 1.0 ? rho0 * hugoniot_slope / (hugoniot_slope - 1.0)
                                : std::numeric_limits<double>::infinity();
  }
};

/// Ideal gas (gamma-law): p = (gamma-1) rho e.
struct IdealGas {
  static constexpr std::string_view type_name = "ideal-gas";
  double gamma = 1.4;

  [[nodiscard]] LinearInE linear(double rho) const noexcept {
    return {0.0, (gamma - 1.0) * rho, 0.0, gamma - 1.0};
  }
  [[nodiscard]] double rho_max() const noexcept { return std::numeric_limits<double>::infinity(); }
};

/// Stiffened gas: p = (gamma-1) rho e - gamma p_inf.
struct StiffenedGas {
  static constexpr std::string_view type_name = "stiffened-gas";
  double gamma = 4.4;
  double p_inf = 0.0;  ///< Pa

  [[nodiscard]] LinearInE linear(double rho) const noexcept {
    return {-gamma * p_inf, (gamma - 1.0) * rho, 0.0, gamma - 1.0};
  }
  [[nodiscard]] double rho_max() const noexcept { return std::numeric_limits<double>::infinity(); }
};

using Eos = std::variant<MieGruneisen, IdealGas, StiffenedGas>;

template <class E>
concept LinearEos = requires(const E& eos, double rho) {
  { eos.linear(rho) } -> std::same_as<LinearInE>;
  { eos.rho_max() } -> std::same_as<double>;
  E::type_name;
};

// ---- Thermodynamics common to every linear-in-e EOS -------------------------------------------

/// p(rho, e) = A + B e.
template <LinearEos E>
[[nodiscard]] inline double pressure(const E& eos, double rho, double e) noexcept {
  const LinearInE l = eos.linear(rho);
  return l.A + l.B * e;
}

/// e(rho, p) = (p - A) / B (the inverse of (2.4); the paper's (3.57)).
template <LinearEos E>
[[nodiscard]] inline double internal_energy(const E& eos, double rho, double p) noexcept {
  const LinearInE l = eos.linear(rho);
  return (p - l.A) / l.B;
}

/// Squared bulk sound speed (3.5): a^2 = (dp/drho)_e + (p/rho^2) (dp/de)_rho.
template <LinearEos E>
[[nodiscard]] inline double bulk_sound_speed2(const E& eos, double rho, double p) noexcept {
  const LinearInE l = eos.linear(rho);
  const double e = (p - l.A) / l.B;
  return l.dA_drho + l.dB_drho * e + p * l.B / (rho * rho);
}

[[nodiscard]] inline double pressure(const Eos& eos, double rho, double e) {
  return std::visit([&](const auto& x) { return pressure(x, rho, e); }, eos);
}
[[nodiscard]] inline double internal_energy(const Eos& eos, double rho, double p) {
  return std::visit([&](const auto& x) { return internal_energy(x, rho, p); }, eos);
}
[[nodiscard]] inline std::string_view eos_type_name(const Eos& eos) {
  return std::visit([](const auto& x) { return std::remove_cvref_t<decltype(x)>::type_name; }, eos);
}

}  // namespace ep1d
