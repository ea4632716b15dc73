// wave_curve.hpp (private to solver/src/exact) — the exact wave curves of one side of an
// elastic-plastic Riemann problem, parametrised by the density behind the wave(s). The building
// block of the exact solver (ep1d/exact/exact.hpp) and of its white-box tests; the types it
// produces (Wave, WaveKind, Side, Tolerances) are public in ep1d/exact/waves.hpp.
//
// References: Liu, Cheng & Li (2019) ("the paper"): (3.26) hypo-elastic law along a wave, (3.45)-(3.59)
// Rankine-Hugoniot relations (written for any p = A(rho) + B(rho) e), (3.49) yield densities;
// solver/MODEL.md section 1 (conventions, shock and rarefaction relations), section 2
// item 10 (a state within round-off of the yield surface is yielded), section 7 (overdriven branch).
//
// Notation. The side's state ahead of its waves is K = (rho_K, u_K, p_K, s_K, e_K); `sign` is -1 for
// the left (1-) family and +1 for the right (3-) family; tau = 1/rho_K - 1/rho; sigma = -p + s;
// s_y = 2 Y0 / 3. Along the curve, rho > rho_K is compression (shocks), rho < rho_K tension (fans).
//
//   compression  rho_K < rho <= rho_c        elastic shock K -> rho,  s = s_K - (4/3) mu ln(rho/rho_K)
//                rho_c < rho, m_pl <= m_pre  elastic precursor K -> Y_c, then plastic shock Y_c -> rho
//                rho_c < rho, m_pl >  m_pre  overdriven plastic shock K -> rho (s = -s_y behind)
//                (K yielded in compression: rho_c = rho_K, plastic shock K -> rho)
//   tension      rho_t <= rho < rho_K        elastic fan K -> rho (elastic c, s by (3.26))
//                rho < rho_t                 elastic fan K -> Y_t, constant plateau Y_t, plastic fan
//                                            Y_t -> rho (plastic c, s = +s_y)
//                (K yielded in tension: rho_t = rho_K, plastic fan K -> rho)
// with the yield densities (3.49) rho_c = rho_K exp(3 (s_K + s_y)/(4 mu)), rho_t = rho_K exp(3 (s_K - s_y)/(4 mu)).
// A state yielded in tension unloads elastically into compression until s = -s_y (rho_c =
// rho_K exp(2 s_y 3/(4 mu))) and then yields in reverse; likewise a compression-yielded state in tension.
// A hydrodynamic medium has one branch each way (shock / isentropic fan).
//
// Shocks (MODEL.md section 1, paper (3.56)-(3.58)): e - e_K = -(sigma_K + sigma) tau / 2 with sigma = s - A - B e is
// linear in e, so  e = (e_K - tau (sigma_K + s - A)/2) / (1 - tau B / 2);  mass flux
// m^2 = (sigma_K - sigma)/tau, u = u_K + sign sqrt((sigma_K - sigma) tau), speed = u_K + sign m / rho_K.
// The two-wave structure is admissible while the plastic shock is not faster than the precursor:
// lambda_pl - lambda_pre = sign (m_pl - m_pre)/rho_Y (in the direction of propagation), i.e. m_pl <= m_pre.
// At m_pl = m_pre the three states lie on one Rayleigh line and the single shock K -> rho has the
// same (u, sigma, e): the curve is continuous across the overdriven threshold.
//
// Fans (MODEL.md section 1): with y = ln(rho/rho_K),  de/dy = (A - s)/rho + (B/rho) e,  du/dy = sign c.
// The e-equation is linear: with phi(y) = int_0^y B/rho dy' (closed form because every EOS here has
// B affine in rho, B = B0 + B1 rho: phi = B0 (1/rho_K - 1/rho) + B1 ln(rho/rho_K)),
//   e(y) = exp(phi(y)) [ e_K + int_0^y exp(-phi) (A - s)/rho dy' ],
// and u(y) = u_K + sign int_0^y c dy'. The wave curves (SideCurve) evaluate both on Chebyshev-Lobatto
// panels (FanCurve: 17 nodes, spectral integration, a-posteriori tail test, built lazily once per
// side); sampling inside a fan (ExactSolution::sample) uses the independent composite Gauss-Kronrod
// Fan below. The log variable keeps the integrands smooth even for the near-vacuum fans of the
// Euler tests. c^2 = a^2 - B s/rho^2 (+ 4 mu/(3 rho) on the elastic branch), (3.5) / MODEL.md section 1.
// Along a fan d sigma/d rho = -c^2 and du/d rho = sign c/rho (the slopes of the Newton iterations).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include "ep1d/core/error.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/registry.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/core/strength.hpp"
#include "ep1d/exact/waves.hpp"

namespace ep1d::exact {

using GaussKronrod = boost::math::quadrature::gauss_kronrod<double, 15>;

/// Composite Gauss-Kronrod (15 points) on n = 1, 2, 4, ... equal panels until Boost's error estimate
/// (|K15 - G7|, pessimistic: K15 itself is far more accurate on these analytic integrands) is below
/// quad_tol times the L1 norm of the integrand. The L1 criterion (not Boost's |integral|-relative one)
/// matters: an energy integrand that changes sign has an integral near 0, and a relative criterion
/// would then bisect to max depth on round-off. Allocation-free.
template <class F>
[[nodiscard]] double integrate(F&& f, double a, double b) {
  double sum = 0.0, prev_err = std::numeric_limits<double>::infinity();
  for (unsigned n = 1;; n *= 2) {
    double err = 0.0, l1 = 0.0;
    sum = 0.0;
    const double h = (b - a) / n;
    for (unsigned i = 0; i < n; ++i) {
      double e = 0.0, L = 0.0;
      const double lo = a + i * h, hi = i + 1 == n ? b : a + (i + 1) * h;
      sum += GaussKronrod::integrate(f, lo, hi, 0, 0.0, &e, &L);
      err += e;
      l1 += L;
    }
    if (!(err > Tolerances::quad_tol * l1) || n >= Tolerances::quad_max_panels) return sum;
    // Halving the panels shrinks the estimate of an analytic integrand by ~2^-20; if it does not even
    // halve, the estimate is round-off noise (e.g. a tiny fan, where eta - 1 cancels): stop.
    if (err > 0.5 * prev_err) return sum;
    prev_err = err;
  }
}

/// toms748 on [a, b] with f(a), f(b) of opposite signs; throws PhysicsError (with `what`) on
/// non-convergence. Returns the midpoint of the final bracket.
template <class F, class Tol>
[[nodiscard]] double bracketed_root(F&& f, double a, double b, double fa, double fb, Tol tol, const char* what) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  std::uintmax_t it = Tolerances::max_iter;
  const auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, it);
  if (it >= Tolerances::max_iter)
    throw PhysicsError(std::string("exact solver: no convergence (") + what + ") after " + std::to_string(it) + " iterations");
  return 0.5 * (r.first + r.second);
}

