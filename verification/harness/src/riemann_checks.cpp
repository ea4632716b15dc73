// The Riemann-solver checks (riemann_checks.hpp): generators, residuals, bounds, the card.
//
// Scales. Round-off bounds are set against the natural scale of each quantity:
//  * velocity: u* = (sigma_l - sigma_r + m_l u_l - m_r u_r) / (m_l - m_r) with mass fluxes
//    m ~ rho c ~ 1e7 .. 1e8 kg/m^2/s; the numerator's terms reach |sigma| + |m u|, so one rounding
//    of it is ~ eps (|sigma| + |m u|) / |m|: u_scale = max |u| + (|sigma_l| + |sigma_r|) / min(rho c).
//  * stress: sigma* = sigma_K - m_K (u* - u_K), so a rounding of u* is multiplied by the impedance:
//    sigma_scale = max |sigma| + max |s| + max(rho c) u_scale.
// A yield state divides by tau = 1/rho - 1/rho~ with rho~/rho - 1 ~ Y0 / (2 mu) ~ 1e-3, which
// amplifies round-off by ~1e3; relations that pass through one are bounded at 1e-12 of the scale
// (~4500 ulps), the others at a few ulps.
#include "ep1d/harness/riemann_checks.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "ep1d/core/error.hpp"
#include "ep1d/core/strength.hpp"
#include "ep1d/core/suggest.hpp"
#include "ep1d/exact/exact.hpp"

namespace ep1d::harness {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

std::string state_text(const State& w) {
  return "{rho " + fmt(w.rho) + ", u " + fmt(w.u) + ", p " + fmt(w.p) + ", s_xx " + fmt(w.s) + "}";
}

double impedance(const Material& m, const State& w) {
  return with_medium(m, [&](const auto& md) { return w.rho * std::sqrt(elastic_sound_speed2(md, w)); });
}

double u_scale(const RiemannProblem& p) {
  return std::fmax(std::abs(p.left.u), std::abs(p.right.u)) +
         (std::abs(p.left.sigma()) + std::abs(p.right.sigma())) /
             std::fmin(impedance(p.left_material, p.left), impedance(p.right_material, p.right));
}

double sigma_scale(const RiemannProblem& p) {
  return std::fmax(std::abs(p.left.sigma()), std::abs(p.right.sigma())) +
         std::fmax(std::abs(p.left.s), std::abs(p.right.s)) +
         std::fmax(impedance(p.left_material, p.left), impedance(p.right_material, p.right)) * u_scale(p);
}

// ---- Problem generators ---------------------------------------------------------------------------
// Metals: the built-in table (copper, aluminium, tantalum, steel-304, tungsten, lead, beryllium,
// nickel, molybdenum). States: density within +-2 % of rho0 unless stated, deviators by regime.

const std::vector<const Material*>& metals() {
  static const std::vector<const Material*> m = [] {
    std::vector<const Material*> v;
    for (std::string_view n : builtin_material_names())
      if (builtin_material(n).can_yield()) v.push_back(&builtin_material(n));
    return v;
  }();
  return m;
}

const std::vector<Material>& fluids() {
  static const std::vector<Material> f{
      Material{"air", make_ideal_gas(1.4), Hydrodynamic{}},
      Material{"water", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}},
      Material{"copper-fluid", builtin_material("copper").eos, Hydrodynamic{}},
  };
  return f;
}

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double unit() { return unit_(rng_); }
  double in(double a, double b) { return a + (b - a) * unit(); }
  double sign() { return unit() < 0.5 ? -1.0 : 1.0; }
  const Material& metal() { return *metals()[std::size_t(unit() * double(metals().size())) % metals().size()]; }

 private:
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

double s_yield(const Material& m) { return 2.0 * m.yield_strength() / 3.0; }

RiemannProblem make(ProblemClass c, const Material& ml, const State& l, const Material& mr, const State& r) {
  return RiemannProblem{"", c, l, r, ml, mr};
}

/// A solid state: rho within +-2 % of rho0, p in [p_lo, p_hi], s = frac * (2 Y0 / 3).
State solid(Draw& d, const Material& m, double p_lo, double p_hi, double frac, double u) {
  const double rho0 = std::get<MieGruneisen>(m.eos).rho0;
  return {rho0 * d.in(0.98, 1.02), u, d.in(p_lo, p_hi), frac * s_yield(m)};
}

