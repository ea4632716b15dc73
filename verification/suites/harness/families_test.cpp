// Scene families (harness/families.hpp): the family file is strict data, generation is reproducible,
// and every member is what the family promises (a Riemann-type scene with an exact solution whose
// every constant state spans enough cells at the finest resolution, covering the classes, metals and
// impact regimes it names). The convergence checks themselves run as CLI tests (CMakeLists.txt).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "ep1d/core/error.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/harness/families.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/scene.hpp"

namespace ep1d::harness {
namespace {

const std::string kImpacts = std::string(EP1D_FAMILIES_DIR) + "/impacts.json";

const FamilySpec& spec() {
  static const FamilySpec s = load_family(kImpacts);
  return s;
}
const std::vector<FamilyMember>& members() {
  static const std::vector<FamilyMember> m = generate_family(spec());
  return m;
}

bool has_wave(const exact::ExactSolution& sol, exact::WaveKind k) {
  for (const auto& w : sol.waves())
    if (w.kind == k) return true;
  return false;
}

TEST(Families, GenerationIsReproducibleAndTheSeedMatters) {
  const auto again = generate_family(spec());
  ASSERT_EQ(again.size(), members().size());
  for (std::size_t k = 0; k < again.size(); ++k) {
    EXPECT_EQ(again[k].name, members()[k].name);
    EXPECT_EQ(again[k].scene.dump(), members()[k].scene.dump()) << again[k].name;
  }
  FamilySpec other = spec();
  other.seed += 1;
  const auto shifted = generate_family(other);
  std::size_t same = 0;
  for (std::size_t k = 0; k < std::min(shifted.size(), again.size()); ++k) same += shifted[k].scene.dump() == again[k].scene.dump();
  EXPECT_LT(same, again.size() / 2) << "another seed draws other members";
}

TEST(Families, EveryMemberIsARiemannSceneWithWidePlateausAtTheFinestResolution) {
  const std::size_t finest = spec().tier("full").cells.back();
  for (const FamilyMember& m : members()) {
    SCOPED_TRACE(m.name);
    scheme::Scene s = io::parse_scene(m.scene);  // strict data: the scene parser accepts it
    scheme::scale_cells(s, finest);
    const ExactReference ref = exact_reference(s);  // one event, waves inside the domain until t_end
    EXPECT_GE(m.narrowest_plateau, spec().min_plateau_cells);
    EXPECT_GE(plateau_regions(ref).size(), 2u);
  }
}

TEST(Families, TheFamilyCoversItsMetalsClassesAndImpactRegimes) {
  std::set<std::string> metals, classes;
  bool elastic_only = false, plastic = false, overdriven = false, fan = false;
  for (const FamilyMember& m : members()) {
    metals.insert(m.left);
    if (!m.right.empty()) metals.insert(m.right);
    classes.insert(std::string(name_of(m.klass)));
    const ExactReference ref = exact_reference(io::parse_scene(m.scene));
    const auto& sol = ref.solution;
    if (m.klass == FamilyClass::impact && m.speed == "elastic") {
      // Below v_HEL: elastic waves only.
      EXPECT_FALSE(has_wave(sol, exact::WaveKind::plastic_shock) || has_wave(sol, exact::WaveKind::overdriven_shock)) << m.name;
      elastic_only = true;
    }
    if (m.klass == FamilyClass::impact && m.speed == "above-hel") {
      EXPECT_TRUE(has_wave(sol, exact::WaveKind::plastic_shock)) << m.name;
      plastic = true;
    }
    if (m.klass == FamilyClass::impact && m.speed == "overdriven") {
      EXPECT_TRUE(has_wave(sol, exact::WaveKind::overdriven_shock)) << m.name;
      overdriven = true;
    }
    fan = fan || has_wave(sol, exact::WaveKind::elastic_rarefaction) || has_wave(sol, exact::WaveKind::plastic_rarefaction);
  }
  metals.erase("water");
  EXPECT_GE(metals.size(), 8u) << "the family spans at least eight metals";
  EXPECT_EQ(classes.size(), spec().classes.size() + 1) << "every class has members (impacts included)";
  EXPECT_TRUE(elastic_only && plastic && overdriven) << "elastic-only, above-HEL and overdriven impacts";
  EXPECT_TRUE(fan) << "releases: elastic and plastic fans";
}

TEST(Families, SampleTakesTheEndsAndSpreadsEvenly) {
  const auto s = sample_members(members(), 5);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s.front().name, members().front().name);
  EXPECT_EQ(s.back().name, members().back().name);
  EXPECT_EQ(sample_members(members(), members().size() + 3).size(), members().size());
}

TEST(Families, TheFamilyFileIsStrictData) {
  const io::Json good = io::read_json_file(kImpacts);
  const auto rejects = [&](const std::function<void(io::Json&)>& edit, const std::string& field) {
    io::Json j = good;
    edit(j);
    try {
      (void)parse_family(j, "");
      ADD_FAILURE() << "accepted a family with a bad " << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  rejects([](io::Json& j) { j["colour"] = "red"; }, "colour");
  rejects([](io::Json& j) { j["materials"][0] = "aluminum"; }, "materials[0]");
  rejects([](io::Json& j) { j["classes"][0] = "implosion"; }, "classes[0]");
  rejects([](io::Json& j) { j["impact_speeds"][0] = "fast"; }, "impact_speeds[0]");
  rejects([](io::Json& j) { j["tiers"]["full"]["cells"] = {800, 400}; }, "tiers.full.cells");
  rejects([](io::Json& j) { j["tiers"]["fast"]["criteria"].erase("order_u"); }, "order_u");
  rejects([](io::Json& j) { j["t_end"] = -1.0; }, "t_end");
  rejects([](io::Json& j) {
    j["shortfalls"] = io::Json::array({{{"tier", "full"}, {"member", "impact/*"}, {"criterion", "yield"}, {"region", 2},
                                        {"bound", 1.0}, {"measured", 0.5}, {"reason", ""}}});
  }, "reason");
  rejects([](io::Json& j) {
    j["shortfalls"] = io::Json::array({{{"tier", "full"}, {"member", "impact/*"}, {"criterion", "plateau"}, {"bound", 1.0},
                                        {"measured", 0.5}, {"reason", "r"}}});
  }, "shortfalls[0].region");
  rejects([](io::Json& j) {
    j["shortfalls"] = io::Json::array({{{"tier", "full"}, {"member", "impact/*"}, {"criterion", "plateau"}, {"region", -1},
                                        {"bound", 1.0}, {"measured", 0.5}, {"reason", "r"}}});
  }, "shortfalls[0].region");
  rejects([](io::Json& j) {
    j["shortfalls"] = io::Json::array({{{"tier", "full"}, {"member", "impact/*"}, {"criterion", "order_u"}, {"region", 1},
                                        {"bound", 0.7}, {"measured", 0.75}, {"reason", "r"}}});
  }, "shortfalls[0].region");
  rejects([](io::Json& j) {
    j["shortfalls"] = io::Json::array({{{"tier", "full"}, {"member", "impact/*"}, {"criterion", "speed"}, {"bound", 1.0},
                                        {"measured", 0.5}, {"reason", "r"}}});
  }, "criterion");
  rejects([](io::Json& j) { j["tiers"]["deep"]["members"] = io::Json::array(); }, "tiers.deep.members");
  rejects([](io::Json& j) { j["tiers"]["deep"]["members"][0] = 300; }, "tiers.deep.members[0]");
  rejects([](io::Json& j) { j["tiers"]["deep"]["sample"] = 3; }, "tiers.deep.members");
  rejects([](io::Json& j) { j["tiers"]["full"]["sample"] = 3; }, "tiers.full.sample");
  rejects([](io::Json& j) { j["tiers"]["full"]["members"] = {"impact/steel-304-nickel/300"}; }, "tiers.full.members");
  rejects([](io::Json& j) {
    j["shortfalls"] = io::Json::array({{{"tier", "deeper"}, {"member", "impact/*"}, {"criterion", "yield"}, {"bound", 1.0},
                                        {"measured", 0.5}, {"reason", "r"}}});
  }, "shortfalls[0].tier");
}

// A miss as check_member records one (no field, as_strain = value).
CriterionMiss miss(std::string criterion, std::string where, std::optional<std::size_t> region, double value, double bound,
                   bool known = false) {
  CriterionMiss m;
  m.criterion = std::move(criterion);
  m.where = std::move(where);
  m.region = region;
  m.value = value;
  m.bound = bound;
  m.known = known;
  m.as_strain = value;
  return m;
}

// A shortfall excuses one miss: its tier, its member (or class), its criterion and, for a plateau,
// falling or yield miss, its region, within its bound. A member's regions fail for different
// reasons; a bound set by its worst region must not excuse a regression in another.
TEST(Families, AShortfallExcusesOnlyItsTierMemberCriterionRegionAndBound) {
  const Shortfall s{"full", "separation/lead-beryllium/0", "plateau", 2, 1e-3, 6e-4, "r"};
  const CriterionMiss at = miss("plateau", "region 2", 2, 9e-4, 1e-4);
  EXPECT_TRUE(excuses(s, "full", "separation/lead-beryllium/0", at));
  EXPECT_TRUE(excuses(s, "full", "separation/lead-beryllium/0", miss("plateau", "region 2", 2, 1e-3, 1e-4)));  // at the bound
  EXPECT_FALSE(excuses(s, "full", "separation/lead-beryllium/0", miss("plateau", "region 2", 2, 1.1e-3, 1e-4)));
  EXPECT_FALSE(excuses(s, "full", "separation/lead-beryllium/0", miss("plateau", "region 1", 1, 9e-4, 1e-4)));
  EXPECT_FALSE(excuses(s, "full", "separation/lead-beryllium/0", miss("yield", "region 2", 2, 9e-4, 1e-3)));
  EXPECT_FALSE(excuses(s, "deep", "separation/lead-beryllium/0", at));
  EXPECT_FALSE(excuses(s, "full", "separation/lead-beryllium/1", at));
  Shortfall cls = s;
  cls.member = "separation/*";
  EXPECT_TRUE(excuses(cls, "full", "separation/lead-beryllium/1", at));
  EXPECT_FALSE(excuses(cls, "full", "impact/lead-beryllium/300", at));
  const Shortfall order{"full", "impact/tungsten-copper/elastic", "order_sigma", std::nullopt, 0.75, 0.8, "r"};
  EXPECT_TRUE(excuses(order, "full", "impact/tungsten-copper/elastic", miss("order_sigma", "sigma", std::nullopt, 0.76, 0.8)));
  EXPECT_FALSE(excuses(order, "full", "impact/tungsten-copper/elastic", miss("order_sigma", "sigma", std::nullopt, 0.74, 0.8)));
  const Shortfall falling{"fast", "metal-fluid/water-copper/1", "falling", 3, 0.0, 4.6e-4, "r"};
  EXPECT_TRUE(excuses(falling, "fast", "metal-fluid/water-copper/1", miss("falling", "region 3", 3, 4.6e-4, 0.0)));
  EXPECT_FALSE(excuses(falling, "fast", "metal-fluid/water-copper/1", miss("falling", "region 2", 2, 4.6e-4, 0.0)));
}

// With s_xx read as strain a plateau or yield miss counts when its as_strain exceeds the plateau
// bound, a falling miss when its as_strain is above the floor under which falling is not asked (a
// tenth of the bound); an order miss always counts, and a member that did not run is never clean.
TEST(Families, ReadingSxxAsStrainExcusesOnlyMissesWhoseStrainIsWithinThePlateauBound) {
  const FamilyCriteria crit;  // plateau_max 1e-4
  MemberCheck c;
  EXPECT_FALSE(c.clean_with_s_as_strain(crit));  // no study
  c.study = StudyResult{};
  EXPECT_TRUE(c.clean_with_s_as_strain(crit));
  const auto with_strain = [](CriterionMiss m, double as_strain) {
    m.as_strain = as_strain;
    return m;
  };
  // Beryllium behind a 1000 m/s shock: a yield deficit of 2.9e-3 is a strain of 2.9e-3 / 915.
  c.misses = {with_strain(miss("yield", "region 2", 2, 2.9e-3, 1e-3), 2.9e-3 / 915.0),
              with_strain(miss("plateau", "region 2", 2, 2.9e-3, 1e-4), 1e-4)};  // at the bound
  EXPECT_TRUE(c.clean_with_s_as_strain(crit));
  c.misses.push_back(with_strain(miss("plateau", "region 3", 3, 2e-4, 1e-4), 2e-4));  // u: the same as strain
  EXPECT_FALSE(c.clean_with_s_as_strain(crit));
  c.misses.pop_back();
  c.misses.push_back(with_strain(miss("falling", "region 1", 1, 5e-5, 0.0), 9e-6));
  EXPECT_TRUE(c.clean_with_s_as_strain(crit));
  c.misses.back().as_strain = 1.1e-5;
  EXPECT_FALSE(c.clean_with_s_as_strain(crit));
  c.misses.pop_back();
  c.misses.push_back(miss("order_s_xx", "s_xx", std::nullopt, 0.37, 0.5));
  EXPECT_FALSE(c.clean_with_s_as_strain(crit));
}

// A shortfall that concerns no miss of a whole tier's run is stale (its member got better), whether
// or not another miss of the same member or criterion is excused; one that concerns a miss is not,
// even when that miss exceeds its bound (that miss fails on its own).
TEST(Families, AShortfallThatConcernsNoMissIsStale) {
  FamilySpec fam = spec();
  const std::string lb = "separation/lead-beryllium/0";
  fam.shortfalls = {{"full", lb, "plateau", 2, 1e-3, 6e-4, "a"},
                    {"full", lb, "plateau", 1, 1e-2, 6e-3, "b"},
                    {"full", lb, "yield", 1, 1e-2, 6e-3, "c"},
                    {"fast", lb, "plateau", 2, 1e-3, 6e-4, "d"},
                    {"full", "impact/*", "order_s_xx", std::nullopt, 0.3, 0.35, "e"}};
  MemberCheck c;
  c.member = lb;
  c.misses = {miss("plateau", "region 2", 2, 5e-3, 1e-4), miss("yield", "region 1", 1, 2e-3, 1e-3, true)};
  MemberCheck i;
  i.member = "impact/tantalum-beryllium/overdriven";
  i.misses = {miss("order_s_xx", "s_xx", std::nullopt, 0.34, 0.5, true)};
  const auto stale = stale_shortfalls(fam, fam.tier("full"), {c, i});
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0].reason, "b");  // region 1's plateau: no miss there now
  EXPECT_TRUE(stale_shortfalls(fam, fam.tier("full"), {c}).size() == 2u);  // and the class's order one
}

// The report lists the default's shortfalls under their diagnoses, each reason once, from the
// family file (their one home): no shortfall is dropped, and each shows its region.
TEST(Families, TheShortfallListGroupsEveryShortfallUnderItsReasonOnce) {
  const std::string md = shortfalls_markdown(spec());
  std::set<std::string> reasons;
  for (const Shortfall& s : spec().shortfalls) reasons.insert(s.reason);
  for (const std::string& r : reasons) {
    const auto at = md.find(r);
    ASSERT_NE(at, std::string::npos) << r;
    EXPECT_EQ(md.find(r, at + 1), std::string::npos) << "listed twice: " << r;
  }
  std::size_t items = 0;
  for (std::size_t at = md.find("\n   - "); at != std::string::npos; at = md.find("\n   - ", at + 1)) ++items;
  EXPECT_EQ(items, spec().shortfalls.size());
  for (const Shortfall& s : spec().shortfalls) {
    std::string item = "   - " + s.tier + ", `" + s.member + "`, " + s.criterion;
    if (s.region) item += ", region " + std::to_string(*s.region);
    EXPECT_NE(md.find(item + ":"), std::string::npos) << item;
  }
}

// The deep tier names members past the full tier's finest N; every name must be a member, and a
// name that is not one is an error naming the entry, not a silently shorter tier.
TEST(Families, TheDeepTierNamesMembersOfTheFamilyPastTheFullTiersFinestN) {
  const FamilyTier& deep = spec().tier("deep");
  EXPECT_GT(deep.cells.back(), spec().tier("full").cells.back());
  const auto run = tier_members(members(), deep);
  ASSERT_EQ(run.size(), deep.members.size());
  for (std::size_t i = 0; i < run.size(); ++i) EXPECT_EQ(run[i].name, deep.members[i]);
  FamilyTier wrong = deep;
  wrong.members.back() = "impact/lead-gold/300";
  try {
    (void)tier_members(members(), wrong);
    ADD_FAILURE() << "accepted a deep tier naming no member";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tiers.deep.members[" + std::to_string(wrong.members.size() - 1) + "]"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ep1d::harness
