// ep1d/core/options.hpp — every numerical choice of ep1d, in one struct.
//
// Each field is a named choice (registry.hpp) or a number. The defaults live here only, and are the
// paper's scheme (section 4: MHLLCEP with its wave speeds (3.37), characteristic WENO3, TVD-RK3
// (4.19)-(4.21), CFL 0.5) with four exceptions:
// - the WENO3 weights: the paper's Liu et al. 2018 indicators (`liu`, absolute eps = 1e-6) leave
//   the characteristic acoustic amplitudes (~1e-3) nearly linear, and the scheme converges to wrong
//   elastic precursors; the four-point z4 weights fix those and are third order on smooth data, but
//   ring behind strong plastic shocks and unload the plastic zone inside the yield surface;
//   `z-squared` does not ring there but is second order on smooth data. The default `z-hybrid` is z4
//   blended half and half with z-squared in a material that carries a jump strong for it (a captured
//   shock; scheme/reconstruction.hpp, ZHybrid): third order on smooth data, and on the scene
//   families (verification/families) it meets the criteria on more members than either, to N = 6400;
// - the flattening at strong shocks (`strong-shocks`, MODEL.md 4.1): z-hybrid damps the ringing
//   behind a 1000 m/s or overdriven plastic shock but does not remove it, and the plastic zone it
//   leaves inside the yield surface gives those members s_xx L1 orders of 0.37; with the faces taken
//   to first order there, no family member's order of u, sigma or s_xx is below 0.80. Elastic waves,
//   weak plastic shocks and resolved smooth data keep the full reconstruction, bit for bit;
// - the WENO3 mesh coefficients (`cell-widths`: the paper's uniform-mesh ones are second order on
//   the Lagrangian mesh, whose widths follow the density) and
// - the stress update (`average-rate`: (4.15) with the covariance term of the cell's volume average
//   of s_xx, third order where (4.15) alone is second); solver/CONVENTIONS.md explains both.
// kPaperOptions is the paper's configuration, reproduced as printed. Every output and golden
// records the resolved struct (io/options_json.hpp).
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "ep1d/core/registry.hpp"

