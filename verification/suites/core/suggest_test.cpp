// The nearest-name helper (core/suggest.hpp) and its use by every lookup of a name in a fixed set
// of the library: a registry choice, a built-in material, an EOS type, a JSON key, a layer's
// material.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/core/material.hpp"
#include "ep1d/core/options.hpp"
#include "ep1d/core/suggest.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

bool ends_with(const std::string& s, std::string_view tail) { return s.size() >= tail.size() && s.ends_with(tail); }

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndTranspositions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("aluminum", "aluminium"), 1u);   // insertion
  EXPECT_EQ(edit_distance("aluminium", "aluminum"), 1u);   // deletion
  EXPECT_EQ(edit_distance("hllcd", "hllce"), 1u);          // substitution
  EXPECT_EQ(edit_distance("hlcle", "hllce"), 1u);          // adjacent transposition
  EXPECT_EQ(edit_distance("wieghts", "weights"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  // Optimal string alignment, not the unrestricted distance: "ca" -> "ac" -> "abc" edits "ac" twice.
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);
}

TEST(EditDistance, IgnoresTheCaseOfLetters) {
  EXPECT_EQ(edit_distance("Copper", "copper"), 0u);
  EXPECT_EQ(edit_distance("MHLLCEP", "mhllcep"), 0u);
  EXPECT_EQ(edit_distance("Steel_304", "steel-304"), 1u);  // '_' and '-' differ: not letters
}

TEST(NearestName, OffersOnlyCloseNames) {
  const std::array<std::string_view, 4> names{"copper", "aluminium", "lead", "steel-304"};
  EXPECT_EQ(nearest_name("aluminum", names), "aluminium");
  EXPECT_EQ(nearest_name("Copper", names), "copper");
  EXPECT_EQ(nearest_name("coper", names), "copper");
  EXPECT_EQ(nearest_name("steel304", names), "steel-304");
  // Nonsense and names that share only a few letters get nothing.
  EXPECT_FALSE(nearest_name("unobtainium", names));
  EXPECT_FALSE(nearest_name("gold", names));
  EXPECT_FALSE(nearest_name("brass", names));
  EXPECT_FALSE(nearest_name("", names));
  // The budget grows with the length: max(1, |name| / 3) edits.
  EXPECT_EQ(nearest_name("alumnum", names), "aluminium");  // 2 edits, 7 letters
  EXPECT_FALSE(nearest_name("lad", std::array<std::string_view, 1>{"lxadd"}));  // 2 edits, 3 letters
}

TEST(NearestName, NeverOffersAOneLetterReplacement) {
  const std::array<std::string_view, 4> keys{"rho", "u", "p", "s_xx"};
  EXPECT_FALSE(nearest_name("T", keys));   // 1 edit from "u" and "p", but that is all of it
  EXPECT_EQ(nearest_name("uu", keys), "u");
  EXPECT_EQ(nearest_name("U", keys), "u");
}

TEST(NearestName, TiesGoToTheFirstCandidate) {
  EXPECT_EQ(nearest_name("abcx", std::vector<std::string_view>{"abcd", "abce"}), "abcd");
  EXPECT_EQ(nearest_name("abcx", std::vector<std::string_view>{"abce", "abcd"}), "abce");
  // A nearer one later in the order still wins (7 letters: a budget of 2 edits).
  EXPECT_EQ(nearest_name("abcdefg", std::vector<std::string_view>{"abcdxyg", "abcdefx", "abcdefgx"}), "abcdefx");
}

TEST(NearestName, ProjectsTableEntries) {
  EXPECT_EQ(nearest_name("z-sqared", kWenoWeights, &Choice<WenoWeights>::name), "z-squared");
  // "z" and "z4" are both one edit from "z5": the table's order decides.
  EXPECT_EQ(nearest_name("z5", kWenoWeights, &Choice<WenoWeights>::name), "z");
  EXPECT_EQ(nearest_name("z44", kWenoWeights, &Choice<WenoWeights>::name), "z4");
}

TEST(DidYouMean, SaysItTheSameWayEverywhere) {
  const std::array<std::string_view, 2> names{"solver", "wave-speeds"};
  EXPECT_EQ(did_you_mean("sovler", names), "; did you mean \"solver\"?");
  EXPECT_EQ(did_you_mean("sovler", names, std::identity{}, "--"), "; did you mean \"--solver\"?");
  EXPECT_EQ(did_you_mean("frobnicate", names), "");
}

// ---- End to end: each lookup of the library appends the suggestion after its list ----------------