/// Result of a Rankine-Hugoniot jump from `a` to density rho (with deviator s behind).
struct Jump {
  ThermoState b;
  double mass_flux;  ///< m = sqrt((sigma_a - sigma_b)/tau) >= 0
  double speed;      ///< u_a + sign m / rho_a
};

/// d sigma / d rho along the Hugoniot from `a` at the state b of density b.rho with deviator b.s,
/// s_b' = ds_b (the derivative of (3.56)-(3.58), see hugoniot_slope). Independent of the mass flux.
template <LinearEos E>
[[nodiscard]] inline double hugoniot_dsigma(const Medium<E>& m, const ThermoState& a, const ThermoState& b,
                                            double ds_b) noexcept {
  const double rho = b.rho;
  const double tau = 1.0 / a.rho - 1.0 / rho, dtau = 1.0 / (rho * rho);
  const LinearInE l = m.eos.linear(rho);
  const double D = 1.0 - 0.5 * tau * l.B;
  const double dN = -0.5 * dtau * (a.sigma() + b.s - l.A) - 0.5 * tau * (ds_b - l.dA_drho);
  const double dD = -0.5 * (dtau * l.B + tau * l.dB_drho);
  const double de = (dN - b.e * dD) / D;
  return ds_b - (l.dA_drho + l.dB_drho * b.e + l.B * de);
}

/// Step 1 (paper (3.56)-(3.59) for any p = A + B e; MODEL.md section 1): the closed-form Hugoniot from `a` to
/// density rho with deviator s_b behind (ds_b = d s_b / d rho: -(4/3) mu / rho elastic, 0 plastic).
/// A jump weaker than Tolerances::weak_jump (|tau| rho_a) takes its mass flux from the acoustic
/// limit m^2 = -d sigma / d tau = rho^2 (-d sigma / d rho) at b: the secant m^2 = (sigma_a - sigma_b) /
/// tau is a quotient of round-off there (one ulp of rho gave m = 0 and a shock moving at the
/// material speed; fuzz finding 9). Both forms err by about 1e-8 relative at the switch.
template <LinearEos E>
[[nodiscard]] inline Jump hugoniot(const Medium<E>& m, const ThermoState& a, double rho, double s_b, double ds_b,
                                   double sign) noexcept {
  const double tau = 1.0 / a.rho - 1.0 / rho;
  const LinearInE l = m.eos.linear(rho);
  const double e = (a.e - 0.5 * tau * (a.sigma() + s_b - l.A)) / (1.0 - 0.5 * tau * l.B);
  const double p = l.A + l.B * e;
  const ThermoState b{rho, a.u, p, s_b, e};
  const double dsig = a.sigma() - (s_b - p);
  const double du = std::sqrt(std::fmax(0.0, dsig * tau));
  const double mf = std::abs(tau) * a.rho > Tolerances::weak_jump
                        ? std::sqrt(std::fmax(0.0, dsig / tau))
                        : rho * std::sqrt(std::fmax(0.0, -hugoniot_dsigma(m, a, b, ds_b)));
  return {{rho, a.u + sign * du, p, s_b, e}, mf, a.u + sign * mf / a.rho};
}

/// Squared longitudinal sound speed at (rho, e, s): plastic (no shear term) or elastic (3.5).
template <LinearEos E>
[[nodiscard]] inline double sound_speed2(const Medium<E>& m, double rho, double e, double s, bool plastic) noexcept {
  const LinearInE l = m.eos.linear(rho);
  const double p = l.A + l.B * e;
  const double c2 = l.dA_drho + l.dB_drho * e + (p - s) * l.B / (rho * rho);
  return plastic ? c2 : c2 + (4.0 / 3.0) * m.mu / rho;
}

/// An isentropic fan from state a (elastic: s by (3.26) and elastic c; plastic: s = s_a, plastic c).
template <LinearEos E>
struct Fan {
  Medium<E> m;
  ThermoState a;
  double sign;
  bool plastic;
  double b0 = 0.0, b1 = 0.0;  ///< B(rho) = b0 + b1 rho

  Fan(const Medium<E>& med, const ThermoState& ahead, double sgn, bool pl) : m(med), a(ahead), sign(sgn), plastic(pl) {
    const LinearInE l = m.eos.linear(a.rho);
    b1 = l.dB_drho;
    b0 = l.B - b1 * a.rho;
  }
  [[nodiscard]] double phi(double y, double rho) const noexcept { return b0 * (1.0 / a.rho - 1.0 / rho) + b1 * y; }
  [[nodiscard]] double deviator(double y) const noexcept {
    return plastic ? a.s : a.s - (4.0 / 3.0) * m.mu * y;
  }
  /// Step 2 (MODEL.md section 1, integrating factor): e at y = ln(rho/rho_a).
  [[nodiscard]] double energy(double y) const {
    if (y == 0.0) return a.e;
    const auto g = [&](double t) {
      const double q = a.rho * std::exp(t);
      const LinearInE l = m.eos.linear(q);
      return std::exp(-phi(t, q)) * (l.A - deviator(t)) / q;
    };
    const double I = integrate(g, 0.0, y);
    return std::exp(phi(y, a.rho * std::exp(y))) * (a.e + I);
  }
  [[nodiscard]] double c2_at(double y, double e) const noexcept {
    return sound_speed2(m, a.rho * std::exp(y), e, deviator(y), plastic);
  }
  /// Step 3 (MODEL.md section 1): u at y by quadrature of c (nested in the energy quadrature).
  [[nodiscard]] double velocity(double y) const {
    if (y == 0.0) return a.u;
    const auto c = [&](double t) { return std::sqrt(c2_at(t, energy(t))); };  // NaN if c^2 < 0: caught by callers
    return a.u + sign * integrate(c, 0.0, y);
  }
  /// The full state at density rho (u by the nested quadrature only if `with_u`).
  [[nodiscard]] ThermoState state(double rho, bool with_u = true) const {
    const double y = std::log(rho / a.rho);
    const double e = energy(y);
    const double s = deviator(y);
    return {rho, with_u ? velocity(y) : kNaNd, pressure(m.eos, rho, e), s, e};
  }
  [[nodiscard]] double char_speed(const ThermoState& w) const noexcept {
    return w.u + sign * std::sqrt(sound_speed2(m, w.rho, w.e, w.s, plastic));
  }
  static constexpr double kNaNd = std::numeric_limits<double>::quiet_NaN();
};

