// Material factories and the built-in material table.
// References: MODEL.md section 2 item 5 (copper, aluminium: Wilkins 1963; Udaykumar et al. 2003);
// D. J. Steinberg, "Equation of state and strength properties of selected materials",
// LLNL UCRL-MA-106439 (1996) (tantalum, stainless steel 304, tungsten, lead, beryllium, nickel,
// molybdenum: rho0, C0 -> a0, S1 -> s, Gamma0, G0 -> mu, Y0; the scene families span them).
#include "ep1d/core/material.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "ep1d/core/error.hpp"
#include "ep1d/core/suggest.hpp"

namespace ep1d {
namespace {

std::string join(const std::string& path, const char* field) {
  return path.empty() ? std::string(field) : path + "." + field;
}

void check(bool ok, const std::string& path, const char* field, const char* expected, double v) {
  if (!ok) throw InputError(join(path, field), std::string("expected ") + expected + ", got " + format_number(v));
}

}  // namespace

double Material::shear_modulus() const noexcept {
  if (const auto* epp = std::get_if<ElasticPerfectlyPlastic>(&strength)) return epp->shear_modulus;
  if (const auto* he = std::get_if<HypoElastic>(&strength)) return he->shear_modulus;
  return 0.0;
}

double Material::yield_strength() const noexcept {
  if (const auto* epp = std::get_if<ElasticPerfectlyPlastic>(&strength)) return epp->yield_strength;
  if (std::holds_alternative<HypoElastic>(strength)) return std::numeric_limits<double>::infinity();
  return 0.0;
}

MieGruneisen make_mie_gruneisen(double rho0, double a0, double gamma0, double slope, const std::string& path) {
  check(std::isfinite(rho0) && rho0 > 0, path, "rho0", "a finite number > 0", rho0);
  check(std::isfinite(a0) && a0 > 0, path, "a0", "a finite number > 0", a0);
  check(std::isfinite(gamma0) && gamma0 > 0, path, "gamma0", "a finite number > 0", gamma0);
  check(std::isfinite(slope) && slope >= 0, path, "s", "a finite number >= 0", slope);
  return MieGruneisen{rho0, a0, gamma0, slope};
}

IdealGas make_ideal_gas(double gamma, const std::string& path) {
  check(std::isfinite(gamma) && gamma > 1, path, "gamma", "a finite number > 1", gamma);
  return IdealGas{gamma};
}

StiffenedGas make_stiffened_gas(double gamma, double p_inf, const std::string& path) {
  check(std::isfinite(gamma) && gamma > 1, path, "gamma", "a finite number > 1", gamma);
  check(std::isfinite(p_inf) && p_inf >= 0, path, "p_inf", "a finite number >= 0", p_inf);
  return StiffenedGas{gamma, p_inf};
}

Strength make_strength(double mu, double y0, const std::string& path) {
  check(std::isfinite(mu) && mu >= 0, path, "shear_modulus", "a finite number >= 0", mu);
  check(std::isfinite(y0) && y0 >= 0, path, "yield_strength", "a finite number >= 0", y0);
  if (mu == 0.0) {
    check(y0 == 0.0, path, "yield_strength", "0 when shear_modulus is 0 (a fluid has no yield strength)", y0);
    return Hydrodynamic{};
  }
  return ElasticPerfectlyPlastic{mu, y0};
}

Strength make_hypo_elastic(double mu, const std::string& path) {
  check(std::isfinite(mu) && mu > 0, path, "shear_modulus", "a finite number > 0 (a hypo-elastic solid)", mu);
  return HypoElastic{mu};
}

namespace {

struct Builtin {
  std::string_view name;
  double rho0, a0, gamma0, slope, mu, y0;
};

// rho0 [kg/m^3], a0 [m/s], Gamma0, s, mu [Pa], Y0 [Pa].
constexpr std::array<Builtin, 9> kBuiltins{{
    {"copper", 8930.0, 3940.0, 2.0, 1.49, 4.5e10, 9.0e7},         // MODEL.md 2.5 (paper 5.2)
    {"aluminium", 2785.0, 5328.0, 2.0, 1.338, 2.76e10, 3.0e8},    // MODEL.md 2.5 (paper 5.3)
    {"tantalum", 16690.0, 3414.0, 1.67, 1.201, 6.9e10, 7.7e8},    // Steinberg 1996
    {"steel-304", 7900.0, 4570.0, 1.93, 1.49, 7.7e10, 3.4e8},     // Steinberg 1996 (SS 304)
    {"tungsten", 19300.0, 4029.0, 1.67, 1.237, 1.6e11, 2.2e9},    // Steinberg 1996 (hard)
    {"lead", 11340.0, 2006.0, 2.74, 1.429, 8.6e9, 8.0e6},         // Steinberg 1996 (soft, weak)
    {"beryllium", 1850.0, 7998.0, 1.11, 1.124, 1.51e11, 3.3e8},   // Steinberg 1996 (light, stiff)
    {"nickel", 8900.0, 4650.0, 1.93, 1.445, 8.55e10, 1.4e8},      // Steinberg 1996
    {"molybdenum", 10200.0, 5143.0, 1.59, 1.255, 1.25e11, 1.6e9}, // Steinberg 1996
}};

constexpr std::array<std::string_view, kBuiltins.size()> kBuiltinNames = [] {
  std::array<std::string_view, kBuiltins.size()> n{};
  for (std::size_t i = 0; i < kBuiltins.size(); ++i) n[i] = kBuiltins[i].name;
  return n;
}();

const std::array<Material, kBuiltins.size()>& builtin_table() {
  static const std::array<Material, kBuiltins.size()> table = [] {
    std::array<Material, kBuiltins.size()> t;
    for (std::size_t i = 0; i < kBuiltins.size(); ++i) {
      const Builtin& b = kBuiltins[i];
      t[i] = Material{std::string(b.name), make_mie_gruneisen(b.rho0, b.a0, b.gamma0, b.slope),
                      make_strength(b.mu, b.y0)};
    }
    return t;
  }();
  return table;
}

}  // namespace

std::span<const std::string_view> builtin_material_names() noexcept { return kBuiltinNames; }

const Material& builtin_material(std::string_view name, const std::string& path) {
  const auto& table = builtin_table();
  for (const Material& m : table)
    if (m.name == name) return m;
  std::string known;
  for (std::size_t i = 0; i < kBuiltinNames.size(); ++i) {
    if (i) known += ", ";
    known += '"';
    known += kBuiltinNames[i];
    known += '"';
  }
  throw InputError(path, "unknown material \"" + std::string(name) + "\"; built-in materials are " + known +
                             ", or give an object {\"eos\": {...}, \"shear_modulus\", \"yield_strength\"}" +
                             did_you_mean(name, kBuiltinNames));
}

}  // namespace ep1d