TEST(Suggestions, RegistryChoice) {
  const std::string m = test::input_error_message([] { (void)parse_choice<RiemannSolverKind>("hllc", "scheme.riemann"); });
  EXPECT_EQ(m, "scheme.riemann: unknown riemann solver \"hllc\"; expected \"mhllcep\", \"hllce\", \"exact\", \"hll\" or \"rusanov\"; "
               "did you mean \"hllce\"?");
  EXPECT_TRUE(ends_with(test::input_error_message([] { (void)parse_choice<WaveSpeeds>("plastic_aware", "--wave-speeds"); }),
                        "; did you mean \"plastic-aware\"?"));
  // Far from every choice: the list alone.
  EXPECT_EQ(test::input_error_message([] { (void)parse_choice<RiemannSolverKind>("roe", "--solver"); }),
            "--solver: unknown riemann solver \"roe\"; expected \"mhllcep\", \"hllce\", \"exact\", \"hll\" or \"rusanov\"");
}

TEST(Suggestions, BuiltInMaterial) {
  const std::string m = test::input_error_message([] { (void)builtin_material("aluminum", "left.material"); });
  EXPECT_EQ(m.rfind("left.material: unknown material \"aluminum\"; built-in materials are \"copper\"", 0), 0u) << m;
  EXPECT_TRUE(ends_with(m, "or give an object {\"eos\": {...}, \"shear_modulus\", \"yield_strength\"}; "
                           "did you mean \"aluminium\"?")) << m;
  EXPECT_TRUE(ends_with(test::input_error_message([] { (void)builtin_material("Tungsten", "m"); }),
                        "; did you mean \"tungsten\"?"));
  EXPECT_EQ(test::input_error_message([] { (void)builtin_material("gold", "m"); }).find("did you mean"), std::string::npos);
}

TEST(Suggestions, EosType) {
  const std::string m = test::input_error_message(
      [] { (void)io::parse_eos(io::Json::parse(R"({"type": "ideal_gas", "gamma": 1.4})"), "materials.air.eos"); });
  EXPECT_EQ(m, "materials.air.eos.type: unknown EOS type \"ideal_gas\"; expected \"mie-gruneisen\", \"ideal-gas\" or "
               "\"stiffened-gas\"; did you mean \"ideal-gas\"?");
}

TEST(Suggestions, JsonKeyIncludingAbsentOptionalOnes) {
  // "yield_strength" is optional and absent: it is still a key known here, and the nearest.
  const std::string m = test::input_error_message([] {
    (void)io::parse_material(io::Json::parse(R"({"eos": {"type": "ideal-gas", "gamma": 1.4}, "yeild_strength": 1})"), "m");
  });
  EXPECT_EQ(m, "m.yeild_strength: unknown key (known here: eos, shear_modulus, yield_strength); "
               "did you mean \"yield_strength\"?");
  // A scene's scheme block, through --set (the path names the key as written).
  const io::Json piston = io::read_json_file(std::string(EP1D_SCENES_DIR) + "/piston.json");
  io::Json doc = piston;
  io::apply_set(doc, "scheme.wieghts=liu");
  const std::string s = test::input_error_message([&] { (void)io::parse_scene(doc); });
  EXPECT_EQ(s.rfind("scheme.wieghts: unknown key (known here: ", 0), 0u) << s;
  EXPECT_TRUE(ends_with(s, "; did you mean \"weights\"?")) << s;
  // A one-letter stray key gets the list alone.
  const io::Json state = io::Json::parse(R"({"u": 1, "T": 300})");
  EXPECT_EQ(test::input_error_message([&] {
              io::ObjectReader r(state, "left");
              (void)r.number("u");
              (void)r.find("p");
              r.finish();
            }),
            "left.T: unknown key (known here: p, u)");
}

TEST(Suggestions, LayerMaterialFromTheScenesTable) {
  io::Json doc = io::read_json_file(std::string(EP1D_SCENES_DIR) + "/piston.json");
  const std::string known = doc["materials"].begin().key();
  io::apply_set(doc, "layers[0].material=" + known + "x");
  const std::string m = test::input_error_message([&] { (void)io::parse_scene(doc); });
  EXPECT_EQ(m, "layers[0].material: unknown material \"" + known + "x\" (not in \"materials\"); did you mean \"" + known + "\"?");
}

}  // namespace
}  // namespace ep1d

namespace ep1d {
namespace {

TEST(NameList, QuotesAndJoinsKnownNamesForAMessage) {
  const std::vector<std::string> none, one{"a"}, two{"a", "b"}, three{"full", "fast", "tiny"};
  EXPECT_EQ(name_list(none), "");
  EXPECT_EQ(name_list(one), "\"a\"");
  EXPECT_EQ(name_list(two), "\"a\" or \"b\"");
  EXPECT_EQ(name_list(three), "\"full\", \"fast\" or \"tiny\"");
  struct Entry {
    std::string_view name;
  };
  const Entry table[] = {{"cells"}, {"set"}};
  EXPECT_EQ(name_list(table, &Entry::name, "--"), "\"--cells\" or \"--set\"");
}

}  // namespace
}  // namespace ep1d
