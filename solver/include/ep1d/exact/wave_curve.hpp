// ep1d/exact/wave_curve.hpp — the exact wave curves of one side of an elastic-plastic Riemann
// problem, parametrised by the density behind the wave(s). The building block of the exact
// solver (exact.hpp), of the exact-shock wave-speed strategy and of the exact tests.
//
// References: Liu, Cheng & Li (2019) ("the paper"): (3.26) hypo-elastic law along a wave, (3.45)-(3.59)
// Rankine-Hugoniot relations (written for any p = A(rho) + B(rho) e), (3.49) yield densities;
// shared/reference/NOTES.md section 1 (conventions, shock and rarefaction relations), section 2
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
// Shocks (NOTES 1, paper (3.56)-(3.58)): e - e_K = -(sigma_K + sigma) tau / 2 with sigma = s - A - B e is
// linear in e, so  e = (e_K - tau (sigma_K + s - A)/2) / (1 - tau B / 2);  mass flux
// m^2 = (sigma_K - sigma)/tau, u = u_K + sign sqrt((sigma_K - sigma) tau), speed = u_K + sign m / rho_K.
// The two-wave structure is admissible while the plastic shock is not faster than the precursor:
// lambda_pl - lambda_pre = sign (m_pl - m_pre)/rho_Y (in the direction of propagation), i.e. m_pl <= m_pre.
// At m_pl = m_pre the three states lie on one Rayleigh line and the single shock K -> rho has the
// same (u, sigma, e): the curve is continuous across the overdriven threshold.
//
// Fans (NOTES 1): with y = ln(rho/rho_K),  de/dy = (A - s)/rho + (B/rho) e,  du/dy = sign c.
// The e-equation is linear: with phi(y) = int_0^y B/rho dy' (closed form because every EOS here has
// B affine in rho, B = B0 + B1 rho: phi = B0 (1/rho_K - 1/rho) + B1 ln(rho/rho_K)),
//   e(y) = exp(phi(y)) [ e_K + int_0^y exp(-phi) (A - s)/rho dy' ],
// evaluated by Gauss-Kronrod quadrature; u(y) = u_K + sign int_0^y c dy' by a second (nested)
// quadrature. The log variable keeps the integrands smooth even for the near-vacuum fans of the
// Euler tests. c^2 = a^2 - B s/rho^2 (+ 4 mu/(3 rho) on the elastic branch), (3.5) / NOTES 1.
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
};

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

