// ep1d/scheme/reconstruction.hpp — WENO3 variants and the characteristic projection.
//
// References: the paper, section 4.1.1 ((4.7)-(4.8): W = L Q, Q_face = R W_face, with L and R the
// left and right eigenvectors of the Jacobian J(Q) (3.3) of cell i), (3.4)-(3.5) (eigenvalues,
// c), ref. [13] (Liu, Shen, Chen & Zeng 2018, the indicators); NOTES.md section 4 (the three WENO3
// variants, their eps and powers), section 2 item 13 ((3.3) row 4 corrected; eigenvectors checked
// numerically, never trusted as printed: verification/scheme/eigensystem_test.cpp).
//
// Q = (rho, rho u, rho E, s) with E = e + u^2/2 (NOTES section 1). The eigenvectors are built in
// the primitive variables V = (rho, u, p, s), where the system is (NOTES item 13)
//   rho_t + u rho_x + rho u_x = 0,   u_t + u u_x + (p_x - s_x)/rho = 0,
//   p_t + u p_x + rho S^2 u_x = 0,   s_t + u s_x - (4/3) mu u_x = 0,
// S^2 = a^2 - B s / rho^2 (plastic_sound_speed2), c^2 = S^2 + 4 mu / (3 rho), and mapped to Q with
// M = dQ/dV:  R_Q = M R_V,  L_Q = L_V M^{-1}.  Eigenvalue order (3.4): (u, u, u - c, u + c).
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/state.hpp"

