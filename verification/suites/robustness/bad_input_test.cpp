// Bad input: every malformed or unphysical scene gets a message naming the file, the JSON
// path of the field and what was expected; exit code 2; no output file (and no temporary file)
// left behind. The same for `ep1d riemann` states. Each case mutates one field of a small valid
// scene (checked to run first), runs the real `ep1d run` in a scratch folder and checks
// the exit code, the message and the folder's contents; the in-process io::load_scene must name
// the same path.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "ep1d/core/error.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"
#include "robustness_support.hpp"

namespace ep1d {
namespace {

// Two copper layers (inline Mie-Grueneisen material) and an ideal gas in the table; 20 cells, a few
// steps: a valid scene that `ep1d run` finishes in milliseconds.
constexpr const char* kBase = R"({
  "name": "base",
  "materials": {
    "cu": {"eos": {"type": "mie-gruneisen", "rho0": 8930, "a0": 3940, "gamma0": 2, "s": 1.49},
           "shear_modulus": 4.5e10, "yield_strength": 9e7},
    "gas": {"eos": {"type": "ideal-gas", "gamma": 1.4}}
  },
  "layers": [
    {"material": "cu", "x": [0, 0.01], "cells": 10, "initial": {"rho": 8930, "u": 20, "p": 1e5, "s_xx": 0}},
    {"material": "cu", "x": [0.01, 0.02], "cells": 10, "initial": {"rho": 8930, "u": 0, "p": 1e5, "s_xx": 0}}
  ],
  "boundaries": {"left": {"type": "free"}, "right": {"type": "wall"}},
  "t_end": 1e-7,
  "scheme": {"riemann": "mhllcep", "cfl": 0.5}
})";

struct BadCase {
  const char* name;
  std::function<void(io::Json&)> mutate;  ///< applied to kBase (ignored when `text` is set)
  const char* path;                       ///< the JSON path the message must name ("" : none)
  const char* expected;                   ///< a fragment of what the message says was expected
  const char* text = nullptr;             ///< raw file contents instead of a mutation
};

io::Json& at(io::Json& j, const char* p) { return j[io::Json::json_pointer(p)]; }
std::function<void(io::Json&)> set(const char* pointer, io::Json v) {
  return [pointer, v](io::Json& j) { at(j, pointer) = v; };
}
std::function<void(io::Json&)> erase(const char* parent, const char* key) {
  return [parent, key](io::Json& j) { at(j, parent).erase(key); };
}