RiemannProblem draw_problem(ProblemClass c, Draw& d) {
  switch (c) {
    case ProblemClass::elastic: {
      // Deviators within half the surface and a velocity jump of at most a fifth of the elastic
      // limit's (2 Y0/3) / (rho c): the waves stay elastic.
      const Material& ml = d.metal();
      const Material& mr = d.unit() < 0.5 ? ml : d.metal();
      const State l0 = solid(d, ml, -2e8, 1e9, d.in(-0.5, 0.5), 0.0);
      const State r0 = solid(d, mr, -2e8, 1e9, d.in(-0.5, 0.5), 0.0);
      const double du = 0.2 * std::fmin(s_yield(ml) / impedance(ml, l0), s_yield(mr) / impedance(mr, r0));
      State l = l0, r = r0;
      l.u = d.in(-du, du);
      r.u = d.in(-du, du);
      return make(c, ml, l, mr, r);
    }
    case ProblemClass::at_yield: {
      const Material& ml = d.metal();
      const Material& mr = d.unit() < 0.5 ? ml : d.metal();
      const double fl = d.unit() < 0.75 ? d.sign() : d.in(-0.9, 0.9);
      const double fr = d.unit() < 0.75 ? d.sign() : d.in(-0.9, 0.9);
      return make(c, ml, solid(d, ml, -5e8, 1.5e9, fl, d.in(-200, 200)), mr, solid(d, mr, -5e8, 1.5e9, fr, d.in(-200, 200)));
    }
    case ProblemClass::pre_stressed: {
      const Material& ml = d.metal();
      const Material& mr = d.unit() < 0.5 ? ml : d.metal();
      return make(c, ml, solid(d, ml, -5e8, 1.5e9, d.in(-0.9, 0.9), d.in(-200, 200)), mr,
                  solid(d, mr, -5e8, 1.5e9, d.in(-0.9, 0.9), d.in(-200, 200)));
    }
    case ProblemClass::impact: {
      const Material& ml = d.metal();
      const Material& mr = d.metal();
      State l = solid(d, ml, 0.0, 1e5, d.unit() < 0.5 ? 0.0 : d.in(-0.9, 0.9), d.in(50, 1500));
      State r = solid(d, mr, 0.0, 1e5, d.unit() < 0.5 ? 0.0 : d.in(-0.9, 0.9), 0.0);
      l.rho = std::get<MieGruneisen>(ml.eos).rho0;
      r.rho = std::get<MieGruneisen>(mr.eos).rho0;
      return make(c, ml, l, mr, r);
    }
    case ProblemClass::release: {
      // Pre-compressed (0.5 .. 1.5 GPa) sides pulled apart at 1 .. 40 m/s each: the releases end in
      // compression or mild tension, far above cavitation.
      const Material& ml = d.metal();
      const Material& mr = d.unit() < 0.5 ? ml : d.metal();
      const double v = d.in(1, 40);
      return make(c, ml, solid(d, ml, 5e8, 1.5e9, d.in(-1, 1), -v), mr, solid(d, mr, 5e8, 1.5e9, d.in(-1, 1), v));
    }
    case ProblemClass::multi_material: {
      const Material& ml = d.metal();
      const Material* mr = &d.metal();
      while (mr == &ml) mr = &d.metal();
      const double fl = d.unit() < 0.5 ? d.sign() : d.in(-0.9, 0.9);
      const double fr = d.unit() < 0.5 ? d.sign() : d.in(-0.9, 0.9);
      return make(c, ml, solid(d, ml, -2e8, 1e9, fl, d.in(-100, 100)), *mr, solid(d, *mr, -2e8, 1e9, fr, d.in(-100, 100)));
    }
    case ProblemClass::fluid: {
      const auto& f = fluids();
      const Material& ml = f[std::size_t(d.unit() * 3.0) % 3];
      const Material& mr = f[std::size_t(d.unit() * 3.0) % 3];
      const auto state = [&](const Material& m) {
        const bool gas = std::holds_alternative<IdealGas>(m.eos);
        const double rho = gas ? d.in(0.1, 2.1) : (m.name == "water" ? 1000.0 : 8930.0) * d.in(0.99, 1.01);
        const double p = gas ? d.in(1e4, 1e6) : d.in(1e5, 1e9);
        const double umax = gas ? 300.0 : 100.0;
        return State{rho, d.in(-umax, umax), p, 0.0};
      };
      return make(c, ml, state(ml), mr, state(mr));
    }
  }
  throw std::logic_error("unknown problem class");
}

constexpr ProblemClass kSolidClasses[] = {
    ProblemClass::elastic, ProblemClass::at_yield, ProblemClass::pre_stressed, ProblemClass::impact,
    ProblemClass::release, ProblemClass::multi_material};
constexpr ProblemClass kStressClasses[] = {ProblemClass::multi_material, ProblemClass::at_yield,
                                           ProblemClass::pre_stressed, ProblemClass::impact};
constexpr ProblemClass kFluidClass[] = {ProblemClass::fluid};
/// Every class, in the order of its name table.
constexpr auto kAllClasses = [] {
  std::array<ProblemClass, kProblemClassChoices.size()> a{};
  for (std::size_t k = 0; k < a.size(); ++k) a[k] = kProblemClassChoices[k].value;
  return a;
}();

/// n problems cycling over `classes`, ids "<prefix>/<k>".
std::vector<RiemannProblem> mixed(std::uint64_t seed, std::size_t n, std::span<const ProblemClass> cs,
                                  std::string_view prefix) {
  Draw d(seed);
  std::vector<RiemannProblem> v;
  v.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    v.push_back(draw_problem(cs[k % cs.size()], d));
    v.back().id = std::string(prefix) + "/" + std::to_string(k);
  }
  return v;
}

// ---- Evaluation helpers ---------------------------------------------------------------------------

/// Accumulates residuals of one check.
struct Tally {
  CheckResult r;
  Tally(const Check& c, std::size_t problems, std::string_view name) {
    r.check = std::string(name);
    r.bound = c.bound;
    r.problems = problems;
  }
  void bad(const RiemannProblem& p, const std::string& msg) {
    if (r.bad_answers++ == 0) r.first_bad_answer = p.id + ": " + msg + " (" + p.describe() + ")";
  }
  void residual(const RiemannProblem& p, double x, const std::string& detail) {
    const double v = std::isnan(x) ? std::numeric_limits<double>::infinity() : x;
    if (!(x <= r.bound)) ++r.failures;  // NaN fails
    if (r.worst_problem.empty() || v > r.worst) {
      r.worst = v;
      r.worst_problem = p.id + " (" + p.describe() + ")";
      r.worst_detail = detail;
    }
  }
  void not_applicable(std::string why) {
    r.applicable = false;
    r.reason = std::move(why);
  }
};

/// One problem's residual and what was measured there. A measure taken on both sides keeps the
/// worse (`take`): the later side on a tie, never a NaN.
struct Worst {
  double value = 0.0;
  std::string where;
  /// Keeps x when it is at least the value so far, with `describe()`, which is only called then.
  template <class Describe>
  void take(double x, Describe describe) {
    if (x >= value) {
      value = x;
      where = describe();
    }
  }
};

std::string side_name(int k) { return k == 0 ? "left" : "right"; }

/// What a check reads from an answer beyond u* and sigma*: `has` says whether an answer carries it,
/// `unreported` is the card's reason when no usable answer does, `missing` the bad-answer message
/// when one usable answer does not.
struct Need {
  bool (*has)(const RiemannAnswer&);
  const char* unreported;
  const char* missing;
};
constexpr Need kNothing{[](const RiemannAnswer&) { return true; }, "", ""};
constexpr Need kStarStates{[](const RiemannAnswer& a) -> bool { return a.left_star && a.right_star; },
                           "the solver reports no star states (left_star, right_star)", "no star states in this answer"};
constexpr Need kWaveSpeeds{[](const RiemannAnswer& a) -> bool { return a.lambda_left && a.lambda_right; },
                           "the solver reports no wave speeds (lambda_left, lambda_right)", "no wave speeds in this answer"};
constexpr Need kStarsAndSpeeds{
    [](const RiemannAnswer& a) -> bool { return a.left_star && a.right_star && a.lambda_left && a.lambda_right; },
    "the solver reports no star states or no wave speeds", "no star states or wave speeds in this answer"};
