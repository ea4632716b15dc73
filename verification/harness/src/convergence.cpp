#include "ep1d/harness/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ep1d/core/error.hpp"

namespace ep1d::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require_same_size(std::size_t a, std::size_t b, const char* what) {
  if (a != b) throw InputError(what, "arrays differ in length (" + std::to_string(a) + " vs " + std::to_string(b) + ")");
}

}  // namespace

Norms error_norms(std::span<const double> q, std::span<const double> q_ref, std::span<const double> w) {
  require_same_size(q.size(), q_ref.size(), "reference");
  require_same_size(q.size(), w.size(), "weights");
  Norms n;
  double l2 = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double e = std::abs(q[i] - q_ref[i]);
    n.L1 += e * w[i];
    l2 += e * e * w[i];
    n.Linf = std::max(n.Linf, e);
  }
  n.L2 = std::sqrt(l2);
  return n;
}

Norms reference_norms(std::span<const double> q_ref, std::span<const double> w) {
  const std::vector<double> zero(q_ref.size(), 0.0);
  return error_norms(q_ref, zero, w);
}

Norms relative(const Norms& e, const Norms& r) {
  const auto div = [](double a, double b) { return b > 0.0 ? a / b : a; };
  return {div(e.L1, r.L1), div(e.L2, r.L2), div(e.Linf, r.Linf)};
}

double observed_order(double e_coarse, double e_fine, double h_coarse, double h_fine) {
  if (!(e_coarse > 0.0) || !(e_fine > 0.0)) return kNaN;
  return std::log(e_coarse / e_fine) / std::log(h_coarse / h_fine);
}

std::vector<double> pairwise_orders(std::span<const double> errors, std::span<const double> h) {
  require_same_size(errors.size(), h.size(), "h");
  std::vector<double> p;
  for (std::size_t i = 1; i < errors.size(); ++i) p.push_back(observed_order(errors[i - 1], errors[i], h[i - 1], h[i]));
  return p;
}

PowerFit fit_power_law(std::span<const double> errors, std::span<const double> h) {
  require_same_size(errors.size(), h.size(), "h");
  // Ordinary least squares on (x, y) = (ln h, ln E) over the positive errors.
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (!(errors[i] > 0.0)) continue;
    const double x = std::log(h[i]), y = std::log(errors[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y; syy += y * y;
    ++n;
  }
  PowerFit f;
  if (n < 2) return {kNaN, kNaN, kNaN};
  const double dn = static_cast<double>(n);
  const double cov = sxy - sx * sy / dn, varx = sxx - sx * sx / dn, vary = syy - sy * sy / dn;
  f.order = cov / varx;
  f.constant = std::exp((sy - f.order * sx) / dn);
  f.r_squared = vary > 0.0 ? (cov * cov) / (varx * vary) : 1.0;
  return f;
}

Richardson richardson(double phi1, double phi2, double phi3, double h1, double h2, double h3) {
  Richardson out;
  const double r21 = h2 / h1, r32 = h3 / h2;
  const double e21 = phi2 - phi1, e32 = phi3 - phi2;
  if (e21 == 0.0 && e32 == 0.0) {
    out.kind = ConvergenceKind::converged;
    out.order = kNaN;
    out.extrapolated = phi1;
    return out;
  }
  const double ratio = e21 / e32;
  if (ratio < 0.0 || e32 == 0.0) {
    out.kind = ConvergenceKind::oscillatory;
  } else if (ratio >= 1.0) {
    out.kind = ConvergenceKind::divergent;
  } else {
    out.kind = ConvergenceKind::monotone;
  }
  if (out.kind != ConvergenceKind::monotone) {
    out.order = kNaN;
    out.extrapolated = kNaN;
    out.gci_fine = kNaN;
    return out;
  }
  // Celik eqs. 3-5: p = |ln|e32/e21| + q(p)| / ln r21, q(p) = ln((r21^p - s)/(r32^p - s)), s = sign(e32/e21).
  const double s = 1.0;  // monotone: e32/e21 > 0
  double p = std::abs(std::log(std::abs(e32 / e21))) / std::log(r21);
  constexpr int kMaxIter = 200;
  constexpr double kTol = 1e-14;
  int it = 0;
  for (; it < kMaxIter; ++it) {
    const double q = std::log((std::pow(r21, p) - s) / (std::pow(r32, p) - s));
    const double next = std::abs(std::log(std::abs(e32 / e21)) + q) / std::log(r21);
    const bool done = std::abs(next - p) <= kTol * std::max(1.0, std::abs(next));
    p = next;
    if (done) break;
  }
  out.order = p;
  out.iterations = it + 1;
  const double r21p = std::pow(r21, p);
  out.extrapolated = (r21p * phi1 - phi2) / (r21p - 1.0);  // Celik eq. 6
  const double ea21 = std::abs((phi1 - phi2) / phi1);      // Celik eq. 7
  out.gci_fine = 1.25 * ea21 / (r21p - 1.0);                // Celik eq. 9
  return out;
}

}  // namespace ep1d::harness
