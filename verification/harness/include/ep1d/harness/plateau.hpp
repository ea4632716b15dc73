// ep1d/harness/plateau.hpp — plateau metrics: the error of a run in every constant state of the
// exact solution of a Riemann-type scene, and the yield check behind plastic waves.
//
// Why. An L1 norm over the domain hardly moves when a plateau a few cells wide converges to the
// wrong state (an elastic precursor of the wrong amplitude, a plastic zone unloaded inside the
// yield surface). The plateau metrics measure each constant state on its own, so a figure that does
// not fall with N is seen as such.
//
// Regions. The exact solution (exact/exact.hpp) is a sequence of waves in x/t; between two
// consecutive waves (a jump, a fan's head or tail, the contact) the state is constant. Each such
// gap, and the undisturbed states outside the outermost waves (bounded by the ends of the material),
// is a region. Its measuring window is its interior less a margin at each side of
// max(kPlateauMinMarginCells cells, kPlateauMarginFraction of the region's width): a fixed fraction
// of the width, so that the smeared tails of the bounding waves (a fixed number of cells for a
// captured shock, a growing number for a contact) leave the window as N grows, and what remains is
// the state the scheme converges to. A window with fewer than kPlateauMinCells cell centres is not
// measured at that resolution.
//
// Errors (maximum over the window's cells; each a relative figure):
//   u      |u - u_ex| / U,        U = the spread of u over the exact states (1 m/s if they all agree)
//   sigma  |sigma - sigma_ex| / S, S = the largest |sigma| over the exact states (1 Pa if all zero)
//   rho    |rho - rho_ex| / rho_ex
//   s_xx   |s - s_ex| / (2 Y0 / 3) of the region's material when it can yield, else / S
//   yield  behind a plastic wave (|s_ex| = 2 Y0 / 3, paper (2.9)): max (1 - |s| / (2 Y0 / 3)), the
//          unloading inside the yield surface; absent elsewhere.
//
// The same s_xx error as a strain. Along a particle path s changes by -(4/3) mu d ln rho (3.26), so
// an s_xx error (or yield deficit) of k in units of 2 Y0 / 3 is the deviator of a density change of
// k * Y0 / (2 mu) relative, the region's yield_strain. Metals have Y0 / (2 mu) ~ 1e-3, so an s_xx
// error a thousand times the rho error is what a density change at the rho error's size leaves
// behind; PlateauError::worst_as_strain reads s_xx that way, for comparison with the other fields
// (a measurement, not a criterion: the families' criteria read s_xx in stress).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ep1d/harness/reference.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::harness {

inline constexpr double kPlateauMarginFraction = 0.2;  ///< of the region's width, each side
inline constexpr std::size_t kPlateauMinMarginCells = 3;
inline constexpr std::size_t kPlateauMinCells = 3;

/// One constant state of an exact solution.
struct PlateauRegion {
  std::size_t index = 0;            ///< 0.. in x order
  std::string left, right;          ///< what bounds it: a wave kind ("plastic-shock", "contact", ...) or "end"
  double xi_lo = 0.0, xi_hi = 0.0;  ///< the bounding waves' edges in (x - x_event)/t (+-inf at an end)
  ThermoState state;                ///< the exact state
  exact::Side side = exact::Side::left;  ///< which side of the contact (or boundary)
  double s_yield = 0.0;             ///< 2 Y0 / 3 of its material (0 if it cannot yield)
  double yield_strain = 0.0;        ///< Y0 / (2 mu): the strain of s_yield (3.26); 0 if it cannot yield
  bool plastic = false;             ///< |s| = 2 Y0 / 3: behind a plastic wave
};

/// The scales that make the errors relative (see the file comment).
struct PlateauScales {
  double u = 1.0;
  double sigma = 1.0;
};

struct PlateauError {
  std::size_t cells = 0;  ///< cells in the window (0: not measured at this resolution)
  double u = 0.0, sigma = 0.0, rho = 0.0, s_xx = 0.0;
  std::optional<double> yield_deficit;  ///< plastic regions only
  /// The largest of the four relative errors, and which field it is.
  [[nodiscard]] double worst() const noexcept;
  [[nodiscard]] Field worst_field() const noexcept;
  /// worst() with s_xx read as the strain of its error (s_xx * yield_strain, see the file comment)
  /// when the region's material can yield (yield_strain > 0), else worst().
  [[nodiscard]] double worst_as_strain(double yield_strain) const noexcept;
};

/// Every constant state of the exact solution, in x order, with the scales of its errors.
[[nodiscard]] std::vector<PlateauRegion> plateau_regions(const ExactReference& ref);
[[nodiscard]] PlateauScales plateau_scales(const std::vector<PlateauRegion>& regions);

/// The run's errors in one region at time t (cell centres of `run` are Eulerian positions at t).
[[nodiscard]] PlateauError measure_plateau(const PlateauRegion& region, const PlateauScales& scales,
                                           const ExactReference& ref, const Profile& run, double t);

/// A region and its errors over a ladder of resolutions (coarse to fine).
struct PlateauStudy {
  PlateauRegion region;
  std::vector<PlateauError> levels;
  /// The worst error falls with N at the fine end: the finest measured level is below the one before
  /// it and below the coarsest measured level (an error at round-off, <= kPlateauRoundOff, counts as
  /// converged; at least two measured levels are needed).
  [[nodiscard]] bool falling() const;
};
/// Relative plateau errors at or below this count as converged: four orders below the criterion
/// (1e-4), and above the floor the runs reach in undisturbed states (1e-9 of the velocity scale: the
/// WENO noise floor, 1e-10 of a field's scale, and the exact solver's root tolerance).
inline constexpr double kPlateauRoundOff = 1e-8;

[[nodiscard]] io::OrderedJson to_json(const PlateauStudy& p);
/// One Markdown table of every region's errors at every level.
[[nodiscard]] std::string plateau_markdown(const std::vector<PlateauStudy>& plateaus, const std::vector<std::size_t>& cells);

}  // namespace ep1d::harness