constexpr Need kStarEnergies{
    [](const RiemannAnswer& a) -> bool { return a.left_star && a.left_star->e && a.right_star && a.right_star->e; },
    "the solver reports no star energies (left_star.e, right_star.e)", "no star energies in this answer"};

/// Counts answers with an error as bad; returns false for them.
bool usable(Tally& t, const RiemannProblem& p, const RiemannAnswer& a) {
  if (a.ok()) return true;
  t.bad(p, a.error);
  return false;
}

/// A check needs a quantity the solver does not report when no usable answer has it (with no
/// usable answer at all, the bad answers are the finding, not the missing quantity).
bool reports(std::span<const RiemannAnswer> answers, const Need& need) {
  const bool any_ok = std::any_of(answers.begin(), answers.end(), [](const RiemannAnswer& a) { return a.ok(); });
  return !any_ok ||
         std::any_of(answers.begin(), answers.end(), [&](const RiemannAnswer& a) { return a.ok() && need.has(a); });
}

/// A check's result when the solver does not report what it needs (`need.unreported` says what).
CheckResult not_applicable(const Check& c, std::span<const RiemannProblem> ps, const Need& need) {
  Tally t(c, ps.size(), c.name);
  t.not_applicable(need.unreported);
  return t.r;
}

/// The loop of a check with one answer per problem: not applicable when the solver does not report
/// what the check needs; otherwise an answer with an error or without what is needed is a bad
/// answer, and every other problem's residual is `measure(problem, answer)` (a Worst).
template <class Measure>
CheckResult for_each_answer(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as,
                            const Need& need, Measure measure) {
  if (!reports(as, need)) return not_applicable(c, ps, need);
  Tally t(c, ps.size(), c.name);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const RiemannProblem& p = ps[i];
    const RiemannAnswer& a = as[i];
    if (!usable(t, p, a)) continue;
    if (!need.has(a)) {
      t.bad(p, need.missing);
      continue;
    }
    const Worst w = measure(p, a);
    t.residual(p, w.value, w.where);
  }
  return t.r;
}

/// Each problem and its partner (a check comparing two solves): the pose of pose_pairs<Partner>.
template <RiemannProblem (*Partner)(const RiemannProblem&)>
std::vector<RiemannProblem> pose_pairs(std::span<const RiemannProblem> ps) {
  std::vector<RiemannProblem> v;
  for (const auto& p : ps) {
    v.push_back(p);
    v.push_back(Partner(p));
  }
  return v;
}

/// for_each_answer for the answers to pose_pairs<Partner>: problem p's answer a and its partner q's
/// answer b, each counted bad against its own problem; the residual is `measure(p, a, q, b)`.
template <RiemannProblem (*Partner)(const RiemannProblem&), class Measure>
CheckResult for_each_pair(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as,
                          Measure measure) {
  Tally t(c, ps.size(), c.name);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const RiemannProblem& p = ps[i];
    const RiemannProblem q = Partner(p);
    const RiemannAnswer& a = as[2 * i];
    const RiemannAnswer& b = as[2 * i + 1];
    if (!usable(t, p, a) || !usable(t, q, b)) continue;
    const Worst w = measure(p, a, q, b);
    t.residual(p, w.value, w.where);
  }
  return t.r;
}

std::vector<RiemannProblem> identity_pose(std::span<const RiemannProblem> p) { return {p.begin(), p.end()}; }

// ---- fixed-point ----------------------------------------------------------------------------------
std::vector<RiemannProblem> gen_fixed_point(std::uint64_t seed, std::size_t n) {
  auto v = mixed(seed, n, kAllClasses, "fixed-point");
  for (auto& p : v) {
    p.right = p.left;
    p.right_material = p.left_material;
  }
  return v;
}
CheckResult eval_fixed_point(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_answer(c, ps, as, kNothing, [](const RiemannProblem& p, const RiemannAnswer& a) -> Worst {
    if (a.plastic_left || a.plastic_right)
      return {std::numeric_limits<double>::infinity(), "a plastic wave reported for equal states"};
    const double us = u_scale(p), ss = sigma_scale(p);
    const double x = std::fmax(std::abs(a.u_star - p.left.u) / us,
                               std::fmax(std::abs(a.sigma_star - p.left.sigma()), std::abs(a.sigma_right() - p.left.sigma())) / ss);
    return {x / kEps, "u* " + fmt(a.u_star) + " for u " + fmt(p.left.u) + ", sigma* " + fmt(a.sigma_star) + " / " +
                          fmt(a.sigma_right()) + " for sigma " + fmt(p.left.sigma())};
  });
}

// ---- mirror-symmetry ------------------------------------------------------------------------------
RiemannProblem mirror(const RiemannProblem& p) {
  RiemannProblem m = p;
  m.id = p.id + "'";
  m.left = {p.right.rho, -p.right.u, p.right.p, p.right.s};
  m.right = {p.left.rho, -p.left.u, p.left.p, p.left.s};
  m.left_material = p.right_material;
  m.right_material = p.left_material;
  return m;
}
std::vector<RiemannProblem> gen_mirror(std::uint64_t seed, std::size_t n) { return mixed(seed, n, kAllClasses, "mirror-symmetry"); }
CheckResult eval_mirror(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_pair<mirror>(c, ps, as, [](const RiemannProblem& p, const RiemannAnswer& a, const RiemannProblem&,
                                             const RiemannAnswer& b) -> Worst {
    if (a.plastic_left != b.plastic_right || a.plastic_right != b.plastic_left)
      return {std::numeric_limits<double>::infinity(), "the plastic flags are not swapped by the mirror image"};
    const double us = u_scale(p), ss = sigma_scale(p);
    const double x = std::fmax(std::abs(a.u_star + b.u_star) / us,
                               std::fmax(std::abs(a.sigma_star - b.sigma_right()), std::abs(a.sigma_right() - b.sigma_star)) / ss);
    return {x, "u* " + fmt(a.u_star) + " and mirrored " + fmt(b.u_star) + ", sigma* " + fmt(a.sigma_star) +
                   " and mirrored " + fmt(b.sigma_right())};
  });
}

