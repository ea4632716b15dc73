// Plateau metrics (harness/plateau.hpp): the regions of an exact solution, and the errors of a run
// in each of them. The "run" here is the exact solution itself sampled at a mesh's cell centres, so
// every error is exactly zero, and a planted deviation must show up with its own size, in its own
// region, and nowhere else.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "ep1d/harness/plateau.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"
#include "ep1d_test.hpp"

namespace ep1d::harness {
namespace {

struct Fixture {
  scheme::Scene scene;
  ExactReference ref;
  Profile exact;  ///< the exact solution at the cell centres of the scene's initial mesh, moved to t
};

Fixture impact(const char* file, std::size_t cells) {
  scheme::Scene s = io::load_scene(io::RunRequest{std::string(EP1D_SCENES_DIR) + "/" + file, {}, cells});
  ExactReference ref = exact_reference(s);
  // Uniform cell centres over the deformed extent at t are enough for the metrics (they read x, dx).
  Profile p;
  const double x0 = s.layers.front().x0, x1 = s.layers.back().x1;
  for (std::size_t i = 0; i < cells; ++i) {
    p.dx.push_back((x1 - x0) / static_cast<double>(cells));
    p.x.push_back(x0 + (static_cast<double>(i) + 0.5) * p.dx.back());
    p.material.push_back(0);
    p.mass.push_back(0.0);
  }
  Profile e = sample_exact(ref, p, s.t_end);
  return {s, ref, e};
}

TEST(Plateau, RegionsOfThePlasticImpactAreItsSixConstantStates) {
  // Copper on aluminium at 60 m/s (paper 5.5): on each side an elastic precursor and a plastic
  // shock, so six constant states: two undisturbed, two precursor states, two star states.
  const Fixture f = impact("impact-plastic.json", 400);
  const auto regions = plateau_regions(f.ref);
  ASSERT_EQ(regions.size(), 6u);
  EXPECT_EQ(regions[0].left, "end");
  EXPECT_EQ(regions[5].right, "end");
  EXPECT_EQ(regions[2].right, "contact");
  EXPECT_EQ(regions[3].left, "contact");
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(regions[k].side, k < 3 ? exact::Side::left : exact::Side::right);
  // The star states are behind plastic shocks (|s| = 2 Y0 / 3), so are the precursor states (the
  // precursor takes the material to the yield surface); the undisturbed states are not.
  EXPECT_FALSE(regions[0].plastic);
  EXPECT_TRUE(regions[1].plastic);
  EXPECT_TRUE(regions[2].plastic);
  EXPECT_TRUE(regions[3].plastic);
  EXPECT_TRUE(regions[4].plastic);
  EXPECT_FALSE(regions[5].plastic);
  // u and sigma are continuous at the contact (3.18), to the exact solver's root tolerance (each side
  // evaluates its own curve at the root: a few ulps, exact::Tolerances::sigma_rel = 2e-15).
  EXPECT_LE(test::rel_diff(regions[2].state.u, regions[3].state.u), 1e-12);
  EXPECT_LE(test::rel_diff(regions[2].state.sigma(), regions[3].state.sigma()), 1e-12);
}

TEST(Plateau, TheExactSolutionHasZeroErrorAndAPlantedDeviationIsMeasuredInItsRegionOnly) {
  const Fixture f = impact("impact-plastic.json", 1600);
  const auto regions = plateau_regions(f.ref);
  const PlateauScales scales = plateau_scales(regions);
  for (const auto& r : regions) {
    const PlateauError e = measure_plateau(r, scales, f.ref, f.exact, f.scene.t_end);
    EXPECT_GT(e.cells, 0u) << "region " << r.index;
    EXPECT_EQ(e.worst(), 0.0) << "region " << r.index;
    if (r.plastic) {
      EXPECT_NEAR(*e.yield_deficit, 0.0, 1e-12) << "region " << r.index;  // |s| / s_y to its rounding
    }
  }
  // Plant: the copper star state (region 2) unloaded by 1 % of the yield value in one cell at the
  // region's centre, its velocity off by 1e-3 of the velocity scale.
  const PlateauRegion& star = regions[2];
  const double xc = f.ref.x_event + 0.5 * (star.xi_lo + star.xi_hi) * f.scene.t_end;
  Profile run = f.exact;
  std::size_t ic = 0;
  for (std::size_t i = 0; i < run.cells(); ++i)
    if (std::abs(run.x[i] - xc) < std::abs(run.x[ic] - xc)) ic = i;
  run[Field::s_xx][ic] += 0.01 * star.s_yield;  // s < 0: towards the inside of the yield surface
  run[Field::u][ic] += 1e-3 * scales.u;
  for (const auto& r : regions) {
    const PlateauError e = measure_plateau(r, scales, f.ref, run, f.scene.t_end);
    if (r.index != star.index) {
      EXPECT_EQ(e.worst(), 0.0) << "region " << r.index;
      continue;
    }
    EXPECT_NEAR(e.s_xx, 0.01, 1e-12);  // relative to 2 Y0 / 3, to the rounding of the plant
    EXPECT_NEAR(e.u, 1e-3, 1e-12);
    ASSERT_TRUE(e.yield_deficit.has_value());
    EXPECT_NEAR(*e.yield_deficit, 0.01, 1e-12);
    EXPECT_EQ(e.worst_field(), Field::s_xx);
    // As strain the s_xx error is 0.01 Y0 / (2 mu) ~ 1e-5 for copper, below the velocity's 1e-3.
    EXPECT_LT(0.01 * star.yield_strain, 1e-4);
    EXPECT_NEAR(e.worst_as_strain(star.yield_strain), 1e-3, 1e-12);
    EXPECT_EQ(e.worst_as_strain(0.0), e.worst());  // a material that cannot yield: s_xx as it is
  }
  run[Field::u][ic] -= 1e-3 * scales.u;  // the s_xx error alone: as strain, it is 0.01 Y0 / (2 mu)
  const PlateauError e = measure_plateau(star, scales, f.ref, run, f.scene.t_end);
  EXPECT_NEAR(e.worst_as_strain(star.yield_strain), 0.01 * star.yield_strain, 1e-12 * star.yield_strain);
}

TEST(Plateau, TheYieldStrainIsTheStrainOfTheElasticPrecursor) {
  // Along the elastic precursor s = s_K - (4/3) mu ln(rho / rho_K) (3.26), from s = 0 ahead of it to
  // -2 Y0 / 3 behind: ln(rho_1 / rho_0) = Y0 / (2 mu), the regions' yield_strain, on each side. The
  // states are the exact solver's, to its root tolerance (~1e-15 relative); the logarithm of their
  // ratio (~1e-3) is then good to ~1e-12 of itself.
  const Fixture f = impact("impact-plastic.json", 400);
  const auto r = plateau_regions(f.ref);
  ASSERT_EQ(r.size(), 6u);
  for (const auto& [ahead, behind] : {std::pair<std::size_t, std::size_t>{0, 1}, {5, 4}}) {
    ASSERT_EQ(r[ahead].state.s, 0.0);
    ASSERT_TRUE(r[behind].plastic);
    EXPECT_GT(r[behind].yield_strain, 1e-4);  // copper and aluminium: 1e-3 and 1.1e-3
    EXPECT_EQ(r[ahead].yield_strain, r[behind].yield_strain);
    EXPECT_NEAR(std::log(r[behind].state.rho / r[ahead].state.rho), r[behind].yield_strain, 1e-9 * r[behind].yield_strain)
        << "regions " << ahead << " and " << behind;
  }
}

TEST(Plateau, TheWindowKeepsClearOfTheBoundingWaves) {
  // A deviation in the first cell inside a region (next to its bounding wave) is in the margin, not
  // in the window: the metric measures the state, not the smeared edge of a wave.
  const Fixture f = impact("impact-plastic.json", 1600);
  const auto regions = plateau_regions(f.ref);
  const PlateauScales scales = plateau_scales(regions);
  const PlateauRegion& star = regions[3];  // aluminium star state, between the contact and its plastic shock
  const double x_edge = f.ref.x_event + star.xi_hi * f.scene.t_end;
  Profile run = f.exact;
  for (std::size_t i = 0; i < run.cells(); ++i)
    if (run.x[i] < x_edge && run.x[i] > x_edge - run.dx[i]) run[Field::u][i] += 0.5 * scales.u;
  EXPECT_EQ(measure_plateau(star, scales, f.ref, run, f.scene.t_end).worst(), 0.0);
}

TEST(Plateau, ARegionNarrowerThanTheMinimumWindowIsNotMeasured) {
  // At N = 50 the precursor states of the plastic impact span about one cell: no window.
  const Fixture f = impact("impact-plastic.json", 50);
  const auto regions = plateau_regions(f.ref);
  const PlateauScales scales = plateau_scales(regions);
  EXPECT_EQ(measure_plateau(regions[1], scales, f.ref, f.exact, f.scene.t_end).cells, 0u);
}

TEST(Plateau, FallingIsTheAsymptoteLoweringTheError) {
  PlateauStudy p;
  const auto level = [](double e) {
    PlateauError l;
    l.cells = 10;
    l.u = e;
    return l;
  };
  p.levels = {PlateauError{}, level(1e-3), level(4e-4), level(1e-4)};
  EXPECT_TRUE(p.falling());
  p.levels = {level(1e-3), level(2e-3), level(1e-4)};
  EXPECT_TRUE(p.falling());   // a pre-asymptotic rise, then the asymptote
  p.levels = {level(1e-3), level(1e-4), level(2e-4)};
  EXPECT_FALSE(p.falling());  // the last refinement made it worse
  p.levels = {level(1e-3), level(1e-3)};
  EXPECT_FALSE(p.falling());  // flat: the figure does not improve with N
  p.levels = {level(1e-12), level(3e-12)};
  EXPECT_TRUE(p.falling());   // at round-off
  p.levels = {level(1e-3)};
  EXPECT_FALSE(p.falling());  // one measured level says nothing
}

}  // namespace
}  // namespace ep1d::harness
