// White-box checks of solver/src/scheme/boundaries.hpp: the interface ghost (4.17)-(4.18), which a
// stencil reads beyond its material's end.
//
// Why white-box. The scheme reads only u* and sigma* of each node, and a ghost that continues sigma
// and u correctly but splits sigma into p and s otherwise (the other material's p and s, say) leaves
// u* and sigma* unchanged wherever the states about the interface are uniform: the split reaches the
// cells only through the interface face's wave speeds and yield classification, a second-order
// effect on the runs the suite makes. So the rule itself is held here, field by field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "boundaries.hpp"  // private to solver/src/scheme
#include "ep1d/core/material.hpp"

namespace ep1d::scheme::op {
namespace {

// A copper cell next to an aluminium one, both compressed, at different p, s and sigma.
const State kCopper{8990.0, 12.0, 1.1e9, -6.0e7};
const State kAluminium{2830.0, -3.0, 0.9e9, -1.2e8};

TEST(InterfaceGhost, ASolidTakesSigmaAndUFromTheOtherMaterialAndRhoAndPFromItsOwnCell) {
  // (4.17)-(4.18): u' = u_other, sigma' = sigma_other, rho' = rho_own, p' = p_own, so
  // s' = sigma_other + p_own. sigma' = -p' + s' to the rounding of one addition (1 ulp of |p|).
  struct Orientation {
    const char* own_material;
    State own, other;
  };
  for (const Orientation& o : {Orientation{"copper", kCopper, kAluminium}, Orientation{"aluminium", kAluminium, kCopper}}) {
    with_medium(builtin_material(o.own_material), [&](const auto& m) {
      const State g = interface_ghost(m, o.own, o.other);
      EXPECT_EQ(g.rho, o.own.rho) << o.own_material;
      EXPECT_EQ(g.p, o.own.p) << o.own_material;
      EXPECT_EQ(g.u, o.other.u) << o.own_material;
      EXPECT_NEAR(g.sigma(), o.other.sigma(), 4e-16 * o.own.p) << o.own_material;
      EXPECT_NEAR(g.s, o.other.sigma() + o.own.p, 4e-16 * o.own.p) << o.own_material;
      EXPECT_NE(g.s, o.other.s) << o.own_material;  // not the other material's deviator: its p differs
    });
  }
}

TEST(InterfaceGhost, AFluidCarriesNoDeviatorSoItsPressureIsMinusTheOtherSigma) {
  // A fluid own side has s = 0 (4.18), so p' = -sigma_other; rho' is its own.
  const Material water{"water", make_stiffened_gas(4.4, 6e8), make_strength(0.0, 0.0)};
  const State own{1000.0, 5.0, 2e8, 0.0};
  with_medium(water, [&](const auto& m) {
    ASSERT_FALSE(m.strength);
    const State g = interface_ghost(m, own, kCopper);
    EXPECT_EQ(g.rho, own.rho);
    EXPECT_EQ(g.u, kCopper.u);
    EXPECT_EQ(g.s, 0.0);
    EXPECT_EQ(g.sigma(), kCopper.sigma());
  });
}

TEST(InterfaceGhost, BothLayersBeyondAnInterfaceFollowTheRuleWithTheirOwnLayersCells) {
  // Two copper cells | two aluminium cells: the stencil of copper's last cell reads ghost layer k
  // from copper's k-th cell from the end (rho, p) and aluminium's k-th cell (sigma, u).
  std::vector<double> rho{8950.0, 8990.0, 2830.0, 2810.0}, u{11.0, 12.0, -3.0, -2.0}, p{1.0e9, 1.1e9, 0.9e9, 0.8e9};
  std::vector<double> s{-5.0e7, -6.0e7, -1.2e8, -1.0e8}, rho_energy(4, 1.0), x{0.0, 1.0, 2.0, 3.0, 4.0}, mass(4, 1.0);
  std::vector<std::uint32_t> material{0, 0, 1, 1};
  const Cells cells{rho, u, p, rho_energy, s, x, mass, material};
  const Boundary wall{BoundaryKind::wall};
  const SegmentEnd e = segment_end(material, Segment{0, 2, 0}, Side::right, wall, wall);
  ASSERT_EQ(e.beyond, SegmentEnd::Beyond::interface);
  with_medium(builtin_material("copper"), [&](const auto& m) {
    for (std::size_t layer = 0; layer < 2; ++layer) {
      const std::size_t own = 1 - layer, other = 2 + layer;
      const State g = end_ghost(m, cells, e, layer);
      EXPECT_EQ(g.rho, rho[own]) << "layer " << layer;
      EXPECT_EQ(g.p, p[own]) << "layer " << layer;
      EXPECT_EQ(g.u, u[other]) << "layer " << layer;
      EXPECT_NEAR(g.sigma(), s[other] - p[other], 4e-16 * p[own]) << "layer " << layer;
    }
  });
}

}  // namespace
}  // namespace ep1d::scheme::op