// ---- galilean-invariance --------------------------------------------------------------------------
// Solids only, shifts of 50 .. 200 m/s: far below every sound speed, so speed estimates that clip
// at zero (a Lagrangian HLLC's min(., 0)) are not activated and the invariance is exact in theory.
double shift_of(const RiemannProblem& p) {
  // A deterministic shift from the problem's own numbers (the pose must not need the generator).
  const double f = std::fmod(std::abs(p.left.rho * 7.0 + p.right.rho * 13.0), 1.0);
  return (f < 0.5 ? -1.0 : 1.0) * (50.0 + 300.0 * std::abs(f - 0.5));
}
RiemannProblem shifted(const RiemannProblem& p) {
  RiemannProblem m = p;
  m.id = p.id + "+U";
  m.left.u += shift_of(p);
  m.right.u += shift_of(p);
  return m;
}
std::vector<RiemannProblem> gen_galilean(std::uint64_t seed, std::size_t n) { return mixed(seed, n, kSolidClasses, "galilean-invariance"); }
CheckResult eval_galilean(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_pair<shifted>(c, ps, as, [](const RiemannProblem& p, const RiemannAnswer& a, const RiemannProblem& q,
                                              const RiemannAnswer& b) -> Worst {
    const double U = shift_of(p);
    const double us = u_scale(q), ss = sigma_scale(q);
    const double x = std::fmax(std::abs(b.u_star - a.u_star - U) / us,
                               std::fmax(std::abs(b.sigma_star - a.sigma_star), std::abs(b.sigma_right() - a.sigma_right())) / ss);
    return {x, "u* " + fmt(a.u_star) + " and shifted by " + fmt(U) + ": " + fmt(b.u_star) + ", sigma* " +
                   fmt(a.sigma_star) + " and " + fmt(b.sigma_star)};
  });
}

// ---- velocity-continuity --------------------------------------------------------------------------
std::vector<RiemannProblem> gen_velocity(std::uint64_t seed, std::size_t n) { return mixed(seed, n, kAllClasses, "velocity-continuity"); }
CheckResult eval_velocity(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_answer(c, ps, as, kStarStates, [](const RiemannProblem& p, const RiemannAnswer& a) -> Worst {
    const double x = std::fmax(std::abs(a.left_star->u - a.u_star), std::abs(a.right_star->u - a.u_star)) / u_scale(p);
    return {x / kEps, "u* " + fmt(a.u_star) + ", star states' u " + fmt(a.left_star->u) + " | " + fmt(a.right_star->u)};
  });
}

// ---- stress-continuity ----------------------------------------------------------------------------
// Two different metals both on their yield surfaces are where a solver that carries p* continuous
// (and clamps each side's deviator with its own Y0) breaks sigma continuity; half the problems are so.
std::vector<RiemannProblem> gen_stress(std::uint64_t seed, std::size_t n) {
  auto v = mixed(seed, n, kStressClasses, "stress-continuity");
  Draw d(seed ^ 0x5eedULL);
  for (std::size_t k = 0; k < v.size(); k += 2) {
    RiemannProblem& p = v[k];
    const Material& ml = d.metal();
    const Material* mr = &d.metal();
    while (mr == &ml || mr->yield_strength() == ml.yield_strength()) mr = &d.metal();
    p.problem_class = ProblemClass::multi_material;
    p.left_material = ml;
    p.right_material = *mr;
    // Converging at 5 .. 50 m/s, both at compressive yield: the compression keeps both sides plastic.
    p.left = solid(d, ml, 1e8, 1e9, -1.0, d.in(5, 50));
    p.right = solid(d, *mr, 1e8, 1e9, -1.0, 0.0);
  }
  return v;
}
CheckResult eval_stress(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_answer(c, ps, as, kNothing, [](const RiemannProblem&, const RiemannAnswer& a) -> Worst {
    // The reported stresses, and where the star states are reported the stresses they carry
    // (sigma = s - p: one rounding of max(|p*|, |s*|) per side).
    double jump = std::abs(a.sigma_star - a.sigma_right());
    double scale = std::abs(a.sigma_star) + std::abs(a.sigma_right());
    std::string detail = "sigma* " + fmt(a.sigma_star) + " | " + fmt(a.sigma_right());
    if (a.left_star && a.right_star) {
      jump = std::fmax(jump, std::abs(a.left_star->sigma() - a.right_star->sigma()));
      scale = std::fmax(scale, std::abs(a.left_star->p) + std::abs(a.right_star->p) + std::abs(a.left_star->s) +
                                   std::abs(a.right_star->s));
      detail += ", star states' sigma " + fmt(a.left_star->sigma()) + " | " + fmt(a.right_star->sigma());
    }
    return {scale == 0.0 ? 0.0 : jump / scale / kEps, detail};
  });
}

// ---- wave-ordering --------------------------------------------------------------------------------
std::vector<RiemannProblem> gen_ordering(std::uint64_t seed, std::size_t n) { return mixed(seed, n, kAllClasses, "wave-ordering"); }
CheckResult eval_ordering(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_answer(c, ps, as, kWaveSpeeds, [](const RiemannProblem& p, const RiemannAnswer& a) -> Worst {
    // lambda_left < u* < lambda_right: the star region lies between the waves that bound it. The
    // residual is the worse violation over u_scale.
    const double v = std::fmax(a.u_star - *a.lambda_right, *a.lambda_left - a.u_star);
    return {std::fmax(v, 0.0) / u_scale(p),
            "lambda_left " + fmt(*a.lambda_left) + ", u* " + fmt(a.u_star) + ", lambda_right " + fmt(*a.lambda_right)};
  });
}