/// Step 1 (paper (3.56)-(3.59) for any p = A + B e; NOTES 1): the closed-form Hugoniot.
template <LinearEos E>
[[nodiscard]] inline Jump hugoniot(const Medium<E>& m, const ThermoState& a, double rho, double s_b, double sign) noexcept {
  const double tau = 1.0 / a.rho - 1.0 / rho;
  const LinearInE l = m.eos.linear(rho);
  const double e = (a.e - 0.5 * tau * (a.sigma() + s_b - l.A)) / (1.0 - 0.5 * tau * l.B);
  const double p = l.A + l.B * e;
  const double dsig = a.sigma() - (s_b - p);
  const double du = std::sqrt(std::fmax(0.0, dsig * tau));
  const double mf = tau != 0.0 ? std::sqrt(std::fmax(0.0, dsig / tau)) : 0.0;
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
  /// Step 2 (NOTES 1, integrating factor): e at y = ln(rho/rho_a).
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
  /// Step 3 (NOTES 1): u at y by quadrature of c (nested in the energy quadrature).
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

/// The state behind a side's wave(s) at one density, with the waves (outermost first).
struct CurvePoint {
  ThermoState w;
  int n = 0;
  std::array<Wave, 2> waves{};
};

/// The wave curve of one side (see the file comment).
template <LinearEos E>
class SideCurve {
 public:
  SideCurve(const Medium<E>& m, const ThermoState& k, Side side) : m_(m), k_(k), side_(side), sign_(family_sign(side)) {
    // Step 0 (3.49; NOTES 2 item 10): yield densities; a state on the yield surface is yielded.
    if (m_.strength) {
      const double sy = m_.s_yield();
      const bool yc = at_yield(m_, k_.s) && k_.s <= 0.0;  // yielded in compression (both when s_y = 0)
      const bool yt = at_yield(m_, k_.s) && k_.s >= 0.0;
      rho_c_ = yc ? k_.rho : elastic_density_at(-sy, k_.s, k_.rho, m_.mu);
      rho_t_ = yt ? k_.rho : elastic_density_at(sy, k_.s, k_.rho, m_.mu);
      if (rho_c_ > k_.rho && rho_c_ < m_.eos.rho_max()) {
        const Jump pre = hugoniot(m_, k_, rho_c_, -sy, sign_);
        yc_ = pre.b;
        m_pre_ = pre.mass_flux;
        lambda_pre_ = pre.speed;
      } else {
        yc_ = k_;
        yc_.s = -sy;
      }
    } else {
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
    // A compression yield density at or beyond the compression limit is never reached (e.g. Y0 -> inf).
    if (rho_c_ >= rho_max_) rho_c_ = std::numeric_limits<double>::infinity();
  }

  [[nodiscard]] const ThermoState& ahead() const noexcept { return k_; }
  [[nodiscard]] const Medium<E>& medium() const noexcept { return m_; }
  [[nodiscard]] Side side() const noexcept { return side_; }
  [[nodiscard]] double sign() const noexcept { return sign_; }
  [[nodiscard]] double rho_compression_yield() const noexcept { return rho_c_; }
  [[nodiscard]] double rho_tension_yield() const noexcept { return rho_t_; }
  [[nodiscard]] double rho_max() const noexcept { return rho_max_; }

  /// sigma behind the wave(s) at density rho (fans: the energy quadrature only).
  [[nodiscard]] double sigma_at(double rho) const { return at(rho, false).w.sigma(); }

  /// The state and waves at density rho. `with_u` = false skips the fan velocity quadrature
  /// (u and the fan tail speeds are then NaN).
  [[nodiscard]] CurvePoint at(double rho, bool with_u = true) const {
    CurvePoint out;
    if (rho == k_.rho) {
      out.w = k_;
      return out;
    }
    const double sy = m_.s_yield();
    if (rho > k_.rho) {
      // Step 1 (compression): shocks, closed form.
      if (rho <= rho_c_) {
        const Jump j = hugoniot(m_, k_, rho, elastic_deviator(k_.s, k_.rho, rho, m_.mu), sign_);
        out.w = j.b;
        out.n = 1;
        out.waves[0] = jump_wave(m_.strength ? WaveKind::elastic_shock : WaveKind::shock, j.speed, k_, j.b);
        return out;
      }
      if (rho_c_ > k_.rho) {
        const Jump pl = hugoniot(m_, yc_, rho, -sy, sign_);
        if (pl.mass_flux <= m_pre_) {
          out.w = pl.b;
          out.n = 2;
          out.waves[0] = jump_wave(WaveKind::elastic_shock, lambda_pre_, k_, yc_);
          out.waves[1] = jump_wave(WaveKind::plastic_shock, pl.speed, yc_, pl.b);
          return out;
        }
        const Jump od = hugoniot(m_, k_, rho, -sy, sign_);
        out.w = od.b;
        out.n = 1;
        out.waves[0] = jump_wave(WaveKind::overdriven_shock, od.speed, k_, od.b);
        return out;
      }
      const Jump pl = hugoniot(m_, k_, rho, -sy, sign_);
      out.w = pl.b;
      out.n = 1;
      out.waves[0] = jump_wave(WaveKind::plastic_shock, pl.speed, k_, pl.b);
      return out;
    }
    // Step 2 (tension): fans by quadrature.
    if (rho >= rho_t_) {
      const Fan<E> fan(m_, k_, sign_, false);
      out.w = fan.state(rho, with_u);
      out.n = 1;
      out.waves[0] = fan_wave(fan, m_.strength ? WaveKind::elastic_rarefaction : WaveKind::rarefaction, k_, out.w, with_u);
      return out;
    }
    if (rho_t_ < k_.rho) {
      const ThermoState& yt = tension_yield_state();
      const Fan<E> elastic(m_, k_, sign_, false);
      const Fan<E> plastic(m_, yt, sign_, true);
      out.w = plastic.state(rho, with_u);
      out.n = 2;
      out.waves[0] = fan_wave(elastic, WaveKind::elastic_rarefaction, k_, yt, true);
      out.waves[1] = fan_wave(plastic, WaveKind::plastic_rarefaction, yt, out.w, with_u);
      return out;
    }
    ThermoState kk = k_;
    kk.s = sy;
    const Fan<E> plastic(m_, kk, sign_, true);
    out.w = plastic.state(rho, with_u);
    out.n = 1;
    out.waves[0] = fan_wave(plastic, WaveKind::plastic_rarefaction, k_, out.w, with_u);
    return out;
  }

  /// The density behind the wave(s) at which sigma = target (sigma(rho) is strictly decreasing).
  /// Returns nullopt when the target lies beyond the tension end of the curve (the fan reaches
  /// c^2 <= 0 or vacuum first); throws PhysicsError when it lies beyond the compression limit.
  [[nodiscard]] std::optional<double> invert_sigma(double target) const {
    const double sk = k_.sigma();
    if (target == sk) return k_.rho;
    const auto tol = boost::math::tools::eps_tolerance<double>(Tolerances::root_bits);
    const auto f = [&](double rho) { return sigma_at(rho) - target; };
    if (target < sk) {
      // compression: elastic piece [rho_K, rho_c], then plastic / overdriven piece [rho_c, rho_max)
      double lo = k_.rho, flo = sk - target;
      if (rho_c_ > k_.rho && std::isfinite(rho_c_)) {
        const double fc = yc_.sigma() - target;
        if (fc <= 0.0) return bracketed_root(f, lo, rho_c_, flo, fc, tol, "elastic shock density");
        lo = rho_c_;
        flo = fc;
      }
      // acoustic guess from the piece start (the Hugoniot stiffens: usually an upper bound), expand to the limit
      const ThermoState& st = lo == k_.rho ? k_ : yc_;
      const double c2 = sound_speed2(m_, st.rho, st.e, st.s, m_.strength && lo > k_.rho ? true : false);
      double hi = std::fmin(lo + 1.5 * flo / std::fmax(c2, 1e-300), 0.5 * (lo + rho_max_));
      double fhi = f(hi);
      for (int i = 0; fhi > 0.0 && i < 60; ++i) {
        lo = hi;
        flo = fhi;
        hi = 0.5 * (hi + rho_max_);
        if (!std::isfinite(rho_max_)) hi = 2.0 * lo;
        fhi = f(hi);
      }
      if (!(fhi <= 0.0))
        throw PhysicsError(std::string("exact solver, ") + side_name(side_) +
                           " side: compression to sigma = " + std::to_string(target) +
                           " Pa is beyond the EOS / Hugoniot limit (rho -> " + std::to_string(rho_max_) + ")");
      return bracketed_root(f, lo, hi, flo, fhi, tol, "shock density");
    }
    // tension: elastic fan piece [rho_t, rho_K], then plastic fan piece
    double hi = k_.rho, fhi = sk - target;
    if (m_.strength && rho_t_ < k_.rho) {
      const double ft = tension_yield_state().sigma() - target;
      if (ft >= 0.0) return bracketed_root(f, rho_t_, hi, ft, fhi, tol, "elastic rarefaction density");
      hi = rho_t_;
      fhi = ft;
    }
    const ThermoState st = hi == k_.rho ? k_ : tension_yield_state();
    const bool pl = m_.strength && hi <= rho_t_;  // plastic piece (or K yielded in tension)
    const double c2 = sound_speed2(m_, st.rho, st.e, st.s, pl);
    double y = -std::fmax(2.0 * (-fhi) / (st.rho * std::fmax(c2, 1e-300)), 1e-6);
    const double y_min = std::log(Tolerances::min_density_ratio * k_.rho / hi);
    for (int i = 0; i < 80; ++i) {
      y = std::fmax(y, y_min);
      const double lo = hi * std::exp(y);
      const ThermoState w = at(lo, false).w;
      const double cc = sound_speed2(m_, w.rho, w.e, w.s, pl);
      if (!(cc > 0.0) || !std::isfinite(w.sigma())) return std::nullopt;  // c^2 <= 0 before the target
      const double flo = w.sigma() - target;
      if (flo >= 0.0) return bracketed_root(f, lo, hi, flo, fhi, tol, "rarefaction density");
      if (y == y_min) return std::nullopt;  // vacuum before the target
      hi = lo;
      fhi = flo;
      y *= 2.0;
    }
    return std::nullopt;
  }

  /// The tension end of the curve: the smallest density with c^2 > 0 (or the vacuum ratio), and sigma there.
  [[nodiscard]] std::pair<double, double> tension_limit() const {
    const auto c2_of = [&](double rho) {
      const ThermoState w = at(rho, false).w;
      const bool pl = m_.strength && rho < rho_t_;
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
        const double r = rc * (1.0 + 1e-9);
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
      const Fan<E> fan(m_, k_, sign_, false);
      yt_ = fan.state(rho_t_, true);
      yt_->s = m_.s_yield();
    }
    return *yt_;
  }

 private:
  static Wave jump_wave(WaveKind kind, double speed, const ThermoState& a, const ThermoState& b) noexcept {
    return {kind, speed, speed, a, b};
  }
  static Wave fan_wave(const Fan<E>& fan, WaveKind kind, const ThermoState& a, const ThermoState& b, bool with_u) {
    const double head = a.u + fan.sign * std::sqrt(sound_speed2(fan.m, a.rho, a.e, fan.plastic ? fan.a.s : a.s, fan.plastic));
    const double tail = with_u ? fan.char_speed(b) : std::numeric_limits<double>::quiet_NaN();
    return {kind, head, tail, a, b};
  }

  Medium<E> m_;
  ThermoState k_;
  Side side_;
  double sign_;
  double rho_c_ = 0.0, rho_t_ = 0.0, rho_max_ = 0.0;
  ThermoState yc_;
  double m_pre_ = 0.0, lambda_pre_ = 0.0;
  mutable std::optional<ThermoState> yt_;
};

}  // namespace ep1d::exact
