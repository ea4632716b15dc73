// Step 4 (lagrangian.cpp): one Shu-Osher stage U = a U^(0) + b (U + dt L(U)) (4.19)-(4.21) from the
// node results of Step 3, with the radial return (3.40) after every stage.
//
// References: the paper, (4.2) nodes move with u*; (4.4)-(4.5) d(m u)/dt = sigma*_{i+1/2} -
// sigma*_{i-1/2}, d(m E)/dt = (sigma* u*)_{i+1/2} - (sigma* u*)_{i-1/2}; (4.15) the deviator rate;
// (4.19)-(4.21) SSPRK3 with the indices of MODEL.md 2.4; solver/CONVENTIONS.md, "The deviator as a
// volume average" (scheme.stress_update=average-rate).
#pragma once

#include <cstddef>
#include <span>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/scheme/lagrangian.hpp"
#include "ep1d/scheme/mesh.hpp"
#include "sweep_data.hpp"

namespace ep1d::scheme::op {

/// The deviator's update in a segment, a template choice made once per segment: a fluid segment has
/// no stress update at all; a solid one the rate form (4.15), with or without the covariance term of
/// its volume average.
enum class Deviator { none, rate, average_rate };

/// The covariance term of the volume average of s over a moving cell (CONVENTIONS.md, "The
/// deviator as a volume average"): d s_i / dt = ((4/3) mu du* + int (s - s_i) u_x dx) / dx_i, and
/// int (s - s_i) u_x dx = s_x u_xx dx^3 / 12 + O(dx^5). s_x and u_xx from the three cell values
/// about i (centres c), on the non-uniform mesh; sm, s0, sp, um, u0, up of cells i-1, i, i+1.
[[nodiscard]] EP1D_INLINE double covariance_rate(double cm, double c0, double cp, double sm, double sp, double um,
                                                 double u0, double up, double dx) noexcept {
  const double s_x = (sp - sm) / (cp - cm);
  const double u_xx = 2.0 * ((up - u0) / (cp - c0) - (u0 - um) / (c0 - cm)) / (cp - cm);
  return s_x * u_xx * dx * dx * (1.0 / 12.0);
}

/// The cells of one segment. `wrap`: the segment is the whole periodic domain, its own neighbour
/// across the wrap. `u`: the cells' velocities of Step 1 (average-rate reads them). The nodes are
/// read as they stand before this stage moves them.
template <Deviator D, bool Yield>
void update_segment(const Segment& seg, bool wrap, double dt, ShuOsherStage st, double k43mu, double y0,
                    ConstNodes nodes, std::span<const double> u, ConservedStart u0, Conserved U) {
  // average-rate reads s and u of both neighbours (the stage's values: s before this loop writes
  // it); across a segment end only the periodic wrap of a one-material domain is a neighbour, and
  // an end cell without one takes (4.15) alone.
  const std::size_t n = U.momentum.size();
  const double period = U.x[n] - U.x[0];
  const auto centre = [&](std::size_t k) { return 0.5 * (U.x[k] + U.x[k + 1]); };
  double s_left = wrap ? U.s[n - 1] : 0.0;  // s of cell i-1 before this stage's update
  const double s_first = U.s[seg.begin];     // for the wrap at the right end
  for (std::size_t i = seg.begin; i < seg.end; ++i) {
    // (4.4)-(4.5); each cell takes the stress on its own side of the contact.
    const double sr = nodes.sigma_left[i + 1], sl = nodes.sigma_right[i];
    const double ur = nodes.u_star[i + 1], ul = nodes.u_star[i];
    const double dmom = sr - sl;
    const double de = sr * ur - sl * ul;
    U.momentum[i] = stage_value(st, u0.momentum[i], U.momentum[i], dt * dmom);
    U.energy[i] = stage_value(st, u0.energy[i], U.energy[i], dt * de);
    if constexpr (D != Deviator::none) {
      // Step 4a (4.15): the rate form; average-rate adds the covariance term.
      const double dx = U.x[i + 1] - U.x[i];
      double ds = k43mu * dt * (ur - ul) / dx;
      const double s_own = U.s[i];
      if constexpr (D == Deviator::average_rate) {
        const bool has_l = i > seg.begin || wrap, has_r = i + 1 < seg.end || wrap;
        if (has_l && has_r) [[likely]] {
          const std::size_t l = i > seg.begin ? i - 1 : n - 1, r = i + 1 < seg.end ? i + 1 : 0;
          const double cl = i > seg.begin ? centre(l) : centre(l) - period;
          const double cr = i + 1 < seg.end ? centre(r) : centre(r) + period;
          const double s_right = i + 1 < seg.end ? U.s[r] : s_first;
          ds += dt * covariance_rate(cl, centre(i), cr, s_left, s_right, u[l], u[i], u[r], dx);
        }
        s_left = s_own;
      }
      // Step 4b: the radial return (3.40) after every stage (a material with a yield surface only).
      const double s_trial = stage_value(st, u0.s[i], s_own, ds);
      U.s[i] = Yield ? radial_return(s_trial, y0) : s_trial;
    }
  }
}

/// The whole stage: every segment's cells (Step 4a-b), the boundary ledger (Step 4c) and the nodes
/// (Step 4d), all with the stage's weights.
inline void shu_osher_stage(std::span<const Segment> segs, std::span<const Material> materials, bool periodic,
                            StressUpdate stress_update, double dt, ShuOsherStage st, ConstNodes nodes,
                            std::span<const double> u, ConservedStart u0, const BoundaryWork& work0, Conserved U,
                            BoundaryWork& work) {
  const std::size_t n = U.momentum.size();
  const bool average_update = stress_update == StressUpdate::average_rate;
  for (const Segment& seg : segs) {
    const Material& mat = materials[seg.material];
    const double k43mu = (4.0 / 3.0) * mat.shear_modulus();
    const double y0 = mat.yield_strength();
    const bool yield = mat.can_yield();
    const bool wrap = periodic && seg.begin == 0 && seg.end == n;
    const auto update = [&]<Deviator D, bool Yield>() {
      update_segment<D, Yield>(seg, wrap, dt, st, k43mu, y0, nodes, u, u0, U);
    };
    if (!mat.has_strength())
      update.template operator()<Deviator::none, false>();
    else if (average_update)
      yield ? update.template operator()<Deviator::average_rate, true>()
            : update.template operator()<Deviator::average_rate, false>();
    else
      yield ? update.template operator()<Deviator::rate, true>() : update.template operator()<Deviator::rate, false>();
  }
  // Step 4c: the boundary ledger (BoundaryWork), with the same weights.
  const double bm = nodes.sigma_left[n] - nodes.sigma_right[0];
  const double be = nodes.sigma_left[n] * nodes.u_star[n] - nodes.sigma_right[0] * nodes.u_star[0];
  work.momentum = stage_value(st, work0.momentum, work.momentum, dt * bm);
  work.energy = stage_value(st, work0.energy, work.energy, dt * be);
  // Step 4d (4.2): nodes move with u*, with the same weights.
  for (std::size_t j = 0; j <= n; ++j) U.x[j] = stage_value(st, u0.x[j], U.x[j], dt * nodes.u_star[j]);
}

}  // namespace ep1d::scheme::op
