// ep1d/core/material.hpp — a material is an EOS plus a strength model, validated once.
//
// References: the paper, (3.5) (sound speeds); MODEL.md section 1 (c_pl), section 2 item 5
// (the physical copper and aluminium parameters).
//
// `Material` is the run-time description (variants, name). Kernels never see it: they take a
// `Medium<E>`, the flattened, statically typed view (concrete EOS type E, mu, Y0) that
// `with_medium` builds once per sweep.
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "ep1d/core/eos.hpp"
#include "ep1d/core/inline.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/core/strength.hpp"

namespace ep1d {

struct Material {
  std::string name;  ///< built-in name, or the key the scene gives it
  Eos eos;
  Strength strength;

  [[nodiscard]] double shear_modulus() const noexcept;
  /// Y0; +infinity for HypoElastic (no yield surface), 0 for Hydrodynamic.
  [[nodiscard]] double yield_strength() const noexcept;
  [[nodiscard]] bool has_strength() const noexcept { return !std::holds_alternative<Hydrodynamic>(strength); }
  [[nodiscard]] bool can_yield() const noexcept { return std::holds_alternative<ElasticPerfectlyPlastic>(strength); }
};

/// Validating factories: each throws InputError naming the field (relative to `path`) when a
/// parameter is unphysical (rho0 > 0, a0 > 0, gamma0 > 0, s >= 0, gamma > 1, p_inf >= 0, mu >= 0,
/// Y0 >= 0, all finite).
[[nodiscard]] MieGruneisen make_mie_gruneisen(double rho0, double a0, double gamma0, double hugoniot_slope,
                                              const std::string& path = "eos");
[[nodiscard]] IdealGas make_ideal_gas(double gamma, const std::string& path = "eos");
[[nodiscard]] StiffenedGas make_stiffened_gas(double gamma, double p_inf, const std::string& path = "eos");
/// mu = 0 and Y0 = 0 give Hydrodynamic; mu > 0 gives ElasticPerfectlyPlastic; mu = 0 with Y0 > 0
/// is rejected (a yield strength without shear stiffness never acts, so it is a mistake).
[[nodiscard]] Strength make_strength(double shear_modulus, double yield_strength, const std::string& path = "");
/// HypoElastic (no yield surface); mu > 0.
[[nodiscard]] Strength make_hypo_elastic(double shear_modulus, const std::string& path = "");

/// Built-in materials (MODEL.md section 2 item 5, from Wilkins 1963 / Udaykumar et al. 2003):
/// copper, aluminium; plus the further metals listed in builtin_material_names().
[[nodiscard]] std::span<const std::string_view> builtin_material_names() noexcept;
/// Throws InputError(path) for an unknown name, listing the known ones.
[[nodiscard]] const Material& builtin_material(std::string_view name, const std::string& path = "material");

// ---- The kernel view --------------------------------------------------------------------------

template <LinearEos E>
struct Medium {
  E eos;
  double mu = 0.0;  ///< shear modulus (0 for a fluid)
  double Y0 = 0.0;  ///< yield strength (0 for a fluid, +infinity for a hypo-elastic solid)
  bool strength = false;  ///< false: Hydrodynamic (s stays 0, no yield logic)

  [[nodiscard]] double s_yield() const noexcept { return 2.0 * Y0 / 3.0; }
  /// A yield surface exists (ElasticPerfectlyPlastic): the yield checks are needed at all.
  [[nodiscard]] bool plastic() const noexcept { return strength && Y0 < std::numeric_limits<double>::infinity(); }
};

/// Calls f(Medium<E>) with the concrete EOS type of `m`.
template <class F>
decltype(auto) with_medium(const Material& m, F&& f) {
  const double mu = m.shear_modulus();
  const double y0 = m.yield_strength();
  const bool str = m.has_strength();
  return std::visit(
      [&](const auto& eos) -> decltype(auto) {
        using E = std::remove_cvref_t<decltype(eos)>;
        return f(Medium<E>{eos, mu, y0, str});
      },
      m.eos);
}

/// Calls f(Medium<EL>, Medium<ER>) with both concrete EOS types.
template <class F>
decltype(auto) with_media(const Material& left, const Material& right, F&& f) {
  return with_medium(left, [&](const auto& ml) -> decltype(auto) {
    return with_medium(right, [&](const auto& mr) -> decltype(auto) { return f(ml, mr); });
  });
}

/// The run-time description of a kernel view (for the few non-hot paths that need a Material).
/// The primitive state with its specific internal energy (what the Riemann and exact solvers need).
template <LinearEos E>
[[nodiscard]] EP1D_INLINE ThermoState with_energy(const Medium<E>& m, const State& w) noexcept {
  return {w.rho, w.u, w.p, w.s, internal_energy(m.eos, w.rho, w.p)};
}

template <LinearEos E>
[[nodiscard]] Material to_material(const Medium<E>& m) {
  Strength strength = Hydrodynamic{};
  if (m.plastic()) strength = ElasticPerfectlyPlastic{m.mu, m.Y0};
  else if (m.strength) strength = HypoElastic{m.mu};
  return Material{std::string(E::type_name), Eos{m.eos}, strength};
}

// ---- Sound speeds (3.5) -----------------------------------------------------------------------

/// S^2 = a^2 - (dp/de) s / rho^2: the longitudinal speed without the shear term, i.e. the plastic
/// sound speed c_pl^2 of MODEL.md section 1.
/// The same, with the EOS coefficients l = linear(w.rho) and e already at hand (no repeated EOS work).
[[nodiscard]] inline double plastic_sound_speed2(const LinearInE& l, const State& w, double e) noexcept {
  return l.dA_drho + l.dB_drho * e + (w.p - w.s) * l.B / (w.rho * w.rho);
}
template <LinearEos E>
[[nodiscard]] inline double plastic_sound_speed2(const Medium<E>& m, const State& w) noexcept {
  const LinearInE l = m.eos.linear(w.rho);
  return plastic_sound_speed2(l, w, (w.p - l.A) / l.B);
}

/// Longitudinal elastic sound speed squared (3.5): c^2 = a^2 - (dp/de) s / rho^2 + 4 mu / (3 rho).
template <LinearEos E>
[[nodiscard]] inline double elastic_sound_speed2(const Medium<E>& m, const State& w) noexcept {
  return plastic_sound_speed2(m, w) + (4.0 / 3.0) * m.mu / w.rho;
}

/// True when |s| is on the yield surface, to round-off (MODEL.md section 2 item 10). A deviator that
/// went through (3.26) carries an absolute error ~ mu eps (the log of a ratio near 1 times
/// (4/3) mu), so the band is 1e-12 (s_yield + mu): ~0.05 Pa for copper, far below any physical s.
template <LinearEos E>
[[nodiscard]] inline bool at_yield(const Medium<E>& m, double s) noexcept {
  constexpr double tol = 1e-12;
  return m.plastic() && std::abs(s) >= m.s_yield() - tol * (m.s_yield() + m.mu);
}

}  // namespace ep1d
