// The exact elastic-plastic Riemann solver: the outer root in sigma*, half problems and sampling.
// See ep1d/exact/exact.hpp (method) and wave_curve.hpp here (the wave curves, with equation
// references). The adapter behind the one Riemann signature is riemann's (src/riemann/exact_adapter.cpp).
#include "ep1d/exact/exact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>

#include "ep1d/core/error.hpp"
#include "wave_curve.hpp"

namespace ep1d::exact {
namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

template <LinearEos E>
SideModel side_model(const Medium<E>& m, const ThermoState& k) {
  return {Eos{m.eos}, m.mu, m.Y0, m.strength, true, k};
}

template <LinearEos E>
ThermoState initial_state(const Medium<E>& m, const State& w, Side side) {
  if (!(w.rho > 0.0) || !std::isfinite(w.rho) || !std::isfinite(w.p) || !std::isfinite(w.u) || !std::isfinite(w.s))
    throw PhysicsError(std::string("exact solver, ") + side_name(side) + " state: not a finite state with rho > 0");
  if (!(w.rho < m.eos.rho_max()))
    throw PhysicsError(std::string("exact solver, ") + side_name(side) + " state: density at or beyond the EOS singularity");
  const ThermoState k = with_energy(m, w);
  const double c2 = sound_speed2(m, k.rho, k.e, k.s, false);
  if (!(c2 > 0.0))
    throw PhysicsError(std::string("exact solver, ") + side_name(side) + " state: c^2 = " + fmt(c2) + " <= 0");
  return k;
}

/// One side's curve followed in sigma by the outer iteration: the last point, for the warm start of
/// the next inner Newton (rho predicted to first order from d rho / d sigma).
template <LinearEos E>
struct Follower {
  const SideCurve<E>& c;
  double sigma = std::numeric_limits<double>::quiet_NaN();
  SigmaPoint last{0.0, 0.0, 0.0, 0.0};
  /// u and du/dsigma behind the side's wave(s) at sigma; nullopt beyond the tension end of the curve.
  std::optional<SigmaPoint> operator()(double s) {
    const double guess = std::isfinite(sigma) ? last.rho + (s - sigma) * last.drho_dsigma : 0.0;
    const auto p = c.at_sigma(s, guess);
    if (!p) return std::nullopt;
    if (!std::isfinite(p->u))
      throw PhysicsError(std::string("exact solver, ") + side_name(c.side()) +
                         " side: the rarefaction reaches c^2 <= 0 (at rho = " + fmt(p->rho) + ")");
    sigma = s;
    last = *p;
    return p;
  }
};

/// Acoustic impedance rho c of a state (elastic c).
template <LinearEos E>
double impedance(const Medium<E>& m, const ThermoState& k) {
  return k.rho * std::sqrt(sound_speed2(m, k.rho, k.e, k.s, false));
}

/// The stress resolution of a wave curve from k, as a stress: rho c^2 (elastic c). One ulp of the
/// density behind the wave moves sigma by eps rho c^2 (d sigma / d rho = -c^2 at the acoustic limit),
/// and sigma at a fixed density carries the same absolute round-off (A(rho) of a Mie-Grueneisen EOS
/// is rho0 a0^2 f(eta) with eta rounded), so no sigma is resolved better than eps rho c^2, at any
/// stress level: at sigma ~ 0 that is ~3e-5 Pa in copper. As the outer root's floor it stops the
/// iteration at Tolerances::sigma_step rho c^2, the resolution the inner density iteration stops at
/// (Tolerances::rho_step). A floor relative to |sigma| alone would vanish at sigma ~ 0, and the Newton
/// steps of a round-off-sized jump there would wander in that noise until max_iter.
template <LinearEos E>
double stress_resolution(const Medium<E>& m, const ThermoState& k) {
  return k.rho * sound_speed2(m, k.rho, k.e, k.s, false);
}

/// Step 2 (the outer root): G(sigma) is increasing; g(s) returns {G, dG/dsigma} (the sides' analytic
/// du/dsigma), nullopt beyond a side's tension end; `reachable` is a sigma both curves reach.
/// Newton from the acoustic guess sigma0, safeguarded by the bracket it accumulates (bisection when a
/// step leaves it; expansion by `width` x 4^k while one end is open); stops when the step is below
/// Tolerances::sigma_step of max(|sigma|, floor) (floor: at least the stress resolution of the curves,
/// stress_resolution). An unreachable sigma is an upper end of the bracket;
/// if the bracket closes on the tension end with G < 0 the sides separate: cavitation.
template <class Fn>
double root_in_sigma(Fn&& g, double reachable, double sigma0, double width, double floor, const char* cavitation) {
  const double inf = std::numeric_limits<double>::infinity();
  double lo = -inf, hi = inf, x = sigma0;
  const auto closed = [&] {
    return std::isfinite(lo) && std::isfinite(hi) &&
           hi - lo <= Tolerances::sigma_step * std::fmax(std::fmax(std::abs(lo), std::abs(hi)), floor);
  };
  for (std::uintmax_t it = 0; it < Tolerances::max_iter; ++it) {
    const auto r = g(x);
    if (!r) {
      hi = std::fmin(hi, x);
      if (closed()) throw PhysicsError(cavitation);
      x = std::isfinite(lo) ? 0.5 * (lo + hi) : std::fmin(reachable, hi - width);
      continue;
    }
    const double G = r->first, dG = r->second;
    if (G == 0.0) return x;
    if (G < 0.0) lo = x;
    else hi = std::fmin(hi, x);
    double next = x - G / dG;
    if (std::abs(next - x) <= Tolerances::sigma_step * std::fmax(std::abs(x), floor)) return next;
    if (!(next > lo && next < hi)) {
      if (std::isfinite(lo) && std::isfinite(hi)) {
        next = 0.5 * (lo + hi);
      } else {
        next = G < 0.0 ? x + width : x - width;
        width *= 4.0;
      }
    }
    if (closed()) return 0.5 * (lo + hi);
    x = next;
  }
  throw PhysicsError("exact solver: no convergence (sigma* at the contact)");
}

template <LinearEos E>
void check_star(const Medium<E>& m, const ThermoState& w, Side side) {
  const double c2 = sound_speed2(m, w.rho, w.e, w.s, m.strength && at_yield(m, w.s));
  if (!(c2 > 0.0) || !std::isfinite(w.p))
    throw PhysicsError(std::string("exact solver, ") + side_name(side) + " star state: c^2 = " + fmt(c2) +
                       " <= 0 (rho = " + fmt(w.rho) + ", p = " + fmt(w.p) + ")");
}

template <LinearEos EL, LinearEos ER>
ExactSolution solve_pair(const State& l, const State& r, const Medium<EL>& ml, const Medium<ER>& mr) {
  // Step 1: the two wave curves.
  const ThermoState kl = initial_state(ml, l, Side::left);
  const ThermoState kr = initial_state(mr, r, Side::right);
  const SideCurve<EL> cl(ml, kl, Side::left);
  const SideCurve<ER> cr(mr, kr, Side::right);

  // Step 2: G(sigma) = u_L - u_R = 0 from the acoustic guess.
  const double zl = impedance(ml, kl), zr = impedance(mr, kr);
  const double sigma0 = (zl * zr * (kr.u - kl.u) + zr * kl.sigma() + zl * kr.sigma()) / (zl + zr);
  const double amp = std::fmax(std::abs(kl.sigma() - kr.sigma()), zl * zr / (zl + zr) * std::abs(kl.u - kr.u));
  const double width = std::fmax(std::fmax(std::abs(sigma0 - kl.sigma()), std::abs(sigma0 - kr.sigma())),
                                 1e-6 * std::fmax(amp, std::fmax(std::abs(kl.sigma()), std::abs(kr.sigma()))) + 1e-300);
  const double floor = std::fmax(1e-3 * std::fmax(amp, std::fmax(std::abs(kl.sigma()), std::abs(kr.sigma()))),
                                 std::fmax(stress_resolution(ml, kl), stress_resolution(mr, kr)));
  Follower<EL> fl{cl};
  Follower<ER> fr{cr};
  const auto g = [&](double s) -> std::optional<std::pair<double, double>> {
    const auto pl = fl(s);
    if (!pl) return std::nullopt;
    const auto pr = fr(s);
    if (!pr) return std::nullopt;
    return std::pair{pl->u - pr->u, pl->du_dsigma - pr->du_dsigma};
  };
  constexpr const char* kCavitation =
      "exact solver: cavitation: the materials separate (no star state with u_L* = u_R* before the tension "
      "end of the wave curves: c^2 -> 0 or vacuum)";
  const double sigma = root_in_sigma(g, std::fmin(kl.sigma(), kr.sigma()), sigma0, width, floor, kCavitation);

  // Step 3: the star states and the waves. A root that a curve cannot reach lies within the root's
  // tolerance of that curve's tension end (the last Newton step or the bracket's midpoint crossed
  // it): the same separation as above, reported the same way, so that a problem and its mirror
  // image end alike (fuzz finding 5).
  const auto sl = fl(sigma);
  const auto sr = fr(sigma);
  if (!sl || !sr) throw PhysicsError(std::string(kCavitation) + " (sigma* at the tension end of the " +
                                     (sl ? "right" : "left") + " curve)");
  const CurvePoint pl = cl.at(sl->rho);
  const CurvePoint pr = cr.at(sr->rho);
  // A root in sigma with u_L* != u_R*: near a vacuum end sigma(u) is flat (a stiffened gas tends to
  // p = -p_inf), so the iteration meets the tolerance in sigma while the curves' velocities are still
  // apart: they meet only in the limit, i.e. the materials separate. Such a gap is ~1e-1 of the
  // velocity scale (findings item 8); the bound is 1e-6 of that scale, which includes the stresses
  // themselves (the root's tolerance is relative to them), plus the velocity resolution of the two
  // star states, u_roundoff.
  // u_roundoff: each star velocity is the curve's u at a density that inverts sigma* only to
  // Tolerances::rho_step (and sigma(rho) itself is a staircase of one ulp of rho, i.e. eps rho c^2
  // per step: a weak-jump problem at sigma ~ 0 resolves sigma only to ~3e-5 Pa in copper), so u_K*
  // carries rho_step rho* |du/drho| (= rho_step c on a fan, du/drho = c/rho), and its sum u_K + du
  // the rounding of u itself. A jump of round-off size has a velocity scale of the same round-off
  // size, so without this term its root's residual (one ulp of rho*: c eps ~ 1e-12 m/s; or one ulp
  // of u) would read as a gap.
  const auto du_drho = [](const SigmaPoint& q) { return std::abs(q.du_dsigma / q.drho_dsigma); };
  double u_roundoff = Tolerances::rho_step * (sl->rho * du_drho(*sl) + sr->rho * du_drho(*sr) +
                                              std::abs(pl.w.u) + std::abs(pr.w.u));
  if (!std::isfinite(u_roundoff)) u_roundoff = 0.0;  // a non-finite slope must not switch the check off
  const double u_scale =
      std::abs(kl.u - kr.u) + std::fmax(amp, std::fmax(std::abs(kl.sigma()), std::abs(kr.sigma()))) / std::fmin(zl, zr);
  if (std::abs(pl.w.u - pr.w.u) > 1e-6 * u_scale + u_roundoff)
    throw PhysicsError(std::string(kCavitation) + " (the curves meet only at their tension end: u_L* - u_R* = " +
                       fmt(pl.w.u - pr.w.u) + " m/s at sigma* = " + fmt(sigma) + ")");
  ExactSolution out;
  out.sigma_star = sigma;
  out.u_star = 0.5 * (pl.w.u + pr.w.u);
  out.contact_residual = std::abs(pl.w.u - pr.w.u);
  out.left_star = pl.w;
  out.right_star = pr.w;
  out.left_star.u = out.right_star.u = out.u_star;
  check_star(ml, out.left_star, Side::left);
  check_star(mr, out.right_star, Side::right);
  out.set_sides(side_model(ml, kl), side_model(mr, kr));
  for (int i = 0; i < pl.n; ++i) out.push_wave(pl.waves[i], true);
  out.push_wave({WaveKind::contact, out.u_star, out.u_star, out.left_star, out.right_star}, false);
  for (int i = pr.n - 1; i >= 0; --i) out.push_wave(pr.waves[i], false);
  return out;
}

template <LinearEos E>
ExactSolution solve_half(const State& w, const Medium<E>& m, Side side, bool imposed_velocity, double value) {
  const ThermoState k = initial_state(m, w, side);
  const SideCurve<E> c(m, k, side);
  double sigma;
  if (imposed_velocity) {
    // G(sigma) increasing: left material: u_L(sigma) - u_p; right material: u_p - u_R(sigma).
    const double z = impedance(m, k);
    // acoustic guess: left material (sign -1): u = u_K + (sigma - sigma_K)/z  =>  sigma0 = sigma_K + z (u_p - u_K) * (+1)
    // right material (sign +1): u = u_K - (sigma - sigma_K)/z =>  sigma0 = sigma_K - z (u_p - u_K)
    const double s0 = side == Side::left ? k.sigma() + z * (value - k.u) : k.sigma() - z * (value - k.u);
    const double amp = z * std::abs(value - k.u);
    const double width = std::fmax(std::abs(s0 - k.sigma()), 1e-6 * std::fmax(amp, std::abs(k.sigma())) + 1e-300);
    const double floor = std::fmax(1e-3 * std::fmax(amp, std::abs(k.sigma())), stress_resolution(m, k));
    Follower<E> f{c};
    const auto g = [&](double s) -> std::optional<std::pair<double, double>> {
      const auto p = f(s);
      if (!p) return std::nullopt;
      return side == Side::left ? std::pair{p->u - value, p->du_dsigma} : std::pair{value - p->u, -p->du_dsigma};
    };
    sigma = root_in_sigma(g, k.sigma(), s0, width, floor,
                          "exact solver: cavitation: the material cannot follow the piston (tension end of the "
                          "wave curve reached)");
  } else {
    sigma = value;
  }
  const auto rho = c.invert_sigma(sigma);
  if (!rho)
    throw PhysicsError(std::string("exact solver, ") + side_name(side) + " side: sigma = " + fmt(sigma) +
                       " Pa is beyond the tension end of the wave curve (c^2 -> 0 or vacuum)");
  const CurvePoint p = c.at(*rho);
  if (!std::isfinite(p.w.u))
    throw PhysicsError(std::string("exact solver, ") + side_name(side) + " side: the rarefaction reaches c^2 <= 0");
  ExactSolution out;
  out.sigma_star = sigma;
  out.u_star = imposed_velocity ? value : p.w.u;
  out.contact_residual = std::abs(out.u_star - p.w.u);
  ThermoState star = p.w;
  star.u = out.u_star;
  check_star(m, star, side);
  out.left_star = out.right_star = star;
  SideModel none;
  if (side == Side::left) {
    out.set_sides(side_model(m, k), none);
    for (int i = 0; i < p.n; ++i) out.push_wave(p.waves[i], true);
    out.push_wave({WaveKind::boundary, out.u_star, out.u_star, star, star}, false);
  } else {
    out.set_sides(none, side_model(m, k));
    out.push_wave({WaveKind::boundary, out.u_star, out.u_star, star, star}, false);
    for (int i = p.n - 1; i >= 0; --i) out.push_wave(p.waves[i], false);
  }
  return out;
}

}  // namespace

