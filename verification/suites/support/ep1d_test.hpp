// Shared test support: seeded random problems over the built-in metals, relative errors, and
// the ULP-scale tolerances the suites justify against.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ep1d/core/error.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/core/strength.hpp"

namespace ep1d::test {

inline constexpr double kEps = 2.220446049250313e-16;  // DBL_EPSILON

/// |a - b| / max(|a|, |b|, scale): a relative error that stays meaningful near zero.
[[nodiscard]] inline double rel_diff(double a, double b, double scale = 0.0) {
  const double d = std::fmax(std::fmax(std::abs(a), std::abs(b)), scale);
  return d == 0.0 ? 0.0 : std::abs(a - b) / d;
}

/// The message of the InputError that f() throws ("(no error)" when it throws none).
template <class F>
std::string input_error_message(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// The JSON path of the InputError that f() throws ("(no error)" when it throws none).
template <class F>
std::string input_error_path(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.path();
  }
  return "(no error)";
}

/// Which yield regime a random state is drawn from.
enum class Regime { elastic, at_yield_compression, at_yield_tension };

struct Problem {
  State left, right;
  const Material* left_material;
  const Material* right_material;
  std::string describe() const;
};

/// A random solid state of `m`: density within +-2 % of rho0, |u| <= u_max, p of either sign
/// with magnitude up to a few GPa limited to keep c^2 > 0, and s by regime.
inline State random_state(std::mt19937_64& rng, const Material& m, Regime regime, double u_max) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto& eos = std::get<MieGruneisen>(m.eos);
  const double y = 2.0 * m.yield_strength() / 3.0;
  State w;
  w.rho = eos.rho0 * (0.98 + 0.04 * unit(rng));
  w.u = u_max * (2.0 * unit(rng) - 1.0);
  w.p = 1e9 * (2.0 * unit(rng) - 0.5);  // -0.5 .. 1.5 GPa
  switch (regime) {
    case Regime::elastic: w.s = 0.9 * y * (2.0 * unit(rng) - 1.0); break;
    case Regime::at_yield_compression: w.s = -y; break;
    case Regime::at_yield_tension: w.s = y; break;
  }
  return w;
}

inline std::string to_string(const State& w) {
  return "{rho=" + std::to_string(w.rho) + " u=" + std::to_string(w.u) + " p=" + std::to_string(w.p) +
         " s=" + std::to_string(w.s) + "}";
}

inline std::string Problem::describe() const {
  return left_material->name + to_string(left) + " | " + right_material->name + to_string(right);
}

/// Seeded random problems: materials copper / aluminium (all four pairings), both sides drawn
/// from all three regimes, velocity jumps up to +-2 u_max (compression and tension).
inline std::vector<Problem> random_problems(std::uint64_t seed, std::size_t n, double u_max = 200.0) {
  std::mt19937_64 rng(seed);
  const Material* mats[] = {&builtin_material("copper"), &builtin_material("aluminium")};
  const Regime regimes[] = {Regime::elastic, Regime::at_yield_compression, Regime::at_yield_tension};
  std::vector<Problem> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Material* ml = mats[(i / 1) % 2];
    const Material* mr = mats[(i / 2) % 2];
    const Regime rl = regimes[(i / 4) % 3];
    const Regime rr = regimes[(i / 12) % 3];
    out.push_back({random_state(rng, *ml, rl, u_max), random_state(rng, *mr, rr, u_max), ml, mr});
  }
  return out;
}

}  // namespace ep1d::test