/// Step 1' (derivatives of the closed-form Hugoniot, for Newton): d sigma / d rho and d u / d rho of
/// hugoniot(m, a, rho, s_b(rho), ds_b, sign), s_b' = ds_b. With tau' = 1/rho^2, e = N/D (the Hugoniot),
///   N' = -tau' (sigma_a + s_b - A)/2 - tau (s_b' - A')/2,  D' = -(tau' B + tau B')/2,  e' = (N' - e D')/D,
///   sigma' = s_b' - (A' + B' e + B e'),  Delta = sigma_a - sigma,  m^2 = Delta/tau,
///   u' = sign (Delta'/(2 m) + m tau'/2)   (the acoustic limit sign c_a/rho_a as rho -> rho_a).
struct JumpSlope {
  double dsigma;  ///< d sigma / d rho (< 0)
  double du;      ///< d u / d rho
};
template <LinearEos E>
[[nodiscard]] inline JumpSlope hugoniot_slope(const Medium<E>& m, const ThermoState& a, const Jump& j, double ds_b,
                                              double sign) noexcept {
  const double rho = j.b.rho;
  const double dtau = 1.0 / (rho * rho);
  const double dsigma = hugoniot_dsigma(m, a, j.b, ds_b);
  const double mf = j.mass_flux;
  const double du = mf > 0.0 ? sign * (-dsigma / (2.0 * mf) + 0.5 * mf * dtau) : sign * std::sqrt(std::fmax(-dsigma, 0.0)) / rho;
  return {dsigma, du};
}

/// The fixed-order rule of the fan curves: Chebyshev-Lobatto points x_j = cos(j pi / n), j = 0..n, on
/// [-1, 1]; the spectral integration matrix Q (int_{x_j}^{1} p = sum_k Q_jk p(x_k), exact for degree
/// <= n), the barycentric weights, and the rows of the discrete cosine transform that give the three
/// highest Chebyshev coefficients (the a-posteriori tail test). Built once (thread-safe static), in
/// long double.
struct ChebRule {
  static constexpr int n = 16;
  std::array<double, n + 1> x{}, w{};
  std::array<std::array<double, n + 1>, n + 1> Q{};
  std::array<std::array<double, n + 1>, 3> tail{};  ///< rows m = n - 2, n - 1, n of the DCT-I
  ChebRule() {
    using L = long double;
    const L pi = 3.141592653589793238462643383279502884L;
    const auto T = [&](int k, int j) { return std::cos(static_cast<L>(k) * static_cast<L>(j) * pi / n); };
    for (int j = 0; j <= n; ++j) {
      x[j] = static_cast<double>(T(1, j));
      w[j] = (j % 2 ? -1.0 : 1.0) * (j == 0 || j == n ? 0.5 : 1.0);
    }
    x[n / 2] = 0.0;
    // antiderivative F_m with F_m' = T_m:  F_0 = T_1, F_1 = T_2 / 4, F_m = T_{m+1}/(2(m+1)) - T_{m-1}/(2(m-1))
    const auto F = [&](int m, int j) -> L {
      if (m == 0) return T(1, j);
      if (m == 1) return T(2, j) / 4;
      return T(m + 1, j) / (2 * (m + 1)) - T(m - 1, j) / (2 * (m - 1));
    };
    const auto F1 = [&](int m) -> L {  // F_m(1)
      if (m == 0) return 1;
      if (m == 1) return L(1) / 4;
      return L(1) / (2 * (m + 1)) - L(1) / (2 * (m - 1));
    };
    for (int k = 0; k <= n; ++k) {
      // Chebyshev coefficients of the Lagrange basis polynomial l_k: c_m = (2/n) w''_k T_m(x_k) (halved at m = 0, n)
      std::array<L, n + 1> c{};
      for (int m = 0; m <= n; ++m)
        c[m] = L(2) / n * (k == 0 || k == n ? L(0.5) : L(1)) * T(m, k) * (m == 0 || m == n ? L(0.5) : L(1));
      for (int j = 0; j <= n; ++j) {
        L q = 0;
        for (int m = 0; m <= n; ++m) q += c[m] * (F1(m) - F(m, j));
        Q[j][k] = j == 0 ? 0.0 : static_cast<double>(q);
      }
      for (int r = 0; r < 3; ++r) tail[r][k] = static_cast<double>(c[n - 2 + r]);
    }
  }
  static const ChebRule& get() {
    static const ChebRule rule;
    return rule;
  }
};

