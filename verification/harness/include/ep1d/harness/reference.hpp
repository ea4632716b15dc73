// ep1d/harness/reference.hpp — reference solutions on a run's cells: the exact solution of a
// Riemann-type scene, and a fine mesh of the same scheme projected in the mass coordinate.
//
// Exact reference. A scene is Riemann-type when exactly one "event" starts a wave system: an
// interface between layers whose states or materials differ (a Riemann problem), a piston or wall
// moving relative to the adjacent state (the imposed-velocity half problem), or a free boundary
// next to a stressed state (|sigma| > 1 Pa: the free-surface half problem). Every other boundary
// must stay quiet until t_end, and the waves must not reach the ends of the material by t_end
// (checked: Wilkins to 5 us is not Riemann-type, Wilkins to 0.5 us is). The exact solution is
// sampled at the Eulerian cell centres at t: xi = (x - x_event) / t.
//
// Fine-mesh reference. The Lagrangian mass coordinate m(x) = integral of rho dx is the natural
// frame: each coarse cell owns a mass interval [m_a, m_b], and the fine cells overlapping it (with
// partial overlaps weighted by the overlapping mass) give its reference value: rho = total mass /
// total volume (so the projection conserves mass), u, p, s_xx, sigma mass-weighted means (u is then
// the conservative momentum average). MODEL.md section 2 item 9: "coarse cells compared with the
// mass-weighted average of the fine cells they contain". A fine cell cut by a coarse-cell face
// (non-integer refinement ratios) contributes the integral of the average-preserving parabola
// through it and its two neighbours of the same material (specific volume for rho), so the
// projection stays third-order accurate; with integer ratios no cell is cut and the projection
// is the plain mass-weighted average.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/core/registry.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::harness {

enum class Field { rho, u, p, s_xx, sigma };
inline constexpr std::array<Choice<Field>, 5> kFields{{
    {"rho", Field::rho, "density"},
    {"u", Field::u, "velocity"},
    {"p", Field::p, "pressure"},
    {"s_xx", Field::s_xx, "deviatoric stress"},
    {"sigma", Field::sigma, "Cauchy stress -p + s_xx"},
}};
constexpr std::span<const Choice<Field>> choices(Field) noexcept { return kFields; }
constexpr std::string_view choice_kind(Field) noexcept { return "field"; }

/// One T per field, indexed by Field; `value` is in kFields' order.
template <class T>
struct ByField {
  std::array<T, kFields.size()> value{};
  [[nodiscard]] const T& operator[](Field f) const noexcept { return value[static_cast<std::size_t>(f)]; }
  [[nodiscard]] T& operator[](Field f) noexcept { return value[static_cast<std::size_t>(f)]; }
  [[nodiscard]] auto begin() noexcept { return value.begin(); }
  [[nodiscard]] auto end() noexcept { return value.end(); }
  [[nodiscard]] auto begin() const noexcept { return value.begin(); }
  [[nodiscard]] auto end() const noexcept { return value.end(); }
};

/// One number per field (an L1 error, an order), indexed by Field as Profile's columns are.
using PerField = ByField<double>;

/// Cell profiles of one solution: per-cell fields plus what the projection needs.
struct Profile {
  std::vector<double> x, dx, mass;
  std::vector<std::uint32_t> material;  ///< per cell (stencils of the projection stay in one material)
  ByField<std::vector<double>> field;
  [[nodiscard]] const std::vector<double>& operator[](Field f) const { return field[f]; }
  [[nodiscard]] std::vector<double>& operator[](Field f) { return field[f]; }
  [[nodiscard]] std::size_t cells() const noexcept { return x.size(); }
};

[[nodiscard]] Profile profile_of(const scheme::RunResult& r);
/// From an `ep1d run` output document (cells.x, dx, rho, u, p, s_xx [, sigma, material]; sigma
/// defaults to s_xx - p, material to one; arrays of one length, finite); mass = rho dx.
[[nodiscard]] Profile profile_of(const io::Json& run_output, const std::string& what);

/// The wave system of a Riemann-type scene.
struct ExactReference {
  exact::ExactSolution solution;
  double x_event = 0.0;  ///< where the waves start
  std::string event;     ///< "interface between layers 0 and 1", "piston (left)", ...
};

/// Throws InputError("scene", ...) when the scene is not Riemann-type (see the file comment).
[[nodiscard]] ExactReference exact_reference(const scheme::Scene& scene);

/// The exact solution at the cell centres x at time t (dx and mass copied from the run).
[[nodiscard]] Profile sample_exact(const ExactReference& ref, const Profile& run, double t);

/// The exact solution on the scene's own Lagrangian mesh at t: the cells keep their initial
/// masses, and their faces are where the exact density accumulates those masses (integrating rho
/// from the left end, which moves with the exact velocity there). Values are exact cell averages
/// (rho = m / dx; u, p, sigma, e mass-weighted; s_xx volume-weighted, as the scheme's cell value of
/// s is its volume average) of the piecewise-constant wave pattern; a fan
/// is cut into 64 uniform sub-intervals in xi, each at its midpoint state (second order in the
/// sub-interval, ~1e-4 of the fan's jump; none of the paper's Riemann scenes has a fan by t_end).
struct ExactOnMesh {
  Profile cells;
  std::vector<double> e;             ///< specific internal energy per cell
  std::vector<double> node_x, node_u;
};
[[nodiscard]] ExactOnMesh exact_on_mesh(const ExactReference& ref, const scheme::Scene& scene, double t);

/// L1 errors of a run of `scene` in every field against the exact cell averages on the run's own
/// masses (exact_on_mesh at the run's t): sum_i |q_i - qbar_i| dx_i, dx_i the run's widths. Where a discontinuity cuts a cell the cell is compared with its exact average,
/// not with the exact value at its centre (the L1 of the scene cards' exact_bounds); this is the
/// measure of the authors' tables (scene_card.hpp, AuthorsTable).
[[nodiscard]] PerField l1_against_exact_averages(const scheme::RunResult& run, const scheme::Scene& scene);

/// Projection of a fine profile onto the coarse profile's cells in the mass coordinate (s_xx weighted
/// by volume, the other fields by mass; rho = mass / volume).
[[nodiscard]] Profile project_in_mass(const Profile& fine, const Profile& coarse);

}  // namespace ep1d::harness