const std::vector<BadCase>& cases() {
  using io::Json;
  static const std::vector<BadCase> v = {
      // Malformed JSON.
      {"malformed_json", {}, "", "malformed JSON", R"({"name": "x", "layers": [)"},
      {"trailing_garbage", {}, "", "malformed JSON", R"({"name": "x"} })"},
      {"number_beyond_double", {}, "", "malformed JSON", R"({"name": "x", "t_end": 1e400})"},
      {"top_level_not_object", {}, "(top level)", "expected an object", R"([1, 2])"},
      // Unknown keys.
      {"unknown_top_level_key", set("/colour", "red"), "colour", "unknown key"},
      {"unknown_initial_key", set("/layers/0/initial/T", 300), "layers[0].initial.T", "unknown key"},
      {"unknown_eos_key", set("/materials/cu/eos/c0", 1), "materials.cu.eos.c0", "unknown key"},
      {"unknown_scheme_key", set("/scheme/limiter", "minmod"), "scheme.limiter", "unknown key"},
      // Wrong types.
      {"t_end_string", set("/t_end", "soon"), "t_end", "expected a number"},
      {"cells_fractional", set("/layers/0/cells", 2.5), "layers[0].cells", "expected an integer"},
      {"cells_string", set("/layers/0/cells", "10"), "layers[0].cells", "expected an integer"},
      {"rho_null", set("/layers/0/initial/rho", nullptr), "layers[0].initial.rho", "expected a number"},
      {"layers_object", set("/layers", Json::object()), "layers", "expected a non-empty array"},
      {"x_one_number", set("/layers/0/x", Json::array({0})), "layers[0].x", "expected [x0, x1]"},
      {"material_number", set("/materials/cu", 3), "materials.cu", "expected an object"},
      {"riemann_number", set("/scheme/riemann", 1), "scheme.riemann", "expected a string"},
      // Missing required keys.
      {"missing_t_end", erase("", "t_end"), "t_end", "missing required field"},
      {"missing_name", erase("", "name"), "name", "missing required field"},
      {"missing_p", erase("/layers/1/initial", "p"), "layers[1].initial.p", "missing required field"},
      {"missing_eos", erase("/materials/cu", "eos"), "materials.cu.eos", "missing required field"},
      {"missing_a0", erase("/materials/cu/eos", "a0"), "materials.cu.eos.a0", "missing required field"},
      {"missing_boundary", erase("/boundaries", "right"), "boundaries.right", "missing required field"},
      {"missing_piston_u", set("/boundaries/left", Json{{"type", "piston"}}), "boundaries.left.u", "missing required field"},
      // Unphysical values.
      {"rho_zero", set("/layers/0/initial/rho", 0), "layers[0].initial.rho", "expected a finite density > 0"},
      {"rho_negative", set("/layers/1/initial/rho", -1), "layers[1].initial.rho", "expected a finite density > 0"},
      {"rho0_zero", set("/materials/cu/eos/rho0", 0), "materials.cu.eos.rho0", "expected a finite number > 0"},
      {"a0_negative", set("/materials/cu/eos/a0", -3940), "materials.cu.eos.a0", "expected a finite number > 0"},
      {"a0_zero", set("/materials/cu/eos/a0", 0), "materials.cu.eos.a0", "expected a finite number > 0"},
      {"mu_negative", set("/materials/cu/shear_modulus", -1), "materials.cu.shear_modulus", "expected a finite number >= 0"},
      {"y0_negative", set("/materials/cu/yield_strength", -1), "materials.cu.yield_strength", "expected a finite number >= 0"},
      {"gamma_one", set("/materials/gas/eos/gamma", 1), "materials.gas.eos.gamma", "expected a finite number > 1"},
      {"gamma_below_one", set("/materials/gas/eos/gamma", 0.5), "materials.gas.eos.gamma", "expected a finite number > 1"},
      {"beyond_mg_singularity", set("/layers/0/initial/rho", 30000), "layers[0].initial.rho", "Mie-Grueneisen singularity"},
      {"no_sound_speed", set("/layers/0/initial/p", -1e12), "layers[0].initial.p", "no real sound speed"},
      {"beyond_yield", set("/layers/0/initial/s_xx", 1e9), "layers[0].initial.s_xx", "beyond the yield surface"},
      {"fluid_with_s", [](Json& j) { at(j, "/layers/0/material") = "gas"; at(j, "/layers/0/initial/rho") = 1.0; at(j, "/layers/0/initial/s_xx") = 5.0; },
       "layers[0].initial.s_xx", "expected 0 for a fluid"},
      // Varying initial data are checked cell by cell when the mesh is built (the run stops before step 0).
      {"sine_density_negative", set("/layers/0/initial/rho", Json{{"mean", 8930}, {"amplitude", -9000}, {"wavelength", 0.02}}),
       "layers[0].initial", "expected a finite density > 0"},
      {"cfl_zero", set("/scheme/cfl", 0), "scheme.cfl", "expected a number in (0, 1]"},
      {"cfl_above_one", set("/scheme/cfl", 1.5), "scheme.cfl", "expected a number in (0, 1]"},
      {"cfl_negative", set("/scheme/cfl", -0.5), "scheme.cfl", "expected a number in (0, 1]"},
      {"cells_zero", set("/layers/0/cells", 0), "layers[0].cells", "expected an integer in [1, 1e8]"},
      {"cells_negative", set("/layers/1/cells", -5), "layers[1].cells", "expected an integer in [1, 1e8]"},
      {"t_end_zero", set("/t_end", 0), "t_end", "expected a number > 0"},
      {"t_end_negative", set("/t_end", -1e-6), "t_end", "expected a number > 0"},
      {"layers_overlap", set("/layers/1/x", Json::array({0.005, 0.02})), "layers[1].x[0]", "layers must be contiguous"},
      {"layers_gap", set("/layers/1/x", Json::array({0.015, 0.02})), "layers[1].x[0]", "layers must be contiguous"},
      {"layer_reversed", set("/layers/0/x", Json::array({0.01, 0})), "layers[0].x", "expected x0 < x1"},
      {"wavelength_zero", set("/layers/0/initial/u", Json{{"mean", 0}, {"amplitude", 1}, {"wavelength", 0}}),
       "layers[0].initial.u.wavelength", "expected a number > 0"},
      {"periodic_one_side", set("/boundaries/left/type", "periodic"), "boundaries", "periodic must be given on both sides"},
      // Unknown names.
      {"unknown_solver", set("/scheme/riemann", "roe"), "scheme.riemann", "expected"},
      {"unknown_reconstruction", set("/scheme/reconstruction", "weno5"), "scheme.reconstruction", "expected \"first-order\" or \"weno3\""},
      {"unknown_wave_speeds", set("/scheme/wave_speeds", "davis"), "scheme.wave_speeds", "expected"},
      {"unknown_time", set("/scheme/time", "rk4"), "scheme.time", "expected"},
      // A combination the scheme refuses (options_conflict): forward Euler with WENO3 is unstable.
      {"euler_with_weno3", set("/scheme/time", "euler"), "scheme.time", "euler needs scheme.reconstruction=first-order"},
      {"unknown_boundary", set("/boundaries/left/type", "open"), "boundaries.left.type", "expected \"periodic\""},
      {"unknown_eos", set("/materials/cu/eos/type", "tillotson"), "materials.cu.eos.type", "expected \"mie-gruneisen\""},
      {"unknown_builtin_material", set("/materials/cu", "unobtainium"), "materials.cu", "built-in materials are"},
      {"unknown_layer_material", set("/layers/0/material", "brass"), "layers[0].material", "not in \"materials\""},
  };
  return v;
}

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST(BadSceneBase, TheUnmutatedSceneRuns) {
  test::ScratchDir dir;
  dir.write("base.json", kBase);
  const auto r = test::run_cli({"run", dir.file("base.json"), "--out", dir.file("out.json")}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"base.json", "out.json"}));
}