/// One isentropic fan curve from state a (elastic: s by (3.26) and elastic c; plastic: s = s_a, plastic
/// c), as a function of y = ln(rho/rho_a) in [y_limit, 0]: (e, u) on composite Chebyshev-Lobatto panels
/// (ChebRule), built lazily outwards from y = 0 as queries need them, then evaluated by barycentric
/// interpolation. On each panel [y_e, y_s] (y_e < y_s <= 0), with the running integrals at y_s,
///   J(y) = J(y_s) + int_{y_s}^{y} g,  g = exp(-phi) (A - s)/rho,  e = exp(phi) (e_a + J)   (MODEL.md section 1),
///   u(y) = u(y_s) + sign int_{y_s}^{y} c(y', e(y')) dy',
// both integrals by the spectral integration matrix from the 17 nodal values (no nested quadrature:
// the e-integrand depends on y only, and c on (y, e) at the same nodes). A panel is accepted when the
// three highest Chebyshev coefficients of g and of c are below Tolerances::cheb_tail of the integrand's
/// scale (for g the scale includes the round-off of A near rho0, where f(eta) ~ eta - 1 cancels: an
/// absolute floor eps (|A'| rho + |A| + |s|)/rho); otherwise it is halved. If halving does not even
/// quarter the tail, the tail is round-off and the panel is accepted. c^2 <= 0 at a node shrinks the
/// panel towards the sound-speed limit; the curve ends (queries beyond it are invalid) when the panel
/// cannot shrink further or the panel limit is reached.
template <LinearEos E>
class FanCurve {
 public:
  static constexpr int n = ChebRule::n;
  FanCurve() = default;
  FanCurve(const Medium<E>& med, const ThermoState& ahead, double sgn, bool pl, double y_limit) {
    reset(med, ahead, sgn, pl, y_limit);
  }
  /// The curve from `ahead`, as the constructor builds it, in place: no panel is built yet, and the
  /// panel storage (kMaxPanels panels, ~10 KB) is reused rather than copied from a new curve.
  void reset(const Medium<E>& med, const ThermoState& ahead, double sgn, bool pl, double y_limit) {
    m_ = med;
    a_ = ahead;
    sign_ = sgn;
    plastic_ = pl;
    y_limit_ = y_limit;
    const LinearInE l = m_.eos.linear(a_.rho);
    b1_ = l.dB_drho;
    b0_ = l.B - b1_ * a_.rho;
    np_ = 0;
    y_cov_ = 0.0;
    next_len_ = 0.0;
    dead_ = false;
  }
  [[nodiscard]] const ThermoState& ahead() const noexcept { return a_; }
  [[nodiscard]] bool plastic() const noexcept { return plastic_; }
  [[nodiscard]] double deviator(double y) const noexcept { return plastic_ ? a_.s : a_.s - (4.0 / 3.0) * m_.mu * y; }

  /// (e, u) at y; false if y lies beyond the end of the curve (y_limit, or c^2 <= 0 first).
  bool eval(double y, double& e, double& u) const {
    if (y == 0.0) {
      e = a_.e;
      u = a_.u;
      return true;
    }
    if (!(y >= y_limit_) || !(y < 0.0)) return false;
    while (y < y_cov_) {
      if (!extend(y)) return false;
    }
    int ip = 0;
    while (ip + 1 < np_ && y < panels_[ip].ye) ++ip;
    const Panel& p = panels_[ip];
    const ChebRule& r = ChebRule::get();
    const double xq = (2.0 * y - (p.ys + p.ye)) / (p.ys - p.ye);
    double num_e = 0.0, num_u = 0.0, den = 0.0;
    for (int j = 0; j <= n; ++j) {
      const double d = xq - r.x[j];
      if (d == 0.0) {
        e = p.e[j];
        u = p.u[j];
        return true;
      }
      const double t = r.w[j] / d;
      num_e += t * p.e[j];
      num_u += t * p.u[j];
      den += t;
    }
    e = num_e / den;
    u = num_u / den;
    return true;
  }

 private:
  struct Panel {
    double ys, ye;  ///< start (towards y = 0) and end
    double J_end;   ///< running energy integral at ye
    std::array<double, n + 1> e, u;
  };
  static constexpr int kMaxPanels = static_cast<int>(Tolerances::fan_max_panels);

  /// Adds panels until y is covered; false if the curve ends first.
  bool extend(double y) const {
    if (dead_ || np_ == kMaxPanels) return false;
    const double ys = y_cov_;
    const double room = ys - y_limit_;
    double len = std::fmin(std::fmax(1.25 * (ys - y), next_len_), Tolerances::fan_max_panel);
    if (len >= room || room - len < 1e-3 * room) len = room;  // end exactly at the limit (the yield density)
    const double J0 = np_ ? panels_[np_ - 1].J_end : 0.0;
    const double u0 = np_ ? panels_[np_ - 1].u[n] : a_.u;
    // Halve the panel until its tail passes; if halving does not even quarter the tail, the tail is
    // the integrands' round-off (independent of the length): keep the longer panel.
    Panel& slot = panels_[np_];
    Panel shorter;
    BuildResult b = build(ys, len == room ? y_limit_ : ys - len, J0, u0, slot);
    for (int attempt = 0; attempt < 60; ++attempt) {
      if (b.c2_ok && b.tail_ratio <= 1.0) {
        ++np_;
        y_cov_ = slot.ye;
        next_len_ = 2.0 * (ys - slot.ye);
        return true;
      }
      len *= 0.5;
      if (len <= 1e-13 * (1.0 + std::abs(ys))) break;
      const BuildResult bs = build(ys, ys - len, J0, u0, shorter);
      if (b.c2_ok && bs.c2_ok && bs.tail_ratio > 0.25 * b.tail_ratio) {
        ++np_;  // round-off: the longer panel is as good
        y_cov_ = slot.ye;
        next_len_ = 2.0 * (ys - slot.ye);
        return true;
      }
      slot = shorter;
      b = bs;
    }
    dead_ = true;  // the sound-speed limit (or an unresolvable integrand) is at ys
    return false;
  }

