// Material factories and built-ins (core/material.hpp): validation names the field.
#include <gtest/gtest.h>

#include <limits>

#include "ep1d/core/error.hpp"
#include "ep1d_test.hpp"
#include "ep1d/core/material.hpp"

namespace ep1d {
namespace {

TEST(Material, FactoriesRejectUnphysicalParameters) {
  EXPECT_EQ(test::input_error_path([] { (void)make_mie_gruneisen(0.0, 3940, 2, 1.49); }), "eos.rho0");
  EXPECT_EQ(test::input_error_path([] { (void)make_mie_gruneisen(8930, -1, 2, 1.49); }), "eos.a0");
  EXPECT_EQ(test::input_error_path([] { (void)make_mie_gruneisen(8930, 3940, 0, 1.49); }), "eos.gamma0");
  EXPECT_EQ(test::input_error_path([] { (void)make_mie_gruneisen(8930, 3940, 2, -1); }), "eos.s");
  EXPECT_EQ(test::input_error_path([] { (void)make_ideal_gas(1.0); }), "eos.gamma");
  EXPECT_EQ(test::input_error_path([] { (void)make_stiffened_gas(4.4, -1.0); }), "eos.p_inf");
  EXPECT_EQ(test::input_error_path([] { (void)make_strength(-1.0, 0.0, "m"); }), "m.shear_modulus");
  EXPECT_EQ(test::input_error_path([] { (void)make_strength(1e10, -1.0, "m"); }), "m.yield_strength");
  EXPECT_EQ(test::input_error_path([] { (void)make_strength(0.0, 1e8, "m"); }), "m.yield_strength");
  EXPECT_EQ(test::input_error_path([] { (void)make_mie_gruneisen(std::nan(""), 3940, 2, 1.49); }), "eos.rho0");
  EXPECT_EQ(test::input_error_path([] { (void)make_hypo_elastic(0.0, "m"); }), "m.shear_modulus");
  EXPECT_EQ(test::input_error_path([] { (void)make_hypo_elastic(std::nan(""), "m"); }), "m.shear_modulus");
}

TEST(Material, HypoElasticHasNoYieldSurface) {
  // A solid that never yields: strength, no yield checks (Medium::plastic() false, at_yield never).
  const Material he{"cu-elastic", make_mie_gruneisen(8930, 3940, 2, 1.49), make_hypo_elastic(4.5e10)};
  EXPECT_TRUE(he.has_strength());
  EXPECT_FALSE(he.can_yield());
  EXPECT_EQ(he.shear_modulus(), 4.5e10);
  EXPECT_EQ(he.yield_strength(), std::numeric_limits<double>::infinity());
  with_medium(he, [](const auto& m) {
    EXPECT_TRUE(m.strength);
    EXPECT_FALSE(m.plastic());
    EXPECT_FALSE(at_yield(m, -1e12));
    EXPECT_EQ(radial_return(-1e12, m.Y0), -1e12);
    EXPECT_TRUE(std::holds_alternative<HypoElastic>(to_material(m).strength));
  });
  with_medium(builtin_material("copper"), [](const auto& m) {
    EXPECT_TRUE(m.plastic());
    EXPECT_TRUE(at_yield(m, -6e7));
  });
}

TEST(Material, BuiltinsCarryTheNotesParameters) {
  // MODEL.md section 2 item 5 (the physical values; the paper's section 5.4 swaps the labels).
  const Material& cu = builtin_material("copper");
  const auto& cu_eos = std::get<MieGruneisen>(cu.eos);
  EXPECT_EQ(cu_eos.rho0, 8930.0);
  EXPECT_EQ(cu_eos.a0, 3940.0);
  EXPECT_EQ(cu_eos.gamma0, 2.0);
  EXPECT_EQ(cu_eos.hugoniot_slope, 1.49);
  EXPECT_EQ(cu.shear_modulus(), 4.5e10);
  EXPECT_EQ(cu.yield_strength(), 9e7);
  const Material& al = builtin_material("aluminium");
  const auto& al_eos = std::get<MieGruneisen>(al.eos);
  EXPECT_EQ(al_eos.rho0, 2785.0);
  EXPECT_EQ(al_eos.a0, 5328.0);
  EXPECT_EQ(al_eos.hugoniot_slope, 1.338);
  EXPECT_EQ(al.shear_modulus(), 2.76e10);
  EXPECT_EQ(al.yield_strength(), 3e8);
  EXPECT_EQ(test::input_error_path([] { (void)builtin_material("unobtainium"); }), "material");
}

}  // namespace
}  // namespace ep1d
