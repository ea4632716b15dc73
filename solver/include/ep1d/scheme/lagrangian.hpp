// ep1d/scheme/lagrangian.hpp — the cell-centred Lagrangian scheme: the spatial operator L and the
// time integrators.
//
// References: the paper, section 4: (4.2) nodes move with u*; (4.4)-(4.5) the semi-discrete
// finite-volume form with the Lagrangian flux F = (0, -sigma*, -sigma* u*) (MODEL.md section 1);
// (4.7)-(4.8) characteristic reconstruction (scheme/reconstruction.hpp); (4.15) the deviator rate
// ds/dt = (4/3) mu (u*_{i+1/2} - u*_{i-1/2}) / dx_i; (4.16)-(4.18) ghost cells at material
// interfaces; (4.19)-(4.21) the Shu-Osher SSPRK3 (TVD-RK3) stages with the indices of MODEL.md
// item 4, nodes advanced with the same weights and the radial return (3.40) after every stage.
// MODEL.md section 7 (time step from min_i dx_i / c_i; no allocation in the step loop).
//
// Named choices (core/options.hpp): Riemann solver and wave speeds; reconstruction first-order /
// weno3 with weights js / z / liu / liu-relative / z4 / z-squared / z-hybrid in characteristic,
// characteristic-s or primitive variables, on uniform-mesh or cell-width coefficients; time ssprk3 /
// euler; stress update rate (4.15) / average-rate ((4.15) with the volume average's covariance term).
// Boundaries (scene.hpp): periodic, piston, wall, free, transmissive.
//
// Choices the paper leaves open, made here (each documented where it is implemented):
// - Boundary ghost cells for the reconstruction: wall and piston mirror the cell (u' = 2 u_b - u;
//   rho, p, s equal); free and transmissive copy it (one rule table for ghost and node:
//   boundary_rule in src/scheme/boundaries.hpp).
// - Piston and wall nodes: u* = u_b; sigma* from the Riemann problem between the face state and
//   its mirror. Transmissive nodes: u* and sigma* from the problem between the face state and its
//   copy. Free nodes: sigma* = 0; u* from the one-sided problem solved with MHLLCEP's own
//   linearisation (an elastic precursor to the yield state when the release yields, then one
//   HLLC wave to sigma = 0): free_surface_velocity below.
// - A node whose face states give no finite u*, sigma* is solved again from the cell averages
//   (first order there, this stage); when those fail too the run stops (PhysicsError).
// - A reconstructed face state with rho <= 0 or a non-finite value falls back to the cell average
//   for that cell (first order there); a reconstructed |s| beyond 2 Y0 / 3 is returned to the yield
//   surface (3.40) before the Riemann solver sees it.
// - HLLCE's sigma* may jump at a contact (MODEL.md section 3 item 4): each cell takes the stress on
//   its own side of the contact, so HLLCE conserves momentum only where sigma*_l = sigma*_r.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/state.hpp"
#include "ep1d/riemann/mhllcep.hpp"
#include "ep1d/riemann/wave_speeds.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::scheme {

/// The SSPRK3 tableau in Shu-Osher form, U^(k) = a_k U^(0) + b_k (U^(k-1) + dt L(U^(k-1)))
/// (4.19)-(4.21); forward Euler is its first stage alone.
struct ShuOsherStage {
  double a, b;
};
inline constexpr ShuOsherStage kSsprk3[3] = {{0.0, 1.0}, {0.75, 0.25}, {1.0 / 3.0, 2.0 / 3.0}};
inline constexpr ShuOsherStage kEuler[1] = {{0.0, 1.0}};
static_assert(kSsprk3[0].a + kSsprk3[0].b == 1.0 && kSsprk3[1].a + kSsprk3[1].b == 1.0 &&
                  kSsprk3[2].a + kSsprk3[2].b == 1.0 && kEuler[0].a + kEuler[0].b == 1.0,
              "stage_value relies on a + b = 1");

/// One stage of one value, a U^(0) + b (U + inc) with inc = dt L(U), evaluated as
/// U^(0) + b ((U - U^(0)) + inc) (the same, since a + b = 1): a value whose increments are zero
/// keeps U^(0) bit for bit. The two-product form rounds a U^(0) + b U^(0) to within an ulp of
/// U^(0), and for a node position an ulp of x is ulp(x)/dx of a cell's width, a density change
/// that grows with N; a state at rest then fills with pressure noise it cannot have.
[[nodiscard]] constexpr double stage_value(ShuOsherStage st, double u0, double u, double inc) noexcept {
  return u0 + st.b * ((u - u0) + inc);
}