TEST_P(BadScene, ExitsTwoNamingFileAndFieldAndWritesNothing) {
  const BadCase& c = GetParam();
  std::string text;
  if (c.text) {
    text = c.text;
  } else {
    io::Json j = io::Json::parse(kBase);
    c.mutate(j);
    text = j.dump(2);
  }
  test::ScratchDir dir;
  dir.write("bad.json", text);
  const std::string file = dir.file("bad.json");
  const auto r = test::run_cli({"run", file, "--out", dir.file("out.json")}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("ep1d run: error: " + file + ": "), std::string::npos) << "no file name in: " << r.err;
  if (*c.path) {
    EXPECT_NE(r.err.find(std::string(c.path) + ": "), std::string::npos) << "no path " << c.path << " in: " << r.err;
  }
  EXPECT_NE(r.err.find(c.expected), std::string::npos) << "no \"" << c.expected << "\" in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  // Nothing written: neither the output nor a temporary file.
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"bad.json"});

  // In process: the same path on the InputError (the scene is parsed, then its mesh built).
  try {
    const scheme::Scene sc = io::load_scene(file);
    (void)scheme::build_mesh(sc);
    ADD_FAILURE() << "no InputError in process";
  } catch (const InputError& e) {
    if (*c.path && std::string(c.path) != "(top level)") {
      EXPECT_EQ(e.path(), c.path);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadScene, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });

TEST(BadScene, MissingFileAndBadCommandLine) {
  test::ScratchDir dir;
  auto r = test::run_cli({"run", dir.file("nope.json"), "--out", dir.file("out.json")}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nope.json: cannot open file"), std::string::npos) << r.err;
  dir.write("base.json", kBase);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", dir.file("base.json"), "--cells", "0", "--out", dir.file("out.json")},
        {"run", dir.file("base.json"), "--cells", "1", "--out", dir.file("out.json")},  // 2 layers
        {"run", dir.file("base.json"), "--set", "scheme.riemann=roe", "--out", dir.file("out.json")},
        {"run", dir.file("base.json"), "--set", "layers[7].cells=3", "--out", dir.file("out.json")},
        {"run", dir.file("base.json"), "--frobnicate", "--out", dir.file("out.json")}}) {
    r = test::run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << args[2] << " " << args[3] << ": " << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"base.json"});
  }
}

// ---- ep1d riemann: the same contract for states (--left / --right). ----

struct BadState {
  const char* name;
  const char* state;
  const char* path;
  const char* expected;
};

class BadRiemannState : public ::testing::TestWithParam<BadState> {};