// ---- rankine-hugoniot (mass, momentum) ------------------------------------------------------------
/// The state ahead of side k's inner wave: the precursor's state when one is reported, else the input.
ReportedState ahead(const RiemannProblem& p, const RiemannAnswer& a, int k) {
  const State& in = k == 0 ? p.left : p.right;
  const auto& pre = k == 0 ? a.precursor_left : a.precursor_right;
  const bool plastic = k == 0 ? a.plastic_left : a.plastic_right;
  if (plastic && pre) return *pre;
  return {in.rho, in.u, in.p, in.s, std::nullopt};
}
std::vector<RiemannProblem> gen_rh(std::uint64_t seed, std::size_t n) { return mixed(seed, n, kSolidClasses, "rankine-hugoniot"); }
CheckResult eval_rh_mass(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_answer(c, ps, as, kStarsAndSpeeds, [](const RiemannProblem& p, const RiemannAnswer& a) {
    Worst w;
    for (int k = 0; k < 2; ++k) {
      const ReportedState ah = ahead(p, a, k);
      const double lambda = k == 0 ? *a.lambda_left : *a.lambda_right;
      const ReportedState& star = k == 0 ? *a.left_star : *a.right_star;
      // rho* (lambda - u*) = rho~ (lambda - u~)
      const double m_ahead = ah.rho * (lambda - ah.u);
      const double m_star = star.rho * (lambda - a.u_star);
      w.take(std::abs(m_star - m_ahead) / std::fmax(std::abs(m_ahead), 1e-300), [&] {
        return side_name(k) + " wave: mass flux " + fmt(m_star) + " behind, " + fmt(m_ahead) + " ahead";
      });
    }
    return w;
  });
}
CheckResult eval_rh_momentum(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  // Applicable where its pair rankine-hugoniot-mass is (star states and wave speeds reported); an
  // answer needs only the wave speeds.
  if (!reports(as, kStarsAndSpeeds)) return not_applicable(c, ps, kStarsAndSpeeds);
  return for_each_answer(c, ps, as, kWaveSpeeds, [](const RiemannProblem& p, const RiemannAnswer& a) {
    Worst w;
    for (int k = 0; k < 2; ++k) {
      const ReportedState ah = ahead(p, a, k);
      const double lambda = k == 0 ? *a.lambda_left : *a.lambda_right;
      const double sigma = k == 0 ? a.sigma_star : a.sigma_right();
      // sigma* = sigma~ - rho~ (lambda - u~) (u* - u~)
      const double m = ah.rho * (lambda - ah.u);
      const double rhs = ah.sigma() - m * (a.u_star - ah.u);
      w.take(std::abs(sigma - rhs) / (std::abs(ah.sigma()) + std::abs(m * (a.u_star - ah.u)) + 1.0),
             [&] { return side_name(k) + " wave: sigma* " + fmt(sigma) + ", jump condition " + fmt(rhs); });
    }
    return w;
  });
}

// ---- star-eos -------------------------------------------------------------------------------------
std::vector<RiemannProblem> gen_eos(std::uint64_t seed, std::size_t n) { return mixed(seed, n, kAllClasses, "star-eos"); }
CheckResult eval_eos(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_answer(c, ps, as, kStarEnergies, [](const RiemannProblem& p, const RiemannAnswer& a) {
    Worst w;
    for (int k = 0; k < 2; ++k) {
      const ReportedState& s = k == 0 ? *a.left_star : *a.right_star;
      const Eos& eos = (k == 0 ? p.left_material : p.right_material).eos;
      // p = A(rho) + B(rho) e rounds at eps (|A| + |B e|): the scale is the two terms' magnitudes.
      const double a0 = pressure(eos, s.rho, 0.0);
      const double pe = pressure(eos, s.rho, *s.e);
      const double scale = std::abs(a0) + std::abs(pe - a0) + std::abs(s.p);
      w.take(std::abs(pe - s.p) / scale / kEps,
             [&] { return side_name(k) + " star: p " + fmt(s.p) + ", EOS p(rho*, e*) " + fmt(pe); });
    }
    return w;
  });
}

// ---- yield-surface --------------------------------------------------------------------------------
std::vector<RiemannProblem> gen_yield(std::uint64_t seed, std::size_t n) { return mixed(seed, n, kAllClasses, "yield-surface"); }
CheckResult eval_yield(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_answer(c, ps, as, kStarStates, [](const RiemannProblem& p, const RiemannAnswer& a) {
    Worst w;
    for (int k = 0; k < 2; ++k) {
      const Material& m = k == 0 ? p.left_material : p.right_material;
      const double s = (k == 0 ? a.left_star : a.right_star)->s;
      // Beyond the surface by more than the radial return's round-off band (at_yield: 1e-12 of
      // s_yield + mu), relative to s_yield; any deviator in a fluid (s_yield = 0) is a violation.
      const double sy = m.has_strength() ? s_yield(m) : 0.0;
      const double excess = std::abs(s) - sy - 1e-12 * (sy + m.shear_modulus());
      w.take(excess <= 0.0 ? 0.0 : (sy > 0.0 ? excess / sy : std::numeric_limits<double>::infinity()),
             [&] { return side_name(k) + " star s_xx " + fmt(s) + ", 2 Y0 / 3 = " + fmt(sy); });
    }
    return w;
  });
}

// ---- fluid-hllc -----------------------------------------------------------------------------------
std::vector<RiemannProblem> gen_fluid(std::uint64_t seed, std::size_t n) { return mixed(seed, n, kFluidClass, "fluid-hllc"); }
CheckResult eval_fluid(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  // mu = Y0 = 0: Toro's HLLC (Toro 2009, section 10.4.2, eqs. 10.37 and 10.40 in Lagrangian form:
  // p* = p_K + rho_K (S_K - u_K)(S* - u_K)) with the paper's speed estimates (MODEL.md 3.1):
  // S_L = min(u_L - a_L, u_R - a_R, 0), S_R = max(u_L + a_L, u_R + a_R, 0), written here independently.
  return for_each_answer(c, ps, as, kNothing, [](const RiemannProblem& p, const RiemannAnswer& a) -> Worst {
    const State& l = p.left;
    const State& r = p.right;
    const auto sound = [](const Eos& eos, const State& w) {
      return std::sqrt(std::visit([&](const auto& e) { return bulk_sound_speed2(e, w.rho, w.p); }, eos));
    };
    const double al = sound(p.left_material.eos, l);
    const double ar = sound(p.right_material.eos, r);
    const double sl = std::min({l.u - al, r.u - ar, 0.0});
    const double sr = std::max({l.u + al, r.u + ar, 0.0});
    const double s_star = (r.p - l.p + l.rho * l.u * (sl - l.u) - r.rho * r.u * (sr - r.u)) / (l.rho * (sl - l.u) - r.rho * (sr - r.u));
    const double p_star = l.p + l.rho * (sl - l.u) * (s_star - l.u);
    const double us = std::fmax(std::abs(l.u), std::abs(r.u)) + (l.p + r.p) / std::fmin(l.rho * al, r.rho * ar);
    const double ps_ = l.p + r.p + std::abs(p_star) + std::fmax(l.rho * al, r.rho * ar) * us;
    double x = std::fmax(std::abs(a.u_star - s_star) / us,
                         std::fmax(std::abs(a.sigma_star + p_star), std::abs(a.sigma_right() + p_star)) / ps_);
    if (a.left_star && a.right_star) {
      x = std::fmax(x, std::abs(a.left_star->rho - l.rho * (sl - l.u) / (sl - s_star)) / a.left_star->rho);
      x = std::fmax(x, std::abs(a.right_star->rho - r.rho * (sr - r.u) / (sr - s_star)) / a.right_star->rho);
      if (a.left_star->s != 0.0 || a.right_star->s != 0.0) x = std::numeric_limits<double>::infinity();
    }
    return {x / kEps, "u* " + fmt(a.u_star) + " (HLLC " + fmt(s_star) + "), sigma* " + fmt(a.sigma_star) + " (HLLC " +
                          fmt(-p_star) + ")"};
  });
}