namespace ep1d {

// ---- Riemann solver ---------------------------------------------------------------------------
enum class RiemannSolverKind { mhllcep, hllce, exact, hll, rusanov };
inline constexpr std::array<Choice<RiemannSolverKind>, 5> kRiemannSolvers{{
    {"mhllcep", RiemannSolverKind::mhllcep, "Liu-Cheng-Li 2019 multi-material HLLC with elastic and plastic waves (sigma* continuous)"},
    {"hllce", RiemannSolverKind::hllce, "Cheng 2016 HLLC with elastic waves (p* continuous; sigma* may jump)"},
    {"exact", RiemannSolverKind::exact, "exact elastic-plastic Riemann solver (the harness's oracle)"},
    {"hll", RiemannSolverKind::hll, "baseline: HLL, two waves at the strategy's speeds (MODEL.md 3.5): NO contact wave, NO plastic wave; u*, sigma* are MHLLCEP's predictor, so they differ from it only where it finds a plastic wave, and are exact on shock-only problems only with exact-shock speeds and one shock per side; its star state is the fan average (a mixture at an interface), not a jump solution of either side"},
    {"rusanov", RiemannSolverKind::rusanov, "baseline: Rusanov / local Lax-Friedrichs, HLL with the strategy's speeds widened to one speed S about the mean velocity (S = max |u - u_mean| + c; MODEL.md 3.6): NO contact wave, NO plastic wave, neither side's own wave speed, so not exact on shock-only problems even with exact-shock speeds (unless the problem is symmetric); the most diffusive; star state as hll's"},
}};
constexpr std::span<const Choice<RiemannSolverKind>> choices(RiemannSolverKind) noexcept { return kRiemannSolvers; }
constexpr std::string_view choice_kind(RiemannSolverKind) noexcept { return "riemann solver"; }

// ---- Wave-speed estimate (a strategy shared by the HLLC-type solvers) -------------------------
enum class WaveSpeeds { paper, plastic_aware, exact_shock };
inline constexpr std::array<Choice<WaveSpeeds>, 3> kWaveSpeeds{{
    {"paper", WaveSpeeds::paper, "(3.37),(3.63),(3.77),(3.85): elastic c, 0 inside min/max"},
    {"plastic-aware", WaveSpeeds::plastic_aware, "as paper, but the plastic sound speed for a yielded state"},
    {"exact-shock", WaveSpeeds::exact_shock, "two-shock estimate: speeds from the exact wave curves at the exact star state"},
}};
constexpr std::span<const Choice<WaveSpeeds>> choices(WaveSpeeds) noexcept { return kWaveSpeeds; }
constexpr std::string_view choice_kind(WaveSpeeds) noexcept { return "wave-speed strategy"; }

// ---- Reconstruction ---------------------------------------------------------------------------
enum class Reconstruction { first_order, weno3 };
inline constexpr std::array<Choice<Reconstruction>, 2> kReconstructions{{
    {"first-order", Reconstruction::first_order, "piecewise constant (Godunov); forward Euler in time"},
    {"weno3", Reconstruction::weno3, "third-order WENO (MODEL.md section 4)"},
}};
constexpr std::span<const Choice<Reconstruction>> choices(Reconstruction) noexcept { return kReconstructions; }
constexpr std::string_view choice_kind(Reconstruction) noexcept { return "reconstruction"; }

enum class WenoWeights { js, z, liu, liu_relative, z4, z_squared, z_hybrid };
inline constexpr std::array<Choice<WenoWeights>, 7> kWenoWeights{{
    {"js", WenoWeights::js, "Jiang-Shu: alpha_k = d_k/(eps + beta_k)^2, eps = 1e-6"},
    {"z", WenoWeights::z, "Don-Borges 2013 WENO-Z: alpha_k = d_k (1 + tau/(beta_k + eps)), eps = 1e-40; SECOND order on smooth data (accuracy scene to N = 800: L1 orders 1.7-2.4, Linf down to 0.9 at the extrema)"},
    {"liu", WenoWeights::liu, "Liu-Shen-Chen-Zeng 2018 indicators, alpha_k = d_k/beta_k, eps = 1e-6 (paper ref. [13]; the paper's configuration): third order on smooth data in characteristic variables (in primitive ones eps is negligible against p ~ 1e12 Pa and the weights leave their ideal values at extrema: Linf orders ~2.1 on the accuracy scene); converges to wrong elastic precursors (eps absolute against characteristic amplitudes ~1e-3)"},
    {"liu-relative", WenoWeights::liu_relative, "liu indicators with eps = 1e-6 (q0^2 + q1^2): scale-invariant (weights from the data's shape only); second order at face-centred extrema of smooth data"},
    {"z4", WenoWeights::z4, "ep1d's four-point weights: WENO-Z form, power 2, tau = squared third difference of the 4 cells about the face, floor 1e-2 of their squared differences (scale-invariant; third order at critical points); rings behind strong plastic shocks, which unloads the plastic zone: it does NOT converge there (s_xx 2-5 % inside the yield surface behind the 300 m/s steel-304 -> nickel impact at N = 3200 and 6400)"},
    {"z-squared", WenoWeights::z_squared, "z4's form and floor with the WENO3-Z tau = |beta0 - beta1|: no ringing behind strong plastic shocks (yield deficit 2e-3 where z4 leaves 0.45); SECOND order on smooth data (accuracy scene to N = 800: L1 orders 1.8-2.5, Linf down to 0.6 at the extrema)"},
    {"z-hybrid", WenoWeights::z_hybrid, "z4's weights, blended with z-squared's (at most half and half) in a material whose cells have a neighbour jump in u or sigma of 3-10 % of its range over the material or more (a captured shock): third order on smooth data (accuracy scene: L1 rho 1.3e-7 at N = 400, as z4); half z-squared's factors through and behind shocks, which damp the ringing z4 alone has there (the default)"},
}};
constexpr std::span<const Choice<WenoWeights>> choices(WenoWeights) noexcept { return kWenoWeights; }
constexpr std::string_view choice_kind(WenoWeights) noexcept { return "WENO weights"; }

enum class ReconVariables { characteristic, characteristic_s, primitive, primitive_eos };
inline constexpr std::array<Choice<ReconVariables>, 4> kReconVariables{{
    {"characteristic", ReconVariables::characteristic, "paper 4.1.1: project onto the eigenvectors of J (3.3) of cell i"},
    {"characteristic-s", ReconVariables::characteristic_s, "as characteristic for (rho, rho u, rho E); s_xx component-wise (a stencil at the yield surface keeps its faces there)"},
    {"primitive", ReconVariables::primitive, "component-wise in (rho, u, p, s_xx); p of a cell is the volume average of p over its conserved variables' limited linear profile (two-point rule; CONVENTIONS.md, \"What a cell value means\"): third order on smooth data"},
    {"primitive-eos", ReconVariables::primitive_eos, "as primitive, with p of a cell the EOS of its averages (the straightforward implementation): SECOND order on smooth data, O(dx^2) off the average of p"},
}};
constexpr std::span<const Choice<ReconVariables>> choices(ReconVariables) noexcept { return kReconVariables; }
constexpr std::string_view choice_kind(ReconVariables) noexcept { return "reconstruction variables"; }

enum class WenoMesh { uniform, cell_widths };
inline constexpr std::array<Choice<WenoMesh>, 2> kWenoMeshes{{
    {"uniform", WenoMesh::uniform, "the paper's: WENO3 candidates and ideal weights of a uniform mesh; SECOND order on smooth data, where the Lagrangian cells' widths follow the density"},
    {"cell-widths", WenoMesh::cell_widths, "candidates and ideal weights from the stencil's current cell widths (cell masses for u in primitive variables; neighbour width ratios clipped at 1.2): third order on the moving non-uniform mesh"},
}};
constexpr std::span<const Choice<WenoMesh>> choices(WenoMesh) noexcept { return kWenoMeshes; }
constexpr std::string_view choice_kind(WenoMesh) noexcept { return "WENO mesh coefficients"; }

// ---- Strong-shock flattening ------------------------------------------------------------------
enum class Flattening { none, strong_shocks };
inline constexpr std::array<Choice<Flattening>, 2> kFlattenings{{
    {"none", Flattening::none, "the faces as WENO3 reconstructs them (the paper's): behind 1000 m/s and overdriven plastic shocks z-hybrid's ringing leaves the plastic zone up to 0.13 inside the yield surface and s_xx L1 orders of 0.37 on the scene families (MODEL.md 4.1)"},
    {"strong-shocks", Flattening::strong_shocks, "in a material that can yield, WENO3's face increments scaled towards first order near a strong compression: by 1 - f, f rising from 0 to 1 as the largest compression jump |sigma_{j+1} - sigma_{j-1}| / (rho c^2) of the cells within two of the cell goes from 0.01 to 0.02 (above every metal's yield strain, so elastic precursors and weak plastic shocks keep the full reconstruction; scheme/reconstruction.hpp, ShockFlattening; MODEL.md 4.1). The default: a nearly monotone captured strong shock leaves the plastic zone behind it on the yield surface, where WENO3's ringing unloads it (MODEL.md 1.8); on the scene families the worst yield deficit falls from 0.13 to 6e-3 and no member's L1 order of u, sigma or s_xx is below 0.80 (0.37 without it). Such shocks are first order with any reconstruction, so their L1 errors there are a constant factor larger (1.2-3.2x at the families' 1000 m/s and overdriven impacts); the paper's weak-shock scenes and smooth data are untouched, bit for bit (WENO3 only), unless a smooth compression's strain changes by more than 0.01 over two cells: Table 5.1's 10 % wave is flattened at N = 50, not from N = 100 on (MODEL.md 4.1). Its yield deficits that do not fall with N (up to 1.2e-3 at N = 6400) are imprints of ~1e-6 density errors fixed in cells, strains of <= 8.4e-6 (MODEL.md 4.1)"},
}};
constexpr std::span<const Choice<Flattening>> choices(Flattening) noexcept { return kFlattenings; }
constexpr std::string_view choice_kind(Flattening) noexcept { return "flattening"; }

// ---- Time integration -------------------------------------------------------------------------
enum class TimeIntegrator { ssprk3, euler };
inline constexpr std::array<Choice<TimeIntegrator>, 2> kTimeIntegrators{{
    {"ssprk3", TimeIntegrator::ssprk3, "Shu-Osher TVD-RK3 (4.19)-(4.21), radial return after every stage"},
    {"euler", TimeIntegrator::euler, "forward Euler: first-order reconstruction only (with WENO3 it is unstable and refused)"},
}};
constexpr std::span<const Choice<TimeIntegrator>> choices(TimeIntegrator) noexcept { return kTimeIntegrators; }
constexpr std::string_view choice_kind(TimeIntegrator) noexcept { return "time integrator"; }

// ---- Deviatoric-stress update -----------------------------------------------------------------
enum class StressUpdate { rate, average_rate };
inline constexpr std::array<Choice<StressUpdate>, 2> kStressUpdates{{
    {"rate", StressUpdate::rate, "(4.15): ds/dt = (4/3) mu (u*_{i+1/2} - u*_{i-1/2}) / dx_i (the paper's); SECOND order in s_xx on smooth data"},
    {"average-rate", StressUpdate::average_rate, "(4.15) plus the cell's covariance term s_x u_xx dx_i^2 / 12: the volume average of s_xx to third order"},
}};
constexpr std::span<const Choice<StressUpdate>> choices(StressUpdate) noexcept { return kStressUpdates; }
constexpr std::string_view choice_kind(StressUpdate) noexcept { return "stress update"; }

/// The one options struct. Riemann-level tools read the first two fields; the scheme reads all.
struct Options {
  RiemannSolverKind riemann = RiemannSolverKind::mhllcep;
  WaveSpeeds wave_speeds = WaveSpeeds::paper;
  Reconstruction reconstruction = Reconstruction::weno3;
  WenoWeights weights = WenoWeights::z_hybrid;
  ReconVariables variables = ReconVariables::characteristic;
  WenoMesh mesh = WenoMesh::cell_widths;
  Flattening flattening = Flattening::strong_shocks;
  TimeIntegrator time = TimeIntegrator::ssprk3;
  StressUpdate stress_update = StressUpdate::average_rate;
  double cfl = 0.5;