TEST_P(BadRiemannState, ExitsTwoNamingTheField) {
  const BadState& c = GetParam();
  test::ScratchDir dir;
  const std::string good = R"({"rho": 8930, "u": 0, "p": 1e5, "material": "copper"})";
  for (const char* solver : {"mhllcep", "hllce", "exact"}) {
    for (const bool left : {true, false}) {
      const auto r = test::run_cli({"riemann", "--solver", solver, "--left", left ? c.state : good, "--right",
                                    left ? good : c.state},
                                   dir);
      const std::string side = left ? "left" : "right";
      // "" : the option itself (--left: malformed JSON); "@": the state object; else a field below it.
      const std::string p = c.path;
      const std::string path = p.empty() ? "--" + side : p == "@" ? side : side + p;
      EXPECT_EQ(r.exit_code, 2) << solver << " " << side << ": " << r.err;
      EXPECT_NE(r.err.find(path + ": "), std::string::npos) << "no " << path << " in: " << r.err;
      EXPECT_NE(r.err.find(c.expected), std::string::npos) << "no \"" << c.expected << "\" in: " << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadRiemannState,
    ::testing::Values(
        BadState{"malformed", R"({"rho": 8930,)", "", "malformed JSON"},
        BadState{"not_an_object", R"([8930, 0, 1e5])", "@", "expected an object"},
        BadState{"unknown_key", R"({"rho": 8930, "u": 0, "p": 1e5, "T": 300, "material": "copper"})", ".T", "unknown key"},
        BadState{"missing_p", R"({"rho": 8930, "u": 0, "material": "copper"})", ".p", "missing required field"},
        BadState{"missing_material", R"({"rho": 8930, "u": 0, "p": 1e5})", ".material", "missing required field"},
        BadState{"u_string", R"({"rho": 8930, "u": "fast", "p": 1e5, "material": "copper"})", ".u", "expected a number"},
        BadState{"rho_zero", R"({"rho": 0, "u": 0, "p": 1e5, "material": "copper"})", ".rho", "expected a finite density > 0"},
        BadState{"rho_negative", R"({"rho": -1, "u": 0, "p": 1e5, "material": "copper"})", ".rho", "expected a finite density > 0"},
        BadState{"beyond_singularity", R"({"rho": 30000, "u": 0, "p": 1e5, "material": "copper"})", ".rho", "Mie-Grueneisen singularity"},
        BadState{"beyond_yield", R"({"rho": 8930, "u": 0, "p": 1e5, "s_xx": 1e9, "material": "copper"})", ".s_xx", "beyond the yield surface"},
        BadState{"no_sound_speed", R"({"rho": 1, "u": 0, "p": -1, "material": {"eos": {"type": "ideal-gas", "gamma": 1.4}}})", ".p", "no real sound speed"},
        BadState{"gamma_one", R"({"rho": 1, "u": 0, "p": 1, "material": {"eos": {"type": "ideal-gas", "gamma": 1}}})", ".material.eos.gamma", "expected a finite number > 1"},
        BadState{"rho0_negative", R"({"rho": 8930, "u": 0, "p": 1, "material": {"eos": {"type": "mie-gruneisen", "rho0": -1, "a0": 3940, "gamma0": 2, "s": 1.49}}})", ".material.eos.rho0", "expected a finite number > 0"},
        BadState{"a0_zero", R"({"rho": 8930, "u": 0, "p": 1, "material": {"eos": {"type": "mie-gruneisen", "rho0": 8930, "a0": 0, "gamma0": 2, "s": 1.49}}})", ".material.eos.a0", "expected a finite number > 0"},
        BadState{"mu_negative", R"({"rho": 8930, "u": 0, "p": 1, "material": {"eos": {"type": "mie-gruneisen", "rho0": 8930, "a0": 3940, "gamma0": 2, "s": 1.49}, "shear_modulus": -1}})", ".material.shear_modulus", "expected a finite number >= 0"},
        BadState{"y0_negative", R"({"rho": 8930, "u": 0, "p": 1, "material": {"eos": {"type": "mie-gruneisen", "rho0": 8930, "a0": 3940, "gamma0": 2, "s": 1.49}, "shear_modulus": 1e9, "yield_strength": -1}})", ".material.yield_strength", "expected a finite number >= 0"},
        BadState{"unknown_material", R"({"rho": 8930, "u": 0, "p": 1, "material": "brass"})", ".material", "built-in materials are"}),
    [](const ::testing::TestParamInfo<BadState>& p) { return std::string(p.param.name); });

TEST(BadRiemannCommandLine, UnknownSolverAndWaveSpeeds) {
  test::ScratchDir dir;
  const std::string good = R"({"rho": 8930, "u": 0, "p": 1e5, "material": "copper"})";
  auto r = test::run_cli({"riemann", "--solver", "roe", "--left", good, "--right", good}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--solver: "), std::string::npos) << r.err;
  r = test::run_cli({"riemann", "--solver", "mhllcep", "--wave-speeds", "davis", "--left", good, "--right", good}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--wave-speeds: "), std::string::npos) << r.err;
  r = test::run_cli({"riemann", "--solver", "mhllcep", "--left", good}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--right: missing required option"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ep1d