// ---- exact-shock-only -----------------------------------------------------------------------------
bool shock_only(const exact::ExactSolution& x) {
  for (const auto& w : x.waves())
    if (exact::is_fan(w.kind)) return false;
  return true;
}
std::vector<RiemannProblem> gen_shock_only(std::uint64_t seed, std::size_t n) {
  // Collisions (any regime, 50 .. 1500 m/s) whose exact solution has no fan, plus the scenes'
  // named collisions: the piston, Wilkins, Cu on Al both ways, an overdriven Cu-on-Al impact.
  const Material& cu = builtin_material("copper");
  const Material& al = builtin_material("aluminium");
  std::vector<RiemannProblem> v{
      make(ProblemClass::impact, cu, {8930.0, 40.0, 1e5, 0.0}, cu, {8930.0, 0.0, 1e5, 0.0}),
      make(ProblemClass::impact, al, {2785.0, 800.0, 1e-6, 0.0}, al, {2785.0, 0.0, 1e-6, 0.0}),
      make(ProblemClass::impact, cu, {8930.0, 60.0, 1e-12, 0.0}, al, {2785.0, 0.0, 1e-12, 0.0}),
      make(ProblemClass::impact, al, {2785.0, 60.0, 1e-12, 0.0}, cu, {8930.0, 0.0, 1e-12, 0.0}),
      make(ProblemClass::impact, cu, {8930.0, 3000.0, 0.0, 0.0}, al, {2785.0, 0.0, 0.0, 0.0}),
  };
  Draw d(seed);
  for (std::size_t tries = 0; v.size() < n && tries < 20 * n; ++tries) {
    const Material& ml = d.metal();
    const Material& mr = d.metal();
    const double fl = std::floor(d.in(-1, 2)), fr = std::floor(d.in(-1, 2));  // -1, 0 or 1: yield, inside, yield
    RiemannProblem p = make(ProblemClass::impact, ml, solid(d, ml, -2e8, 1e9, fl == 0 ? d.in(-0.9, 0.9) : fl, d.in(50, 1500)), mr,
                            solid(d, mr, -2e8, 1e9, fr == 0 ? d.in(-0.9, 0.9) : fr, 0.0));
    try {
      if (shock_only(exact::solve_exact(p.left, p.right, p.left_material, p.right_material))) v.push_back(std::move(p));
    } catch (const PhysicsError&) {
    }
  }
  for (std::size_t k = 0; k < v.size(); ++k) v[k].id = "exact-shock-only/" + std::to_string(k);
  return v;
}
CheckResult eval_shock_only(const Check& c, std::span<const RiemannProblem> ps, std::span<const RiemannAnswer> as) {
  return for_each_answer(c, ps, as, kNothing, [](const RiemannProblem& p, const RiemannAnswer& a) -> Worst {
    const exact::ExactSolution x = exact::solve_exact(p.left, p.right, p.left_material, p.right_material);
    // u relative to the velocity jump (u* may be 0), sigma relative to |sigma*| (both sides).
    const double eu = std::abs(a.u_star - x.u_star) / (std::abs(p.left.u - p.right.u) + 1.0);
    const double d = std::fmax(std::abs(x.sigma_star), 1.0);
    const double es = std::fmax(std::abs(a.sigma_star - x.sigma_star), std::abs(a.sigma_right() - x.sigma_star)) / d;
    return {std::fmax(eu, es), "u* " + fmt(a.u_star) + " (exact " + fmt(x.u_star) + "), sigma* " + fmt(a.sigma_star) +
                                   " (exact " + fmt(x.sigma_star) + ")"};
  });
}