  struct BuildResult {
    bool c2_ok;
    double tail_ratio;  ///< max over (g, c) of tail / (cheb_tail * scale)
  };
  BuildResult build(double ys, double ye, double J0, double u0, Panel& p) const {
    const ChebRule& r = ChebRule::get();
    const double h2 = 0.5 * (ys - ye);
    std::array<double, n + 1> yj, rho, g, c, phi;
    std::array<LinearInE, n + 1> lin;
    double g_scale = 0.0;
    for (int j = 0; j <= n; ++j) {
      yj[j] = j == 0 ? ys : (j == n ? ye : ye + h2 * (r.x[j] + 1.0));
      rho[j] = a_.rho * std::exp(yj[j]);
      const LinearInE l = lin[j] = m_.eos.linear(rho[j]);
      const double s = deviator(yj[j]);
      phi[j] = b0_ * (1.0 / a_.rho - 1.0 / rho[j]) + b1_ * yj[j];
      const double ef = std::exp(-phi[j]);
      g[j] = ef * (l.A - s) / rho[j];
      // |A - s| <= |A| + |s|; |A'| rho is the round-off of A (rho carries one rounding)
      g_scale = std::fmax(g_scale, ef * (std::abs(l.dA_drho) * rho[j] + std::abs(l.A) + std::abs(s)) / rho[j]);
    }
    double c_scale = 0.0;
    bool ok = true;
    for (int j = 0; j <= n; ++j) {
      double I = 0.0;
      for (int k = 0; k <= n; ++k) I += r.Q[j][k] * g[k];
      const double J = J0 - h2 * I;
      p.e[j] = std::exp(phi[j]) * (a_.e + J);
      if (j == n) p.J_end = J;
      const double c2 = sound_speed2(m_, rho[j], p.e[j], deviator(yj[j]), plastic_);
      if (!(c2 > 0.0) || !std::isfinite(c2)) {
        ok = false;
        c[j] = 0.0;
      } else {
        c[j] = std::sqrt(c2);
      }
      // round-off scale of c: the terms of c^2 (p = A + B e cancels in strong tension) over 2c
      const LinearInE& l = lin[j];
      const double c2_terms = std::abs(l.dA_drho) + std::abs(l.dB_drho * p.e[j]) +
                              (std::abs(l.A) + std::abs(l.B * p.e[j]) + std::abs(deviator(yj[j]))) * std::abs(l.B) / (rho[j] * rho[j]) +
                              (plastic_ ? 0.0 : (4.0 / 3.0) * m_.mu / rho[j]);
      if (ok) c_scale = std::fmax(c_scale, std::fmax(c[j], 0.5 * c2_terms / c[j]));
    }
    if (!ok) return {false, std::numeric_limits<double>::infinity()};
    for (int j = 0; j <= n; ++j) {
      double I = 0.0;
      for (int k = 0; k <= n; ++k) I += r.Q[j][k] * c[k];
      p.u[j] = u0 - sign_ * h2 * I;
    }
    p.ys = ys;
    p.ye = ye;
    double tg = 0.0, tc = 0.0;
    for (int m = 0; m < 3; ++m) {
      double ag = 0.0, ac = 0.0;
      for (int k = 0; k <= n; ++k) {
        ag += r.tail[m][k] * g[k];
        ac += r.tail[m][k] * c[k];
      }
      tg += std::abs(ag);
      tc += std::abs(ac);
    }
    const double tol = Tolerances::cheb_tail;
    return {true, std::fmax(g_scale > 0.0 ? tg / (tol * g_scale) : 0.0, tc / (tol * c_scale))};
  }

  Medium<E> m_{};
  ThermoState a_{};
  double sign_ = 1.0;
  bool plastic_ = false;
  double y_limit_ = 0.0;
  double b0_ = 0.0, b1_ = 0.0;
  mutable std::array<Panel, kMaxPanels> panels_;
  mutable int np_ = 0;
  mutable double y_cov_ = 0.0;
  mutable double next_len_ = 0.0;
  mutable bool dead_ = false;
};

/// The state behind a side's wave(s) at one density, with the waves (outermost first).
struct CurvePoint {
  ThermoState w;
  int n = 0;
  std::array<Wave, 2> waves{};
};

/// A point of a side's wave curve found from sigma: the density behind the wave(s), u there and
/// du/dsigma along the curve (for the outer Newton iteration).
struct SigmaPoint {
  double rho;
  double u;
  double du_dsigma;
  double drho_dsigma;
};

