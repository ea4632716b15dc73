// ep1d/exact/waves.hpp — the vocabulary of an exact solution: wave kinds, sides, one wave with the
// states on either side of it, and the exact solver's named tolerances. The wave-curve machinery
// that produces them (quadrature, root finding, Chebyshev fan panels) is private to solver/src/exact
// (wave_curve.hpp there).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>

#include "ep1d/core/registry.hpp"
#include "ep1d/core/state.hpp"

namespace ep1d::exact {

// ---- Wave kinds (registry-style name table) ---------------------------------------------------
enum class WaveKind {
  shock,              ///< hydrodynamic shock (no strength)
  rarefaction,        ///< hydrodynamic isentropic fan
  elastic_shock,      ///< elastic shock, or the elastic precursor of a plastic shock
  plastic_shock,      ///< plastic shock behind a precursor, or from an already-yielded state
  overdriven_shock,   ///< single plastic shock that has overtaken its precursor (s = -s_y behind)
  elastic_rarefaction,
  plastic_rarefaction,
  contact,            ///< material interface / contact discontinuity
  boundary,           ///< piston or free surface of a half problem
};
inline constexpr std::array<Choice<WaveKind>, 9> kWaveKinds{{
    {"shock", WaveKind::shock, "hydrodynamic shock (Rankine-Hugoniot)"},
    {"rarefaction", WaveKind::rarefaction, "hydrodynamic isentropic fan"},
    {"elastic-shock", WaveKind::elastic_shock, "elastic shock (or elastic precursor), s by (3.26)"},
    {"plastic-shock", WaveKind::plastic_shock, "plastic shock, s = -2Y0/3 behind"},
    {"overdriven-shock", WaveKind::overdriven_shock, "single plastic shock faster than the elastic precursor would be"},
    {"elastic-rarefaction", WaveKind::elastic_rarefaction, "elastic fan, elastic c, s by (3.26)"},
    {"plastic-rarefaction", WaveKind::plastic_rarefaction, "plastic fan, plastic c, s = +-2Y0/3"},
    {"contact", WaveKind::contact, "contact / material interface: u and sigma continuous"},
    {"boundary", WaveKind::boundary, "piston (imposed u) or free surface (imposed sigma)"},
}};
constexpr std::span<const Choice<WaveKind>> choices(WaveKind) noexcept { return kWaveKinds; }
constexpr std::string_view choice_kind(WaveKind) noexcept { return "wave kind"; }

[[nodiscard]] constexpr bool is_fan(WaveKind k) noexcept {
  return k == WaveKind::rarefaction || k == WaveKind::elastic_rarefaction || k == WaveKind::plastic_rarefaction;
}

enum class Side { left, right };
[[nodiscard]] constexpr double family_sign(Side s) noexcept { return s == Side::left ? -1.0 : 1.0; }
[[nodiscard]] constexpr const char* side_name(Side s) noexcept { return s == Side::left ? "left" : "right"; }

/// One wave of one side: a jump (head == tail == speed) or a fan (head ahead, tail behind).
struct Wave {
  WaveKind kind = WaveKind::contact;
  double head = 0.0;  ///< speed of the leading edge (== speed for a jump)
  double tail = 0.0;  ///< speed of the trailing edge (== speed for a jump)
  ThermoState ahead;  ///< state the wave moves into
  ThermoState behind; ///< state behind the wave (towards the contact)
  [[nodiscard]] double speed() const noexcept { return head; }
};

// ---- Numerical settings: every tolerance and iteration limit, named ---------------------------
struct Tolerances {
  static constexpr int root_bits = std::numeric_limits<double>::digits - 2;  ///< toms748 on densities (4 ulp)
  static constexpr double sigma_rel = 2e-15;        ///< outer root in sigma*: |a - b| <= sigma_rel * scale (~9 ulp; toms748 cannot always split a 3-ulp bracket)
  static constexpr std::uintmax_t max_iter = 200;   ///< per toms748 call
  /// On Boost's raw |K15 - G7| estimate, relative to the L1 norm. K15 is far more accurate than that
  /// estimate on analytic integrands (QUADPACK's calibration (200 r)^1.5 gives ~3e-12 for r = 1e-10),
  /// and the bound must stay above the integrand's round-off noise (~1e-12 of L1 near rho0, where
  /// f(eta) ~ eta - 1 cancels), else the panels double to the limit on noise.
  static constexpr double quad_tol = 1e-10;
  static constexpr unsigned quad_max_panels = 64;   ///< panel doubling limit of the composite quadrature
  static constexpr double min_density_ratio = 1e-9; ///< tension end of a curve (vacuum for a gas)
  /// A jump with |tau| rho_a below this takes the acoustic-limit mass flux (hugoniot): the secant's
  /// round-off error ~eps/|tau rho_a| and the tangent's error ~|tau rho_a| balance near 1e-8.
  static constexpr double weak_jump = 1e-8;
  // The fast path (Newton with analytic slopes; fans on Chebyshev panels):
  static constexpr double rho_step = 4.0 * std::numeric_limits<double>::epsilon();  ///< inner Newton stops at |d rho| <= 4 ulp
  static constexpr double sigma_step = 4.0 * std::numeric_limits<double>::epsilon(); ///< outer Newton stops at |d sigma| <= 4 ulp of the stress scale
  /// Fan panels: the three highest Chebyshev coefficients of each integrand below 16 eps of its scale
  /// (the integrand's own round-off is ~eps of that scale, and the quadrature error is far below the tail).
  static constexpr double cheb_tail = 16.0 * std::numeric_limits<double>::epsilon();
  static constexpr unsigned fan_max_panels = 32;    ///< panels per fan curve (a doubling sequence reaches y = -20 in < 10)
  static constexpr double fan_max_panel = 4.0;      ///< longest panel in y = ln(rho/rho_a)
};

}  // namespace ep1d::exact
