// JSON forms of materials and states (io/model_json.hpp): strict, with the path of the field.
#include <gtest/gtest.h>

#include "ep1d/core/error.hpp"
#include "ep1d_test.hpp"
#include "ep1d/io/model_json.hpp"

namespace ep1d::io {
namespace {

TEST(ModelJson, InlineMaterialsOfEveryEosType) {
  const Material mg = parse_material(
      Json::parse(R"({"eos": {"type": "mie-gruneisen", "rho0": 8930, "a0": 3940, "gamma0": 2, "s": 1.49},
                      "shear_modulus": 4.5e10, "yield_strength": 9e7})"), "m", "cu");
  EXPECT_EQ(std::get<MieGruneisen>(mg.eos).hugoniot_slope, 1.49);
  EXPECT_EQ(mg.yield_strength(), 9e7);
  const Material gas = parse_material(Json::parse(R"({"eos": {"type": "ideal-gas", "gamma": 1.4}})"), "m");
  EXPECT_FALSE(gas.has_strength());
  const Material sg = parse_material(Json::parse(R"({"eos": {"type": "stiffened-gas", "gamma": 4.4, "p_inf": 6e8}})"), "m");
  EXPECT_EQ(std::get<StiffenedGas>(sg.eos).p_inf, 6e8);
  EXPECT_EQ(parse_material(Json("aluminium"), "m").name, "aluminium");
}

TEST(ModelJson, MaterialErrorsNameTheField) {
  EXPECT_EQ(test::input_error_message([] { (void)parse_material(Json::parse(R"({"eos": {"type": "ideal-gas", "gamma": 1.0}})"), "materials.x"); }),
            "materials.x.eos.gamma: expected a finite number > 1, got 1");
  EXPECT_EQ(test::input_error_message([] { (void)parse_material(Json::parse(R"({"eos": {"type": "van-der-waals"}})"), "m"); }),
            "m.eos.type: unknown EOS type \"van-der-waals\"; expected \"mie-gruneisen\", \"ideal-gas\" or \"stiffened-gas\"");
  EXPECT_EQ(test::input_error_message([] { (void)parse_material(Json::parse(R"({"eos": {"type": "ideal-gas", "gamma": 1.4, "cv": 1}})"), "m"); }).rfind("m.eos.cv: unknown key", 0), 0u);
  EXPECT_EQ(test::input_error_message([] { (void)parse_material(Json::parse(R"({"eos": {"type": "ideal-gas", "gamma": 1.4}, "shear_modulus": -1})"), "m"); }),
            "m.shear_modulus: expected a finite number >= 0, got -1");
  EXPECT_EQ(test::input_error_message([] { (void)parse_material(Json::parse(R"({})"), "m"); }), "m.eos: missing required field");
}

TEST(ModelJson, StateValidation) {
  const auto err = [](const char* text) { return test::input_error_message([&] { (void)parse_state(Json::parse(text), "left"); }); };
  EXPECT_EQ(err(R"({"rho": 8930, "u": 0, "p": 1e5, "s_xx": 0, "material": "copper"})"), "(no error)");
  EXPECT_EQ(err(R"({"rho": -1, "u": 0, "p": 1e5, "s_xx": 0, "material": "copper"})"), "left.rho: expected a finite density > 0, got -1");
  EXPECT_EQ(err(R"({"rho": 8930, "p": 1e5, "s_xx": 0, "material": "copper"})"), "left.u: missing required field");
  EXPECT_EQ(err(R"({"rho": 8930, "u": 0, "p": 1e5, "s_xx": 1e8, "material": "copper"})").rfind("left.s_xx: |s_xx| = 100000000 is beyond the yield surface", 0), 0u);
  EXPECT_EQ(err(R"({"rho": 30000, "u": 0, "p": 1e5, "s_xx": 0, "material": "copper"})").rfind("left.rho: density 30000 is at or beyond the Mie-Grueneisen singularity", 0), 0u);
  EXPECT_EQ(err(R"({"rho": 1, "u": 0, "p": 1e5, "s_xx": 5, "material": {"eos": {"type": "ideal-gas", "gamma": 1.4}}})"),
            "left.s_xx: expected 0 for a fluid (no shear modulus), got 5");
  EXPECT_EQ(err(R"({"rho": 1, "u": 0, "p": -1e5, "material": {"eos": {"type": "ideal-gas", "gamma": 1.4}}})").rfind("left.p: the state has no real sound speed", 0), 0u);
  EXPECT_EQ(err(R"({"rho": 8930, "u": 0, "p": 1e5, "s_xx": 0, "material": "copper", "T": 300})").rfind("left.T: unknown key", 0), 0u);
}

TEST(ModelJson, OptionsRecordEveryChoiceByName) {
  const OrderedJson o = to_json(Options{});
  EXPECT_EQ(o.at("riemann"), "mhllcep");
  EXPECT_EQ(o.at("wave_speeds"), "paper");
  EXPECT_EQ(o.at("reconstruction"), "weno3");
  EXPECT_EQ(o.at("weights"), "z-hybrid");
  EXPECT_EQ(o.at("variables"), "characteristic");
  EXPECT_EQ(o.at("time"), "ssprk3");
  EXPECT_EQ(o.at("cfl"), 0.5);
}

}  // namespace
}  // namespace ep1d::io
