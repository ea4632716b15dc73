// ep1d/exact/exact.hpp — the exact Riemann solver of the model (any linear-in-e EOS, hypo-elastic
// closure along waves, perfect plasticity), multi-material; the harness's oracle.
//
// References: Liu, Cheng & Li (2019): (3.1) the Riemann problem, (3.18) u and sigma continuous at the
// contact, (3.26), (3.45)-(3.59); solver/MODEL.md sections 1, 2 (items 1, 10), 6, 7.
// The wave curves are private to solver/src/exact (wave_curve.hpp); their vocabulary is
// ep1d/exact/waves.hpp.
//
// Method. Each side's wave curve is parametrised by the density behind its wave(s); along it sigma is
// strictly decreasing in rho, u is monotone (left: increasing in sigma, right: decreasing). The
// contact conditions u_L(rho_L*) = u_R(rho_R*), sigma_L = sigma_R are solved as ONE scalar equation in
// sigma*:  G(sigma) = u_L(rho_L(sigma)) - u_R(rho_R(sigma)) = 0, G increasing. Sigma is the natural
// unknown: it is the quantity shared by both sides, it makes the free-surface half problem a single
// inversion and the piston a root of the same form.
// Cost (the harness calls this per face for the exact-shock speeds): the outer root is Newton in sigma
// from the acoustic guess with the analytic G' = du_L/dsigma - du_R/dsigma, safeguarded by the bracket
// it accumulates; each side's rho(sigma) is Newton on rho with the analytic slope of its piece (the
// closed-form Hugoniot's derivative, or d sigma/d rho = -c^2 on a fan), warm-started from the previous
// outer iterate; fans are Chebyshev panels built once per side (solver/src/exact/wave_curve.hpp, FanCurve), so a fan
// point costs one barycentric interpolation, not a quadrature. Tolerances: exact::Tolerances.
//
// Errors, not garbage: cavitation (the sides separate even at the tension end of both curves),
// c^2 <= 0, the EOS / Hugoniot compression limit, or non-convergence throw ep1d::PhysicsError
// naming the side and the reason.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "ep1d/core/eos.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/exact/waves.hpp"

namespace ep1d::exact {

/// The run-time model of one side, kept by the solution for sampling fans.
struct SideModel {
  Eos eos = IdealGas{};
  double mu = 0.0;
  double Y0 = 0.0;
  bool strength = false;
  bool present = false;  ///< false for the empty side of a half problem
  ThermoState ahead;     ///< the initial state of this side
};

/// An exact Riemann (or half-Riemann) solution.
class ExactSolution {
 public:
  double u_star = 0.0;        ///< contact (or boundary) velocity
  double sigma_star = 0.0;    ///< Cauchy stress at the contact (continuous)
  ThermoState left_star;      ///< state adjacent to the contact on the left
  ThermoState right_star;     ///< ... on the right
  double contact_residual = 0.0;  ///< |u_L(rho_L*) - u_R(rho_R*)| after the root (diagnostic)

  /// All waves in x order (leftmost first): the left side's waves outermost first, the contact
  /// (or boundary), then the right side's waves innermost first.
  [[nodiscard]] std::span<const Wave> waves() const noexcept { return {waves_.data(), n_}; }
  /// One side's waves, outermost first (empty for the empty side of a half problem).
  [[nodiscard]] std::span<const Wave> left_waves() const noexcept { return {waves_.data(), n_left_}; }
  /// The right side's waves in x order (innermost first; reverse for outermost first).
  [[nodiscard]] std::span<const Wave> right_waves() const noexcept {
    return {waves_.data() + n_left_ + 1, n_ - n_left_ - 1};
  }
  [[nodiscard]] const Wave& contact() const noexcept { return waves_[n_left_]; }
  [[nodiscard]] const SideModel& model(Side s) const noexcept { return s == Side::left ? left_ : right_; }

  /// The self-similar solution at xi = x/t. Inside a fan the state solves u -+ c = xi (a root on the
  /// fan's density, each evaluation one nested Gauss-Kronrod quadrature: sampling is not the hot path). On the empty side of a half problem the
  /// boundary state (the material's star state) is returned.
  [[nodiscard]] ThermoState sample(double xi) const;

  // Construction (used by the solver).
  void set_sides(const SideModel& l, const SideModel& r) { left_ = l; right_ = r; }
  void push_wave(const Wave& w, bool left_of_contact) {
    waves_[n_++] = w;
    if (left_of_contact) ++n_left_;
  }

 private:
  std::array<Wave, 5> waves_{};
  std::size_t n_ = 0, n_left_ = 0;
  SideModel left_, right_;
};

/// The full Riemann problem (left state | right state), multi-material.
[[nodiscard]] ExactSolution solve_exact(const State& left, const State& right, const Material& left_material,
                                        const Material& right_material);

/// Half problem with an imposed velocity: the material occupies `side` of a piston moving at
/// u_piston (e.g. side = right: a piston on the left pushes into material on its right).
[[nodiscard]] ExactSolution solve_piston(const State& state, const Material& material, Side side, double u_piston);

/// Half problem with an imposed normal stress (a free surface for sigma_imposed = 0): the material
/// occupies `side` of the boundary.
[[nodiscard]] ExactSolution solve_free_surface(const State& state, const Material& material, Side side,
                                               double sigma_imposed = 0.0);

}  // namespace ep1d::exact