/// The wave curve of one side (see the file comment).
template <LinearEos E>
class SideCurve {
 public:
  SideCurve(const Medium<E>& m, const ThermoState& k, Side side) : m_(m), k_(k), side_(side), sign_(family_sign(side)) {
    // Step 0 (3.49; MODEL.md 2.10): yield densities; a state on the yield surface is yielded.
    if (m_.plastic()) {
      const double sy = m_.s_yield();
      const bool yc = at_yield(m_, k_.s) && k_.s <= 0.0;  // yielded in compression (both when s_y = 0)
      const bool yt = at_yield(m_, k_.s) && k_.s >= 0.0;
      rho_c_ = yc ? k_.rho : elastic_density_at(-sy, k_.s, k_.rho, m_.mu);
      rho_t_ = yt ? k_.rho : elastic_density_at(sy, k_.s, k_.rho, m_.mu);
      if (rho_c_ > k_.rho && rho_c_ < m_.eos.rho_max()) {
        const Jump pre = hugoniot(m_, k_, rho_c_, -sy, -(4.0 / 3.0) * m_.mu / rho_c_, sign_);  // elastic: s reaches -s_y at rho_c
        yc_ = pre.b;
        m_pre_ = pre.mass_flux;
        lambda_pre_ = pre.speed;
      } else {
        yc_ = k_;
        yc_.s = -sy;
      }
    } else {
      // no yield surface (a fluid, or a hypo-elastic solid): one elastic wave each way, never yielding
      rho_c_ = std::numeric_limits<double>::infinity();
      rho_t_ = 0.0;
    }
    // Compression limit: the Hugoniot denominator 1 - tau B / 2 > 0 and the EOS singularity.
    rho_max_ = m_.eos.rho_max();
    const LinearInE l = m_.eos.linear(k_.rho);
    const double b1 = l.dB_drho, b0 = l.B - b1 * k_.rho;
    // 1 - (1/rho_K - 1/rho)(b0 + b1 rho)/2 = 0  <=>  (b1/rho_K) rho^2 + (b0/rho_K - b1 - 2) rho - b0 = 0 ... solve
    // numerically robustly: the denominator is decreasing in rho, find where it hits 0 by the quadratic.
    const double qa = b1 / k_.rho, qb = b0 / k_.rho - b1 - 2.0, qc = -b0;
    double rho_h = std::numeric_limits<double>::infinity();
    if (qa == 0.0) {
      if (qb > 0.0) rho_h = -qc / qb;
    } else {
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc >= 0.0) {
        const double r1 = (-qb + std::sqrt(disc)) / (2.0 * qa);
        if (r1 > k_.rho) rho_h = r1;
      }
    }
    rho_max_ = std::fmin(rho_max_, rho_h);
    // A compression yield density at or beyond the compression limit is never reached (e.g. Y0 -> inf);
    // nor is a tension yield density below the vacuum ratio at which the curve ends (Y0 = 3e12 in
    // copper puts it at exp(-33) rho, where at_sigma's bracket would be empty and every tension
    // problem would report cavitation; ExactConsistency.HypoElasticSolidsGiveTheElasticSolution).
    if (rho_c_ >= rho_max_) rho_c_ = std::numeric_limits<double>::infinity();
    if (rho_t_ < k_.rho && !(rho_t_ > Tolerances::min_density_ratio * k_.rho)) rho_t_ = 0.0;
    // The first fan piece from K: elastic down to the tension yield density (hydrodynamic: to vacuum),
    // or plastic at once when K is yielded in tension (s = +s_y). Its panels are built on first use.
    const double y_min = std::log(Tolerances::min_density_ratio);
    if (!m_.plastic()) {
      fan_k_.reset(m_, k_, sign_, false, y_min);
    } else if (rho_t_ < k_.rho) {
      fan_k_.reset(m_, k_, sign_, false, std::fmax(std::log(rho_t_ / k_.rho), y_min));
    } else {
      ThermoState kk = k_;
      kk.s = m_.s_yield();
      fan_k_.reset(m_, kk, sign_, true, y_min);
    }
  }

  [[nodiscard]] const ThermoState& ahead() const noexcept { return k_; }
  [[nodiscard]] const Medium<E>& medium() const noexcept { return m_; }
  [[nodiscard]] Side side() const noexcept { return side_; }
  [[nodiscard]] double sign() const noexcept { return sign_; }
  [[nodiscard]] double rho_compression_yield() const noexcept { return rho_c_; }
  [[nodiscard]] double rho_tension_yield() const noexcept { return rho_t_; }
  [[nodiscard]] double rho_max() const noexcept { return rho_max_; }

  /// sigma behind the wave(s) at density rho.
  [[nodiscard]] double sigma_at(double rho) const { return local(rho).sigma; }

  /// The state and waves at density rho. (`with_u` is kept for callers; u now always comes with the
  /// fan's panels at no extra cost. Beyond the tension end of the curve the state is NaN.)
  [[nodiscard]] CurvePoint at(double rho, bool with_u = true) const {
    (void)with_u;
    CurvePoint out;
    if (rho == k_.rho) {
      out.w = k_;
      return out;
    }
    const double sy = m_.s_yield();
    if (rho > k_.rho) {
      // Step 1 (compression): shocks, closed form.
      if (rho <= rho_c_) {
        const Jump j = hugoniot(m_, k_, rho, elastic_deviator(k_.s, k_.rho, rho, m_.mu), -(4.0 / 3.0) * m_.mu / rho, sign_);
        out.w = j.b;
        out.n = 1;
        out.waves[0] = jump_wave(m_.strength ? WaveKind::elastic_shock : WaveKind::shock, j.speed, k_, j.b);
        return out;
      }
      if (rho_c_ > k_.rho) {
        const Jump pl = hugoniot(m_, yc_, rho, -sy, 0.0, sign_);
        if (pl.mass_flux <= m_pre_) {
          out.w = pl.b;
          out.n = 2;
          out.waves[0] = jump_wave(WaveKind::elastic_shock, lambda_pre_, k_, yc_);
          out.waves[1] = jump_wave(WaveKind::plastic_shock, pl.speed, yc_, pl.b);
          return out;
        }
        const Jump od = hugoniot(m_, k_, rho, -sy, 0.0, sign_);
        out.w = od.b;
        out.n = 1;
        out.waves[0] = jump_wave(WaveKind::overdriven_shock, od.speed, k_, od.b);
        return out;
      }
      const Jump pl = hugoniot(m_, k_, rho, -sy, 0.0, sign_);
      out.w = pl.b;
      out.n = 1;
      out.waves[0] = jump_wave(WaveKind::plastic_shock, pl.speed, k_, pl.b);
      return out;
    }
    // Step 2 (tension): fans, from their Chebyshev panels.
    if (rho >= rho_t_) {
      out.w = fan_state(fan_k_, rho);
      out.n = 1;
      const WaveKind kind = !m_.strength ? WaveKind::rarefaction
                                         : (fan_k_.plastic() ? WaveKind::plastic_rarefaction : WaveKind::elastic_rarefaction);
      out.waves[0] = fan_wave(fan_k_, kind, k_, out.w);
      return out;
    }
    if (rho_t_ < k_.rho) {
      const ThermoState& yt = tension_yield_state();
      out.w = fan_state(plastic_fan(), rho);
      out.n = 2;
      out.waves[0] = fan_wave(fan_k_, WaveKind::elastic_rarefaction, k_, yt);
      out.waves[1] = fan_wave(plastic_fan(), WaveKind::plastic_rarefaction, yt, out.w);
      return out;
    }
    out.w = fan_state(fan_k_, rho);
    out.n = 1;
    out.waves[0] = fan_wave(fan_k_, WaveKind::plastic_rarefaction, k_, out.w);
    return out;
  }

  /// The density behind the wave(s) at which sigma = target (sigma(rho) is strictly decreasing).
  /// Returns nullopt when the target lies beyond the tension end of the curve (the fan reaches
  /// c^2 <= 0 or vacuum first); throws PhysicsError when it lies beyond the compression limit.
  [[nodiscard]] std::optional<double> invert_sigma(double target) const {
    const auto p = at_sigma(target);
    if (!p) return std::nullopt;
    return p->rho;
  }

  /// As invert_sigma, with u and du/dsigma there. Newton on rho with the analytic slope (Hugoniot:
  /// hugoniot_slope; fans: d sigma/d rho = -c^2, du/drho = sign c/rho), started from `rho_guess` when it
  /// lies on the right branch piece (else from the acoustic step off the piece's start), safeguarded
  /// by bisection of the piece's bracket; stops when the Newton step is below Tolerances::rho_step of rho
  /// (then u takes the step to first order).
  ///
  /// Which tension piece holds the target is decided by sigma at the tension yield state Y_t, whose
  /// elastic fan runs out to rho_t (a dozen Chebyshev panels): a small tension target, the usual case,
  /// is solved on the elastic piece without building them. The elastic bracket [rho_t, rho_K] is then
  /// taken on trust until an iterate would leave it through rho_t or meets a non-finite state; only
  /// then is Y_t built, and a target beyond it restarts on the plastic piece. An iterate with
  /// sigma > target on the elastic piece confirms the bracket on its own (sigma is decreasing). The
  /// iterates are those of the bracket chosen from Y_t up front; their values can differ from them
  /// in the last ulp, since a fan's panel lengths follow the order of the densities asked of it.
  [[nodiscard]] std::optional<SigmaPoint> at_sigma(double target, double rho_guess = 0.0) const {
    const double sk = k_.sigma();
    if (target == sk) {
      const Local lk = local(k_.rho);
      return SigmaPoint{k_.rho, k_.u, lk.du / lk.dsigma, 1.0 / lk.dsigma};
    }
    double lo, hi;
    const bool tension = target > sk;
    if (!tension) {
      // compression: elastic piece [rho_K, rho_c], then plastic / overdriven piece [rho_c, rho_max)
      lo = k_.rho;
      hi = rho_max_;
      if (rho_c_ > k_.rho && std::isfinite(rho_c_)) {
        if (yc_.sigma() <= target) hi = rho_c_;
        else lo = rho_c_;
      }
      return solve_sigma(target, rho_guess, lo, hi, false, false);
    }
    // tension: elastic fan piece [rho_t, rho_K], then plastic fan piece down to the vacuum ratio
    const double vacuum = Tolerances::min_density_ratio * k_.rho;
    if (!(m_.plastic() && rho_t_ > 0.0 && rho_t_ < k_.rho)) return solve_sigma(target, rho_guess, vacuum, k_.rho, true, false);
    const bool yt_known = yt_.has_value() || (rho_guess > vacuum && rho_guess < rho_t_);
    if (yt_known && !(tension_yield_state().sigma() >= target)) return solve_sigma(target, rho_guess, vacuum, rho_t_, true, false);
    return solve_sigma(target, rho_guess, rho_t_, k_.rho, true, !yt_known);
  }

  /// The tension end of the curve: the smallest density with c^2 > 0 (or the vacuum ratio), and sigma there.
  [[nodiscard]] std::pair<double, double> tension_limit() const {
    const auto c2_of = [&](double rho) {
      const ThermoState w = at(rho, false).w;
      const bool pl = m_.plastic() && (rho < rho_t_ || rho_t_ >= k_.rho);
      return sound_speed2(m_, w.rho, w.e, w.s, pl);
    };
    double good = k_.rho;
    for (double y = -0.01; y > std::log(Tolerances::min_density_ratio); y *= 2.0) {
      const double rho = k_.rho * std::exp(y);
      const double c2 = c2_of(rho);
      if (!(c2 > 0.0)) {
        const auto tol = boost::math::tools::eps_tolerance<double>(40);
        const double rc = bracketed_root([&](double r) { const double v = c2_of(r); return std::isfinite(v) ? v : -1.0; },
                                         rho, good, std::isfinite(c2) ? c2 : -1.0, c2_of(good), tol, "sound-speed limit");
        double r = rc * (1.0 + 1e-9);
        if (!std::isfinite(sigma_at(r))) r = good;
        return {r, sigma_at(r)};
      }
      good = rho;
    }
    const double r = Tolerances::min_density_ratio * k_.rho;
    return {r, sigma_at(r)};
  }

  /// Y_t: the state at the end of the elastic fan (computed once, on first use).
  [[nodiscard]] const ThermoState& tension_yield_state() const {
    if (!yt_) {
      ThermoState w = fan_state(fan_k_, rho_t_);
      w.s = m_.s_yield();
      yt_.emplace(w);
    }
    return *yt_;
  }

 private:
  /// sigma, u and their rho-derivatives along the curve (NaN beyond its tension end).
  struct Local {
    double sigma, dsigma, u, du;
  };
  /// at_sigma's iteration on one branch piece [lo, hi]. `trial`: the tension elastic piece, taken
  /// before Y_t is known (at_sigma's comment); the first step that needs Y_t settles it, and a target
  /// beyond Y_t restarts on the plastic piece [vacuum ratio, rho_t].
  [[nodiscard]] std::optional<SigmaPoint> solve_sigma(double target, double rho_guess, double lo, double hi, bool tension,
                                                      bool trial) const {
    // true when the trial is settled on the elastic piece; false when the target lies beyond Y_t
    const auto settle = [&] {
      trial = false;
      return tension_yield_state().sigma() >= target;
    };
    const auto plastic_piece = [&] {
      return solve_sigma(target, rho_guess, Tolerances::min_density_ratio * k_.rho, rho_t_, true, false);
    };
    double rho;
    if (rho_guess > lo && rho_guess < hi) {
      rho = rho_guess;
    } else {
      const double start = tension ? hi : lo;
      const Local ls = local(start);
      rho = start + (ls.sigma - target) / (-ls.dsigma);
      // A target within one ulp of rho of the piece's start (a round-off-sized jump) rounds the
      // acoustic step to zero: start from the neighbouring density, not from the bisection
      // fallback, which on a long piece (no yield surface in reach: the fan runs to its c^2 = 0
      // end) builds the fan's panels far out to the sound-speed limit for a sub-ulp target.
      if (rho == start) rho = std::nextafter(start, tension ? lo : hi);
      if (!(rho > lo && rho < hi)) rho = tension ? std::fmax(0.5 * start, 0.5 * (lo + hi)) : 0.5 * (lo + std::fmin(hi, 2.0 * start));
    }
    bool lo_checked = !tension || lo == rho_t_;  // the tension end: checked before the bracket relies on it
    bool lo_beyond_end = false;  // the bracket's lower end lies beyond the end of the curve (c^2 <= 0)
    for (std::uintmax_t it = 0; it < Tolerances::max_iter; ++it) {
      const Local l = local(rho);
      if (!std::isfinite(l.sigma) || !std::isfinite(l.u)) {
        if (trial && !settle()) return plastic_piece();
        // beyond the end of the curve (c^2 <= 0): the bracket's lower end moves up
        if (!tension) throw PhysicsError(std::string("exact solver, ") + side_name(side_) + " side: non-finite shock state");
        lo = rho;
        lo_checked = true;
        lo_beyond_end = true;
        if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) return std::nullopt;
        rho = 0.5 * (lo + hi);
        continue;
      }
      const double f = l.sigma - target;
      if (f == 0.0) return SigmaPoint{rho, l.u, l.du / l.dsigma, 1.0 / l.dsigma};
      if (f > 0.0) {
        lo = rho;
        lo_beyond_end = false;
        trial = false;  // sigma(rho) > target on the elastic piece: the root lies on it
      } else {
        hi = rho;
      }
      const double step = -f / l.dsigma;
      if (std::abs(step) <= Tolerances::rho_step * rho) {
        if (trial && !(rho + step >= lo) && !settle()) return plastic_piece();
        return SigmaPoint{rho + step, l.u + l.du * step, l.du / l.dsigma, 1.0 / l.dsigma};
      }
      double next = rho + step;
      if (!(next > lo && next < hi)) {
        if (trial && !(next > lo) && !settle()) return plastic_piece();
        if (!lo_checked && !(next > lo)) {
          // Newton points past the vacuum end: is the target reachable at all? (A non-finite sigma
          // there means the curve ends above it: the bisection below then finds that end.)
          lo_checked = true;
          const Local le = local(lo);
          if (std::isfinite(le.sigma) && std::isfinite(le.u) && le.sigma < target) return std::nullopt;
        }
        next = 0.5 * (lo + hi);
      }
      if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) {
        if (trial && !settle()) return plastic_piece();
        const Local lm = local(next);
        if (!std::isfinite(lm.sigma)) return std::nullopt;
        // Closed against the end of the curve with the target still beyond it (sigma < target at
        // every finite point): the target is not on the curve. Returning the end point would make u
        // constant beyond the end and give G(sigma) spurious roots there (fuzz finding 7).
        if (lo_beyond_end && lm.sigma < target) return std::nullopt;
        return SigmaPoint{next, lm.u, lm.du / lm.dsigma, 1.0 / lm.dsigma};
      }
      rho = next;
    }
    throw PhysicsError(std::string("exact solver, ") + side_name(side_) + " side: no convergence (density at sigma = " +
                       std::to_string(target) + ")");
  }

  [[nodiscard]] Local local(double rho) const {
    if (rho > k_.rho) {
      const double sy = m_.s_yield();
      const auto shock = [&](const ThermoState& a, double s_b, double ds_b) {
        const Jump j = hugoniot(m_, a, rho, s_b, ds_b, sign_);
        const JumpSlope d = hugoniot_slope(m_, a, j, ds_b, sign_);
        return Local{j.b.sigma(), d.dsigma, j.b.u, d.du};
      };
      if (rho <= rho_c_) return shock(k_, elastic_deviator(k_.s, k_.rho, rho, m_.mu), -(4.0 / 3.0) * m_.mu / rho);
      if (rho_c_ > k_.rho) {
        const Jump pl = hugoniot(m_, yc_, rho, -sy, 0.0, sign_);
        if (pl.mass_flux <= m_pre_) {
          const JumpSlope d = hugoniot_slope(m_, yc_, pl, 0.0, sign_);
          return {pl.b.sigma(), d.dsigma, pl.b.u, d.du};
        }
      }
      return shock(k_, -sy, 0.0);
    }
    const FanCurve<E>* fan = &fan_k_;
    if (rho < k_.rho && rho < rho_t_ && rho_t_ < k_.rho) {
      (void)tension_yield_state();
      fan = &plastic_fan();
    }
    const ThermoState w = fan_state(*fan, rho);
    const double c2 = sound_speed2(m_, w.rho, w.e, w.s, fan->plastic());
    const double c = std::sqrt(c2);
    return {w.sigma(), -c2, w.u, sign_ * c / rho};
  }

  [[nodiscard]] ThermoState fan_state(const FanCurve<E>& fan, double rho) const {
    const ThermoState& a = fan.ahead();
    const double y = rho == a.rho ? 0.0 : std::log(rho / a.rho);
    double e, u;
    if (!fan.eval(y, e, u)) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return {rho, nan, nan, nan, nan};
    }
    return {rho, u, pressure(m_.eos, rho, e), fan.deviator(y), e};
  }

  [[nodiscard]] const FanCurve<E>& plastic_fan() const {
    if (!fan_t_) {
      const ThermoState& yt = tension_yield_state();
      fan_t_.emplace(m_, yt, sign_, true, std::log(Tolerances::min_density_ratio * k_.rho / yt.rho));
    }
    return *fan_t_;
  }

  static Wave jump_wave(WaveKind kind, double speed, const ThermoState& a, const ThermoState& b) noexcept {
    return {kind, speed, speed, a, b};
  }
  Wave fan_wave(const FanCurve<E>& fan, WaveKind kind, const ThermoState& a, const ThermoState& b) const {
    const bool pl = fan.plastic();
    const double head = a.u + sign_ * std::sqrt(sound_speed2(m_, a.rho, a.e, pl ? fan.ahead().s : a.s, pl));
    const double tail = b.u + sign_ * std::sqrt(sound_speed2(m_, b.rho, b.e, b.s, pl));
    return {kind, head, tail, a, b};
  }

  Medium<E> m_;
  ThermoState k_;
  Side side_;
  double sign_;
  double rho_c_ = 0.0, rho_t_ = 0.0, rho_max_ = 0.0;
  ThermoState yc_;
  double m_pre_ = 0.0, lambda_pre_ = 0.0;
  FanCurve<E> fan_k_;
  mutable std::optional<ThermoState> yt_;
  mutable std::optional<FanCurve<E>> fan_t_;
};

}  // namespace ep1d::exact
