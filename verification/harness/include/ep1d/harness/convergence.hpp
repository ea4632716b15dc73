// ep1d/harness/convergence.hpp — the order-of-accuracy engine: error norms, observed orders,
// least-squares fits, Richardson extrapolation and Roache's grid convergence index.
//
// References: P. J. Roache, "Verification and Validation in Computational Science and
// Engineering" (1998), ch. 5 (GCI, safety factor 1.25 for three grids); I. B. Celik et al.,
// "Procedure for estimation and reporting of uncertainty due to discretization in CFD
// applications", J. Fluids Eng. 130 (2008) 078001 (eqs. 1-10: the observed order for
// non-constant refinement ratios by fixed-point iteration, the extrapolated value, GCI_fine,
// and the sign of the convergence ratio). MODEL.md section 2 item 9 (Table 5.1 normalisation).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "ep1d/core/registry.hpp"

namespace ep1d::harness {

/// Norms of e = q - q_ref over cells with weights w (cell sizes dx, or 1 for plain means).
struct Norms {
  double L1 = 0.0;    ///< sum |e| w
  double L2 = 0.0;    ///< sqrt(sum e^2 w)
  double Linf = 0.0;  ///< max |e|
};

/// Absolute norms of q - q_ref with weights w.
[[nodiscard]] Norms error_norms(std::span<const double> q, std::span<const double> q_ref, std::span<const double> w);
/// Norms of q_ref itself with the same weights (the denominators of the relative norms).
[[nodiscard]] Norms reference_norms(std::span<const double> q_ref, std::span<const double> w);
/// Relative norms |e| / |ref| per norm; a zero reference norm gives the absolute norm.
[[nodiscard]] Norms relative(const Norms& error, const Norms& reference);

/// Observed order between two grids: p = ln(E_coarse / E_fine) / ln(h_coarse / h_fine), any ratio.
[[nodiscard]] double observed_order(double e_coarse, double e_fine, double h_coarse, double h_fine);
/// Pairwise orders of a sequence ordered coarse to fine (result has size n - 1).
[[nodiscard]] std::vector<double> pairwise_orders(std::span<const double> errors, std::span<const double> h);

/// Least-squares fit ln E = ln C + p ln h.
struct PowerFit {
  double order = 0.0;      ///< p
  double constant = 0.0;   ///< C
  double r_squared = 0.0;  ///< coefficient of determination of the log-log fit
};
[[nodiscard]] PowerFit fit_power_law(std::span<const double> errors, std::span<const double> h);

/// How three solutions approach the limit (Celik 2008: the sign and size of e21/e32).
enum class ConvergenceKind { monotone, oscillatory, divergent, converged };
inline constexpr std::array<Choice<ConvergenceKind>, 4> kConvergenceKinds{{
    {"monotone", ConvergenceKind::monotone, "0 < e21/e32 < 1"},
    {"oscillatory", ConvergenceKind::oscillatory, "e21/e32 < 0"},
    {"divergent", ConvergenceKind::divergent, "e21/e32 > 1"},
    {"converged", ConvergenceKind::converged, "e21 = e32 = 0 (grid-independent to round-off)"},
}};
constexpr std::span<const Choice<ConvergenceKind>> choices(ConvergenceKind) noexcept { return kConvergenceKinds; }
constexpr std::string_view choice_kind(ConvergenceKind) noexcept { return "convergence kind"; }

/// Richardson extrapolation and the GCI from three solutions of a scalar quantity phi on grids
/// h1 < h2 < h3 (fine to coarse), any refinement ratios.
struct Richardson {
  ConvergenceKind kind = ConvergenceKind::monotone;
  double order = 0.0;         ///< observed order p (Celik eq. 3-5); NaN when not monotone
  double extrapolated = 0.0;  ///< phi_ext^21 (Celik eq. 6)
  double gci_fine = 0.0;      ///< GCI^21_fine = 1.25 |e_a^21| / (r21^p - 1) (Celik eq. 9), relative
  int iterations = 0;         ///< fixed-point iterations used for p
};
[[nodiscard]] Richardson richardson(double phi1, double phi2, double phi3, double h1, double h2, double h3);

}  // namespace ep1d::harness
