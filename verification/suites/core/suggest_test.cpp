// The nearest-name helper (core/suggest.hpp): the distance, what is close enough, ties.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "ep1d/core/options.hpp"
#include "ep1d/core/suggest.hpp"

namespace ep1d {
namespace {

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

}  // namespace
}  // namespace ep1d