  friend constexpr bool operator==(const Options&, const Options&) = default;
};

/// A combination of choices the scheme refuses, as (the option at fault, why), or {} when the
/// options are usable. Forward Euler with WENO3 is linearly unstable (the third-order upwind-biased
/// operator has eigenvalues outside Euler's stability region at every CFL): on the smooth scene its
/// errors grow with N instead of falling.
struct OptionsConflict {
  std::string_view option, why;
};
[[nodiscard]] constexpr OptionsConflict options_conflict(const Options& o) noexcept {
  if (o.time == TimeIntegrator::euler && o.reconstruction == Reconstruction::weno3)
    return {"scheme.time", "euler needs scheme.reconstruction=first-order: forward Euler with WENO3 is unstable "
                           "(the smooth scene's errors grow with N)"};
  return {};
}

/// The paper's configuration (section 4), as printed: the `liu` weights, uniform-mesh coefficients,
/// no flattening and the rate form (4.15). `--set scheme.weights=liu --set scheme.mesh=uniform --set
/// scheme.flattening=none --set scheme.stress_update=rate` selects it.
inline constexpr Options kPaperOptions = [] {
  Options o;
  o.weights = WenoWeights::liu;
  o.mesh = WenoMesh::uniform;
  o.flattening = Flattening::none;
  o.stress_update = StressUpdate::rate;
  return o;
}();

}  // namespace ep1d