namespace ep1d::scheme {

// ---- WENO3 (NOTES section 4) ------------------------------------------------------------------

/// u_{i+1/2}^- from (u_{i-1}, u_i, u_{i+1}); the mirror (u_{i+1}, u_i, u_{i-1}) gives u_{i-1/2}^+.
/// Candidates p0 = (3u_i - u_{i-1})/2, p1 = (u_i + u_{i+1})/2, ideal weights d0 = 1/3, d1 = 2/3.
template <WenoWeights W>
[[nodiscard]] inline double weno3(double um, double u0, double up) noexcept {
  constexpr double d0 = 1.0 / 3.0, d1 = 2.0 / 3.0;
  const double p0 = 0.5 * (3.0 * u0 - um);
  const double p1 = 0.5 * (u0 + up);
  const double q0 = u0 - um, q1 = up - u0;
  double a0, a1;
  if constexpr (W == WenoWeights::js) {
    // Jiang-Shu: alpha_k = d_k / (eps + beta_k)^2, beta0 = q0^2, beta1 = q1^2, eps = 1e-6.
    constexpr double eps = 1e-6;
    const double b0 = eps + q0 * q0, b1 = eps + q1 * q1;
    a0 = d0 / (b0 * b0);
    a1 = d1 / (b1 * b1);
  } else if constexpr (W == WenoWeights::z) {
    // Don-Borges 2013 WENO-Z: tau = |beta0 - beta1|, alpha_k = d_k (1 + tau / (beta_k + eps)), eps = 1e-40.
    constexpr double eps = 1e-40;
    const double b0 = q0 * q0, b1 = q1 * q1;
    const double tau = std::abs(b0 - b1);
    a0 = d0 * (1.0 + tau / (b0 + eps));
    a1 = d1 * (1.0 + tau / (b1 + eps));
  } else {
    // Liu-Shen-Chen-Zeng 2018 indicators (the authors' group code): power 1.
    //   liu:          beta_k = t_k^2 + eps, eps = 1e-6 absolute (in the units of u squared).
    //   liu-relative: beta_k = t_k^2 + eps (q0^2 + q1^2) + tiny, eps = 1e-6, tiny = 1e-200: eps
    //                 relative to the stencil's own differences, so the weights depend on the
    //                 shape of the data only, not on its units or amplitude (tiny only keeps
    //                 uniform data, q0 = q1 = 0, at the ideal weights).
    // In monotone smooth data (q0 q1 > 0, 1/3 < q1/q0 < 3) t0 = 2 (q1 - q0) = -t1 exactly, so both
    // give the ideal weights there; they differ near extrema and at jumps.
    constexpr double eps = 1e-6;
    const double sum = std::abs(q0 + q1);
    const double t0 = sum - std::abs(3.0 * q0 - q1);
    const double t1 = sum - std::abs(3.0 * q1 - q0);
    const double floor = W == WenoWeights::liu_relative ? eps * (q0 * q0 + q1 * q1) + 1e-200 : eps;
    a0 = d0 / (t0 * t0 + floor);
    a1 = d1 / (t1 * t1 + floor);
  }
  return (a0 * p0 + a1 * p1) / (a0 + a1);
}

// ---- The eigensystem of J (3.3)-(3.8), corrected per NOTES item 13 ----------------------------

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

/// Conserved-per-volume variables Q = (rho, rho u, rho E, s) of a primitive state (own EOS).
template <LinearEos E>
[[nodiscard]] inline Vec4 conserved(const Medium<E>& m, const State& w) noexcept {
  const double e = internal_energy(m.eos, w.rho, w.p);
  return Vec4(w.rho, w.rho * w.u, w.rho * (e + 0.5 * w.u * w.u), w.s);
}

/// The primitive state of Q (own EOS): u = Q1/Q0, e = Q2/Q0 - u^2/2, p = A + B e.
template <LinearEos E>
[[nodiscard]] inline State primitive(const Medium<E>& m, const Vec4& q) noexcept {
  const double rho = q[0];
  const double u = q[1] / rho;
  const double e = q[2] / rho - 0.5 * u * u;
  return {rho, u, pressure(m.eos, rho, e), q[3]};
}

/// J(Q) of (3.3) with row 4 as in NOTES item 13: (4 mu u / (3 rho), -4 mu / (3 rho), 0, u).
/// Gamma = B / rho; "dp/drho" of (3.3) is the derivative at constant e, A' + B' e; h = E + (p - s)/rho.
template <LinearEos E>
[[nodiscard]] inline Mat4 jacobian(const Medium<E>& m, const State& w) noexcept {
  const LinearInE l = m.eos.linear(w.rho);
  const double e = (w.p - l.A) / l.B;
  const double u = w.u, rho = w.rho;
  const double gam = l.B / rho;
  const double dp_drho_e = l.dA_drho + l.dB_drho * e;
  const double p_rho = dp_drho_e + gam * (0.5 * u * u - e);  // dp/drho at constant (rho u, rho E)
  const double h = e + 0.5 * u * u + (w.p - w.s) / rho;
  const double k = 4.0 * m.mu / (3.0 * rho);
  Mat4 j;
  j << 0.0, 1.0, 0.0, 0.0,
      -u * u + p_rho, u * (2.0 - gam), gam, -1.0,
      u * (p_rho - h), h - gam * u * u, (1.0 + gam) * u, -u,
      k * u, -k, 0.0, u;
  return j;
}

struct EigenSystem {
  Mat4 right;   ///< columns r_1..r_4 (R of (4.8))
  Mat4 left;    ///< rows l_1..l_4, left * right = I (L of (4.7))
  Vec4 lambda;  ///< (u, u, u - c, u + c) (3.4)
};

/// Right and left eigenvectors of J at the state w of cell i (analytic; see the file comment).
template <LinearEos E>
[[nodiscard]] inline EigenSystem eigensystem(const Medium<E>& m, const State& w) noexcept {
  const LinearInE l = m.eos.linear(w.rho);
  const double rho = w.rho, u = w.u;
  const double e = (w.p - l.A) / l.B;
  const double dp_drho_e = l.dA_drho + l.dB_drho * e;
  const double gam = l.B / rho;
  const double S2 = dp_drho_e + (w.p - w.s) * l.B / (rho * rho);
  const double shear = 4.0 * m.mu / 3.0;
  const double c2 = S2 + shear / rho;
  const double c = std::sqrt(c2);

  // Step 1: R_V, columns for lambda = u (density jump), u (p and s jump together: sigma and u
  // continuous, (3.10)), u - c, u + c.
  Mat4 rv;
  rv << 1.0, 0.0, rho, rho,
      0.0, 0.0, -c, c,
      0.0, 1.0, rho * S2, rho * S2,
      0.0, 1.0, -shear, -shear;
  // Step 2: L_V = R_V^{-1} in closed form.
  const double ic2 = 1.0 / c2, half_ic = 0.5 / c, half_irc2 = 0.5 / (rho * c2);
  Mat4 lv;
  lv << 1.0, 0.0, -ic2, ic2,
      0.0, 0.0, 1.0 - S2 * ic2, S2 * ic2,
      0.0, -half_ic, half_irc2, -half_irc2,
      0.0, half_ic, half_irc2, -half_irc2;
  // Step 3: M = dQ/dV and M^{-1} = dV/dQ.
  const double e_rho = e + 0.5 * u * u - rho * dp_drho_e / l.B;  // d(rho E)/drho at constant (u, p)
  Mat4 mq;
  mq << 1.0, 0.0, 0.0, 0.0,
      u, rho, 0.0, 0.0,
      e_rho, rho * u, rho / l.B, 0.0,
      0.0, 0.0, 0.0, 1.0;
  const double p_rho = dp_drho_e + gam * (0.5 * u * u - e);
  Mat4 mv;
  mv << 1.0, 0.0, 0.0, 0.0,
      -u / rho, 1.0 / rho, 0.0, 0.0,
      p_rho, -gam * u, gam, 0.0,
      0.0, 0.0, 0.0, 1.0;
  return {mq * rv, lv * mv, Vec4(u, u, u - c, u + c)};
}

}  // namespace ep1d::scheme