ExactSolution solve_exact(const State& left, const State& right, const Material& left_material,
                          const Material& right_material) {
  return with_media(left_material, right_material,
                    [&](const auto& ml, const auto& mr) { return solve_pair(left, right, ml, mr); });
}

ExactSolution solve_piston(const State& state, const Material& material, Side side, double u_piston) {
  return with_medium(material, [&](const auto& m) { return solve_half(state, m, side, true, u_piston); });
}

ExactSolution solve_free_surface(const State& state, const Material& material, Side side, double sigma_imposed) {
  return with_medium(material, [&](const auto& m) { return solve_half(state, m, side, false, sigma_imposed); });
}

// ---- Sampling ---------------------------------------------------------------------------------

namespace {

ThermoState fan_state(const SideModel& sm, Side side, const Wave& w, double xi) {
  return std::visit(
      [&](const auto& eos) {
        using E = std::remove_cvref_t<decltype(eos)>;
        const Medium<E> m{eos, sm.mu, sm.Y0, sm.strength};
        const bool plastic = w.kind == WaveKind::plastic_rarefaction;
        ThermoState a = w.ahead;
        if (plastic) a.s = m.s_yield();
        const Fan<E> fan(m, a, family_sign(side), plastic);
        const auto h = [&](double rho) { return fan.char_speed(fan.state(rho)) - xi; };
        const auto tol = boost::math::tools::eps_tolerance<double>(Tolerances::root_bits);
        const double rho = bracketed_root(h, w.behind.rho, a.rho, w.tail - xi, w.head - xi, tol, "fan sample");
        return fan.state(rho);
      },
      sm.eos);
}

}  // namespace

ThermoState ExactSolution::sample(double xi) const {
  // Step 4: walk the waves in x order.
  const std::size_t nl = n_left_;
  if (left_.present) {
    for (std::size_t i = 0; i < nl; ++i) {
      const Wave& w = waves_[i];
      if (xi < w.head) return w.ahead;
      if (is_fan(w.kind) && xi < w.tail) return fan_state(left_, Side::left, w, xi);
    }
  }
  if (xi < u_star) return left_star;
  if (!right_.present) return right_star;
  for (std::size_t i = nl + 1; i < n_; ++i) {
    const Wave& w = waves_[i];
    if (xi < w.tail) return w.behind;
    if (is_fan(w.kind) && xi < w.head) return fan_state(right_, Side::right, w, xi);
  }
  return right_.ahead;
}

}  // namespace ep1d::exact