/// Node velocity of a free surface (sigma* = 0) on the LEFT of a cell whose face state is w (the
/// one-sided Riemann problem; mirror u -> -u for a free surface on the right).
/// Step 1: one elastic wave u + c, sigma* = sigma - rho c (u* - u) = 0 (the HLLC momentum relation).
/// Step 2: when the elastic path to that u* crosses the yield surface from inside, an elastic
/// precursor to the yield state (3.45)-(3.60) first, then the same relation from the yield state
/// with the corrector's speed (3.85). Exact for a release that is a single elastic shock-like
/// wave; for a rarefaction it is MHLLCEP's approximation (MODEL.md 2.7).
template <LinearEos E>
[[nodiscard]] inline double free_surface_velocity(const Medium<E>& m, const State& w, WaveSpeeds strategy) noexcept {
  const double c = signal_speed(m, w, strategy);
  const double u_hat = w.u + w.sigma() / (w.rho * c);
  if (!m.strength || at_yield(m, w.s)) return u_hat;
  const double lambda = w.u + c;
  const double rho_hat = mhllcep_detail::star_density(w, lambda, u_hat);
  const double s_hat = elastic_deviator(w.s, w.rho, rho_hat, m.mu);
  if (std::abs(s_hat) < m.s_yield()) return u_hat;
  const auto y = mhllcep_detail::yield_state(m, w, internal_energy(m.eos, w.rho, w.p), rho_hat > w.rho, +1.0);
  const bool plastic_c = strategy == WaveSpeeds::plastic_aware;
  const double c_y = std::sqrt(plastic_c ? plastic_sound_speed2(m, y.w) : elastic_sound_speed2(m, y.w));
  return y.w.u + y.w.sigma() / (y.w.rho * c_y);
}

/// Integrated totals: mass, momentum, energy (sums over cells), per unit area.
struct Totals {
  double mass = 0.0, momentum = 0.0, energy = 0.0;
};

/// Time integrals of what the boundaries put in: momentum (the impulse, sigma*_right - sigma*_left)
/// and energy (the work, (sigma* u*)_right - (sigma* u*)_left), advanced with the same Shu-Osher
/// weights as the cells, so that total(t) - total(0) - boundary_work is round-off.
struct BoundaryWork {
  double momentum = 0.0, energy = 0.0;
};

/// The scheme on one mesh: owns the state and every work array (allocated once; step() allocates
/// nothing). Not copyable on purpose (large); movable.
class LagrangianScheme {
 public:
  LagrangianScheme(std::vector<Material> materials, Mesh mesh, Boundary left, Boundary right, const Options& options);
  LagrangianScheme(const Scene& scene, const Options& options);

  /// dt = cfl min_i dx_i / c_i (elastic c, (3.5)). Throws PhysicsError naming the cell when a cell
  /// has blown up (rho <= 0, dx <= 0, c^2 <= 0 or a NaN); `step_index` and `t` go into the message.
  [[nodiscard]] double stable_dt(std::size_t step_index, double t) const;
  /// One time step of length dt with the configured integrator.
  void step(double dt);
  /// Evaluates the node Riemann problems at the current state (fills node_velocity()); no update.
  void evaluate_nodes();

  [[nodiscard]] const Mesh& mesh() const noexcept { return mesh_; }
  [[nodiscard]] Mesh& mesh() noexcept { return mesh_; }
  [[nodiscard]] const std::vector<Material>& materials() const noexcept { return materials_; }
  [[nodiscard]] const Options& options() const noexcept { return options_; }
  [[nodiscard]] Totals totals() const noexcept;
  [[nodiscard]] const BoundaryWork& boundary_work() const noexcept { return work_; }
  /// u* at every node from the last operator evaluation.
  [[nodiscard]] const std::vector<double>& node_velocity() const noexcept { return u_star_; }
  /// sigma* at every node from the last operator evaluation, on the left / right side of the node
  /// (the stress the cell on that side takes; equal for MHLLCEP, HLLCE's may differ at a contact).
  [[nodiscard]] const std::vector<double>& node_sigma_left() const noexcept { return sigma_left_; }
  [[nodiscard]] const std::vector<double>& node_sigma_right() const noexcept { return sigma_right_; }

  /// Primitive state of cell i (own EOS).
  [[nodiscard]] State cell_state(std::size_t i) const;
  [[nodiscard]] double cell_internal_energy(std::size_t i) const noexcept;

  /// Lends the members to the sweeps as views (lagrangian.cpp; the sweeps: src/scheme/*.hpp).
  struct Impl;

 private:
  std::vector<Material> materials_;
  Mesh mesh_;
  Boundary left_, right_;
  Options options_;
  bool periodic_ = false;

  // Stage-start copies (U^(0) of (4.19)-(4.21)).
  std::vector<double> x0_, momentum0_, energy0_, s0_;
  BoundaryWork work_, work0_;
  // Per-cell primitive work arrays.
  std::vector<double> rho_, u_, p_, rho_energy_;  // rho_energy_: rho E (total energy per volume)
  std::vector<double> dp_;  // primitive variables: cell average of p minus the EOS of the averages
  // Face states: face_left_[f] is the state just left of node f (from cell f-1), face_right_[f]
  // just right of it (from cell f).
  std::vector<State> face_left_, face_right_;
  // One segment's padded stencil at a time (Step 2, faces.hpp): four values, a width, a mass and
  // the flattening's compression jump per slot, for its cells and two ghosts beyond either end.
  std::vector<double> stencil_values_, stencil_width_, stencil_mass_, stencil_jump_;
  // Node results: u*, and sigma* on each side of the contact.
  std::vector<double> u_star_, sigma_left_, sigma_right_;
};

}  // namespace ep1d::scheme