// The table. Bounds: "ulps" are multiples of DBL_EPSILON of the scale in the unit column.
constexpr Check kChecks[] = {
    {"fixed-point", "equal states on both sides give u* = u, sigma* = sigma and no plastic wave",
     "ulps of the velocity / stress scales", 16.0,
     "the HLLC-type formulas reduce to identities up to a few roundings of the scales (file comment)", 600,
     gen_fixed_point, eval_fixed_point},
    {"mirror-symmetry", "swapping the sides and negating velocities negates u*, swaps sigma*_l and sigma*_r and the plastic flags",
     "relative to the velocity / stress scales", 1e-12,
     "formulas are not written symmetrically; agreement to round-off, ~1e3 ulps through a yield state", 600, gen_mirror,
     eval_mirror, pose_pairs<mirror>},
    {"galilean-invariance", "adding U to both velocities adds U to u* and leaves sigma* unchanged",
     "relative to the velocity / stress scales", 1e-12,
     "u - c and u + c change by roundings of |u| + c; ~1e3 ulps through a yield state", 600, gen_galilean, eval_galilean,
     pose_pairs<shifted>},
    {"velocity-continuity", "both star states carry the contact velocity u*", "ulps of the velocity scale", 16.0,
     "the star velocity is the contact velocity by construction: at most a rounding", 600, gen_velocity, eval_velocity},
    {"stress-continuity",
     "the Cauchy stress is continuous at the contact: sigma*_l = sigma*_r, and s* - p* agrees on both star states",
     "ulps of |p*| + |s*| of the two star states", 4.0, "sigma = s - p is one rounding per side (paper eq. 3.18)", 600,
     gen_stress, eval_stress},
    {"wave-ordering", "the contact lies between the waves next to it: lambda_left < u* < lambda_right",
     "violation relative to the velocity scale", 16 * kEps, "an inequality, exact up to a rounding of the speeds", 600,
     gen_ordering, eval_ordering},
    {"rankine-hugoniot-mass", "across each wave next to the star region, rho*(lambda - u*) = rho~(lambda - u~) from the state ahead",
     "relative to the mass flux", 1e-12, "products of 1e10-sized terms; ~1e3 ulps through a yield state", 600, gen_rh,
     eval_rh_mass},
    {"rankine-hugoniot-momentum",
     "across each wave next to the star region, sigma*_K = sigma~ - rho~(lambda - u~)(u* - u~) from the state ahead",
     "relative to |sigma~| + |m (u* - u~)|", 1e-12, "products of 1e10-sized terms; ~1e3 ulps through a yield state", 600,
     gen_rh, eval_rh_momentum},
    {"star-eos", "each star state's e is the EOS inverse of its (rho, p): p(rho*, e*) = p*",
     "ulps of |A(rho*)| + |B(rho*) e*| + |p*|", 16.0, "p = A + B e rounds at a few ulps of its terms", 300, gen_eos, eval_eos},
    {"yield-surface", "every star deviator is on or inside its side's yield surface (zero in a fluid)",
     "excess over 2 Y0 / 3, relative", 0.0, "beyond the radial return's round-off band (1e-12 of 2Y0/3 + mu) is a violation",
     600, gen_yield, eval_yield},
    {"fluid-hllc", "for fluids (mu = Y0 = 0) the answer is Toro's HLLC with the paper's speed estimates",
     "ulps of the velocity / stress scales", 64.0, "the same operations in a different order", 450, gen_fluid, eval_fluid},
    {"exact-shock-only", "on problems whose exact solution has shocks only, (u*, sigma*) equal the exact solver's",
     "relative to the velocity jump + 1 m/s / to |sigma*|", 1e-10,
     "HLLC algebra with exact speeds is exact; measured <= 1e-13, and the exact solver's own tolerance is 1e-12", 60,
     gen_shock_only, eval_shock_only},
};

}  // namespace

namespace {
/// The velocity change a problem can drive: its velocity jump plus its stress jump over the smaller
/// impedance (an elastic problem with a GPa stress jump moves its contact by metres per second).
double velocity_jump(const RiemannProblem& p) {
  const double z = std::fmin(impedance(p.left_material, p.left), impedance(p.right_material, p.right));
  return std::fmax(std::abs(p.left.u - p.right.u) + std::abs(p.left.sigma() - p.right.sigma()) / z, 1e-3);
}
}  // namespace

std::string RiemannProblem::describe() const {
  return left_material.name + state_text(left) + " | " + right_material.name + state_text(right);
}

std::string CheckResult::message() const {
  std::string m = check + ": ";
  if (!applicable) return m + "not applicable (" + reason + ")" + (claimed ? " but claimed" : "");
  m += passed() ? "pass" : "FAIL";
  m += claimed ? " (claimed)" : " (not claimed)";
  m += ", " + std::to_string(problems) + " problems, worst " + fmt(worst) + " (bound " + fmt(bound) + ")";
  if (failures) m += ", " + std::to_string(failures) + " over the bound";
  if (!worst_problem.empty() && (failures || !passed())) m += "; worst at " + worst_problem + ": " + worst_detail;
  if (bad_answers) m += "; " + std::to_string(bad_answers) + " bad answer(s), first " + first_bad_answer;
  return m;
}

std::span<const Check> riemann_checks() noexcept { return kChecks; }

const Check& riemann_check(std::string_view name, const std::string& path) {
  for (const Check& c : kChecks)
    if (c.name == name) return c;
  throw InputError(path, "unknown check \"" + std::string(name) + "\"" + did_you_mean(name, kChecks, &Check::name) +
                             " (ep1d verify riemann --help lists them)");
}

std::vector<std::string> builtin_claims(RiemannSolverKind solver, WaveSpeeds ws) {
  // What each built-in solver satisfies, as measured by these checks and derived in MODEL.md
  // section 3 (the typed tests hold the table to the measurement both ways: every claim passes,
  // every check left out fails).
  std::vector<std::string> c{"fixed-point",   "mirror-symmetry",       "galilean-invariance",       "velocity-continuity",
                             "wave-ordering", "rankine-hugoniot-mass", "rankine-hugoniot-momentum", "star-eos",
                             "yield-surface"};
  const bool paper_family = ws == WaveSpeeds::paper || ws == WaveSpeeds::plastic_aware;
  switch (solver) {
    case RiemannSolverKind::mhllcep:
      c.push_back("stress-continuity");
      if (paper_family) c.push_back("fluid-hllc");
      if (ws == WaveSpeeds::exact_shock) c.push_back("exact-shock-only");
      break;
    case RiemannSolverKind::hllce:
      // p* continuous, so sigma* jumps where the sides clamp to different yield strengths; each
      // side's momentum relation holds (sigma*_K = sigma_K - A_K (u* - u_K), MODEL.md section 3 item 5).
      if (paper_family) c.push_back("fluid-hllc");
      break;
    case RiemannSolverKind::hll:
    case RiemannSolverKind::rusanov:
      // One state between the two waves (MODEL.md 3.5, 3.6): u* and sigma* keep each side's momentum
      // jump, but the star state is the fan's average, one density for both sides, so neither the mass
      // jump across each wave nor the stress of each side's star state (its EOS at that density)
      // holds; and without a plastic wave they are not exact on elastic-plastic shocks.
      std::erase(c, std::string("rankine-hugoniot-mass"));
      break;
    case RiemannSolverKind::exact:
      // Its waves are fans as well as shocks (no jump relation across a fan), and it is exact to its
      // root tolerance (exact::Tolerances, 1e-12 relative), not to round-off: equal states and the
      // two star states' stresses agree to ~50 and ~300 ulps, which the round-off checks reject.
      c = {"mirror-symmetry", "galilean-invariance", "velocity-continuity", "wave-ordering", "star-eos",
           "yield-surface", "exact-shock-only"};
      break;
  }
  return c;
}

std::vector<SolverConfig> league_builtins() {
  std::vector<SolverConfig> v;
  for (const auto& c : choices(RiemannSolverKind{})) v.push_back({c.value, WaveSpeeds::paper});
  for (const auto& w : choices(WaveSpeeds{}))
    if (w.value != WaveSpeeds::paper) v.push_back({RiemannSolverKind::mhllcep, w.value});
  return v;
}

