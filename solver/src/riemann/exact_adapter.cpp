// The exact Riemann solver behind the one Riemann signature (ep1d/riemann/exact_adapter.hpp): the
// exact solution's (u*, sigma*), star states and wave speeds as a RiemannResult.
#include "ep1d/riemann/exact_adapter.hpp"

#include <cmath>

#include "ep1d/exact/exact.hpp"

namespace ep1d {

RiemannResult exact_riemann_result(const State& l, const State& r, const Material& ml, const Material& mr) {
  const exact::ExactSolution x = exact::solve_exact(l, r, ml, mr);
  RiemannResult out;
  out.u_star = x.u_star;
  out.sigma_star = x.sigma_star;
  out.sigma_star_right = x.sigma_star;
  out.left_star = x.left_star;
  out.right_star = x.right_star;
  const auto lw = x.left_waves();
  const auto rw = x.right_waves();
  // lambda_left/right: the wave adjacent to the star region (a fan's tail); no wave: the characteristic.
  out.lambda_left = lw.empty() ? l.u - std::sqrt(with_media(ml, mr, [&](const auto& a, const auto&) {
                                   return elastic_sound_speed2(a, l); }))
                               : lw.back().tail;
  out.lambda_right = rw.empty() ? r.u + std::sqrt(with_media(ml, mr, [&](const auto&, const auto& b) {
                                    return elastic_sound_speed2(b, r); }))
                                : rw.front().tail;
  // plastic_*: a two-wave side (elastic precursor / elastic fan ahead of a plastic wave), as in MHLLCEP.
  if (lw.size() == 2) {
    out.plastic_left = true;
    out.yield_left = lw[0].behind;
    out.lambda_precursor_left = lw[0].head;
  } else {
    out.yield_left = with_media(ml, mr, [&](const auto& a, const auto&) { return with_energy(a, l); });
  }
  if (rw.size() == 2) {
    out.plastic_right = true;
    out.yield_right = rw[1].behind;
    out.lambda_precursor_right = rw[1].head;
  } else {
    out.yield_right = with_media(ml, mr, [&](const auto&, const auto& b) { return with_energy(b, r); });
  }
  return out;
}

}  // namespace ep1d