bool RiemannCard::broken() const noexcept {
  return std::any_of(checks.begin(), checks.end(), [](const CheckResult& r) { return r.broken(); });
}

namespace {
double timed_solve(RiemannSubject& s, std::span<const RiemannProblem> ps, std::vector<RiemannAnswer>& out) {
  const auto t0 = std::chrono::steady_clock::now();
  out = s.solve(ps);
  if (out.size() != ps.size())
    throw std::logic_error("a Riemann subject returned " + std::to_string(out.size()) + " answers for " +
                           std::to_string(ps.size()) + " problems");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

CheckResult run_check(const Check& check, RiemannSubject& subject, std::uint64_t seed, std::size_t problems, bool claimed) {
  const std::vector<RiemannProblem> ps = check.generate(seed, problems);
  const std::vector<RiemannProblem> posed = check.pose ? check.pose(ps) : identity_pose(ps);
  std::vector<RiemannAnswer> answers;
  (void)timed_solve(subject, posed, answers);
  CheckResult r = check.evaluate(check, ps, answers);
  r.claimed = claimed;
  return r;
}

std::vector<RiemannProblem> class_problems(ProblemClass c, std::uint64_t seed, std::size_t n) {
  Draw d(seed);
  std::vector<RiemannProblem> v;
  v.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    v.push_back(draw_problem(c, d));
    v.back().id = "accuracy/" + std::string(name_of(c)) + "/" + std::to_string(k);
  }
  return v;
}

RiemannCard verify_riemann(RiemannSubject& subject, const VerifyOptions& o) {
  RiemannCard card;
  card.solver = subject.name();
  card.options = o;
  for (const std::string& name : o.claims) (void)riemann_check(name, "claims");
  for (const std::string& name : o.checks) (void)riemann_check(name, "checks");
  double seconds = 0.0;
  std::size_t answered = 0;
  std::uint64_t k = 0;
  for (const Check& c : kChecks) {
    ++k;
    if (!o.checks.empty() && std::find(o.checks.begin(), o.checks.end(), c.name) == o.checks.end()) continue;
    const bool claimed = std::find(o.claims.begin(), o.claims.end(), c.name) != o.claims.end();
    const std::size_t n = std::max<std::size_t>(1, std::size_t(std::llround(double(c.default_problems) * o.problems_scale)));
    const std::vector<RiemannProblem> ps = c.generate(o.seed + 1000 * k, n);
    const std::vector<RiemannProblem> posed = c.pose ? c.pose(ps) : identity_pose(ps);
    std::vector<RiemannAnswer> answers;
    seconds += timed_solve(subject, posed, answers);
    answered += posed.size();
    CheckResult r = c.evaluate(c, ps, answers);
    r.claimed = claimed;
    card.checks.push_back(std::move(r));
  }
  // Accuracy against the exact solver, by class, and the impacts again by closing speed.
  struct Sample {
    double u, sigma;
    std::string problem;
  };
  const auto row = [](std::string label, ProblemClass pc, std::size_t posed, std::size_t bad, std::vector<Sample> v) {
    ClassAccuracy acc;
    acc.label = std::move(label);
    acc.problem_class = pc;
    acc.problems = posed;
    acc.bad_answers = bad;
    acc.compared = v.size();
    if (v.empty()) return acc;
    const auto median = [&](double Sample::*f) {
      std::vector<double> x;
      for (const auto& s : v) x.push_back(s.*f);
      std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(x.size() / 2), x.end());
      return x[x.size() / 2];
    };
    acc.u_median = median(&Sample::u);
    acc.sigma_median = median(&Sample::sigma);
    for (const auto& s : v) {
      acc.u_max = std::fmax(acc.u_max, s.u);
      if (s.sigma >= acc.sigma_max) {
        acc.sigma_max = s.sigma;
        acc.worst_problem = s.problem;
      }
    }
    return acc;
  };
  constexpr double kSpeedBins[] = {50.0, 300.0, 800.0, 1500.0};  // the impact class's closing speeds, m/s
  std::uint64_t ci = 0;
  for (ProblemClass pc : kAllClasses) {
    const std::vector<RiemannProblem> ps = class_problems(pc, o.seed + 77 + 1000 * ++ci, o.accuracy_problems);
    std::vector<RiemannAnswer> answers;
    seconds += timed_solve(subject, ps, answers);
    answered += ps.size();
    std::vector<Sample> all;
    std::vector<std::vector<Sample>> bins(std::size(kSpeedBins) - 1);
    std::vector<std::size_t> posed_in(bins.size()), bad_in(bins.size());
    std::size_t bad = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const RiemannProblem& p = ps[i];
      std::size_t bin = 0;
      while (bin + 1 < bins.size() && p.left.u - p.right.u >= kSpeedBins[bin + 1]) ++bin;
      ++posed_in[bin];
      if (!answers[i].ok()) {
        ++bad;
        ++bad_in[bin];
        continue;
      }
      try {
        const exact::ExactSolution x = exact::solve_exact(p.left, p.right, p.left_material, p.right_material);
        const double du = std::abs(answers[i].u_star - x.u_star) / velocity_jump(p);
        const double scale = std::fmax(std::abs(x.sigma_star), std::abs(p.left.sigma() - p.right.sigma()) + 1.0);
        const double ds = std::fmax(std::abs(answers[i].sigma_star - x.sigma_star), std::abs(answers[i].sigma_right() - x.sigma_star)) / scale;
        all.push_back({du, ds, p.id + " (" + p.describe() + ")"});
        bins[bin].push_back(all.back());
      } catch (const PhysicsError&) {
        // no exact reference (cavitation): not compared
      }
    }
    card.accuracy.push_back(row(std::string(name_of(pc)), pc, ps.size(), bad, all));
    if (pc == ProblemClass::impact)
      for (std::size_t b = 0; b < bins.size(); ++b)
        card.accuracy.push_back(row("impact " + std::to_string(int(kSpeedBins[b])) + "–" + std::to_string(int(kSpeedBins[b + 1])) + " m/s",
                                    pc, posed_in[b], bad_in[b], bins[b]));
  }
  card.seconds_per_problem = answered ? seconds / double(answered) : 0.0;
  return card;
}

}  // namespace ep1d::harness
