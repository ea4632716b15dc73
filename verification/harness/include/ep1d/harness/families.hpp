// ep1d/harness/families.hpp — scene families: generated, seeded, reproducible Riemann-type scenes,
// each with its exact solution, and the checks that a scheme converges on every member.
//
// Why. A scheme tuned on a handful of scenes can converge to wrong states on the impacts it was not
// shown. A family sweeps what a user meets: metal pairs spanning the field (soft and weak lead,
// hard tungsten and molybdenum, light and stiff beryllium, iron-group, copper, aluminium,
// tantalum), impact velocities from elastic-only through the Hugoniot elastic limit to overdriven,
// states pre-stressed inside and on the yield surface, separating releases, free-surface releases of
// pre-stressed bars, a metal against a stiffened-gas fluid.
//
// A family file (verification/families/*.json) is strict data:
//   {"name", "description", "seed", "materials": [built-in names], "impact_pairs": K,
//    "impact_speeds": ["elastic", "above-hel", "300", "1000", "overdriven"], "per_class": M,
//    "classes": ["prestressed-inside", ...], "min_plateau_cells": 20, "t_end": 1e-6,
//    "tiers": {"full": {"cells": [400, 800, 1600, 3200], "criteria": {...}},
//              "fast": {"cells": [...], "sample": K, "criteria": {...}},
//              "deep": {"cells": [..., 6400], "members": [names], "criteria": {...}}},
//    "shortfalls": [{"tier", "member", "criterion", ["region",] "bound", "measured", "reason"}]}
// criteria: {"plateau_max", "yield_deficit_max", "order_u", "order_sigma", "order_s_xx"}. A tier is
// a ladder (and, for a sample of the family, its size) with the promises the default scheme keeps
// on it: "full" is the whole family to the finest resolution (the slow tier of the suite), "fast"
// a sample on a short ladder (the fast tier), and the optional "deep" named members past the full
// tier's finest N (the slow tier): a defect that sets in after a fixed number of cells of shock
// travel shows only there (a plateau that falls to N = 3200 and rises at 6400). A shortfall is a measured, explained exception for one
// member ("impact/*" for a whole class) in one tier, with the looser bound it is held to, so it
// still guards against a regression. A plateau, falling or yield shortfall names the region (the
// exact solution's constant state, by index) it excuses: a member's regions fail for different
// reasons, and a bound set by its worst region must not hide a regression in another.
//
// Members. The seed draws K ordered impact pairs from the material list, each crossed with every
// impact speed; then M members of each other class, their materials and states drawn from the same
// stream. Speeds are set from each pair's acoustic Hugoniot-elastic-limit speed v_HEL (the impact
// velocity at which the weaker side's elastic wave reaches the yield surface: sigma_HEL = rho c^2
// Y0 / (2 mu), v_HEL = sigma_HEL (Z_L + Z_R) / (Z_L Z_R), Z = rho c, c the elastic speed (3.5)):
// "elastic" 0.5 v_HEL, "above-hel" 2 v_HEL, "300" and "1000" m/s, "overdriven" 1.25 times the lowest
// speed at which a plastic shock overtakes its precursor (found with the exact solver). Every member
// is validated with the exact solver: a Riemann-type scene whose waves stay inside the domain until
// t_end (each side 1.25 times the distance its fastest wave travels) and whose every constant state
// spans at least min_plateau_cells cells at the finest resolution; a draw that fails is drawn again.
// The random stream is a 64-bit Mersenne twister mapped to [0, 1) by its top 53 bits, so a family is
// the same on every platform.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ep1d/harness/study.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::harness {

enum class FamilyClass { impact, prestressed_inside, prestressed_on_yield, separation, free_surface, metal_fluid };
inline constexpr std::array<Choice<FamilyClass>, 6> kFamilyClasses{{
    {"impact", FamilyClass::impact, "a metal flyer onto a metal target at rest (material pair x impact speed)"},
    {"prestressed-inside", FamilyClass::prestressed_inside, "an impact between states pre-stressed inside the yield surface (|s| = Y0/3)"},
    {"prestressed-on-yield", FamilyClass::prestressed_on_yield, "an impact or release between states on the yield surface (|s| = 2Y0/3)"},
    {"separation", FamilyClass::separation, "two compressed metals moving apart: elastic and plastic releases, sigma* above cavitation"},
    {"free-surface", FamilyClass::free_surface, "a pre-stressed bar released at a free surface (half problem)"},
    {"metal-fluid", FamilyClass::metal_fluid, "a metal against stiffened-gas water (Saurel-Abgrall: gamma 4.4, p_inf 6e8 Pa)"},
}};
constexpr std::span<const Choice<FamilyClass>> choices(FamilyClass) noexcept { return kFamilyClasses; }
constexpr std::string_view choice_kind(FamilyClass) noexcept { return "family class"; }

/// The promises of a family for the default scheme (see the file comment).
struct FamilyCriteria {
  double plateau_max = 1e-4;        ///< worst plateau error at the finest N
  double yield_deficit_max = 1e-3;  ///< 1 - |s| / (2 Y0 / 3) behind plastic waves, at the finest N
  double order_u = 0.8, order_sigma = 0.8, order_s_xx = 0.5;  ///< fitted L1 orders over the ladder
};

/// A measured exception to the criteria for one member (or "*" for every member of a class:
/// "impact/*"), with the looser bound it is held to.
struct Shortfall {
  std::string tier;
  std::string member;
  std::string criterion;  ///< "plateau", "falling", "yield", "order_u", "order_sigma", "order_s_xx"
  std::optional<std::size_t> region;  ///< the region a plateau, falling or yield shortfall excuses
  double bound = 0.0;
  double measured = 0.0;
  std::string reason;
};

struct FamilyTier {
  std::string name;                 ///< "full", "fast", "deep"
  std::vector<std::size_t> cells;   ///< the ladder, coarse to fine
  std::size_t sample = 0;           ///< 0: every member; else sample_members(k)
  std::vector<std::string> members; ///< empty: every member (or the sample); else these, by name
  FamilyCriteria criteria;
};

struct FamilySpec {
  std::string name, description;
  std::uint64_t seed = 0;
  std::vector<std::string> materials;
  std::size_t impact_pairs = 0;
  std::vector<std::string> impact_speeds;
  std::size_t per_class = 0;
  std::vector<FamilyClass> classes;
  std::size_t min_plateau_cells = 20;  ///< at the full tier's finest resolution
  double t_end = 1e-6;
  std::vector<FamilyTier> tiers;       ///< "full" first
  std::vector<Shortfall> shortfalls;
  [[nodiscard]] const FamilyTier* find_tier(std::string_view name) const noexcept;  ///< nullptr if absent
  [[nodiscard]] const FamilyTier& tier(const std::string& name) const;  ///< InputError naming --tier if absent
};

/// Strict parse (InputError naming the field).
[[nodiscard]] FamilySpec parse_family(const io::Json& j, const std::string& path);
[[nodiscard]] FamilySpec load_family(const std::string& file);

struct FamilyMember {
  std::string name;       ///< "impact/tungsten-beryllium/1000"
  FamilyClass klass = FamilyClass::impact;
  std::string left, right;  ///< material names (right empty for a half problem)
  std::string speed;        ///< the impact speed label, or a description of the state
  double velocity = 0.0;    ///< the velocity difference that drives the problem (m/s)
  io::Json scene;           ///< the scene document (io::parse_scene reads it)
  std::size_t narrowest_plateau = 0;  ///< cells of the narrowest constant state at the finest N
};

/// Every member, deterministic in the spec (seed included).
[[nodiscard]] std::vector<FamilyMember> generate_family(const FamilySpec& spec);
/// k members spread evenly over the list (the first, the last, and evenly between): the fast tier's
/// sample of a family.
[[nodiscard]] std::vector<FamilyMember> sample_members(const std::vector<FamilyMember>& members, std::size_t k);
/// The members a tier runs: its sample, or its named members (InputError naming the
/// tiers.NAME.members entry that names no member of the family), or all.
[[nodiscard]] std::vector<FamilyMember> tier_members(const std::vector<FamilyMember>& members, const FamilyTier& tier);

/// One criterion that a member's study missed.
struct CriterionMiss {
  std::string criterion;
  std::string where;     ///< "region 2 (left, plastic-shock / contact)", "u", ...
  std::optional<std::size_t> region;  ///< the plateau's region (plateau, falling and yield misses)
  double value = 0.0, bound = 0.0;
  bool known = false;    ///< within a recorded shortfall's bound
  std::optional<Field> field;  ///< a plateau or falling miss: the field of its worst error
  /// The value with s_xx read as the strain of its error (plateau.hpp, PlateauError::worst_as_strain;
  /// a yield deficit times the region's yield_strain); the value itself for the other criteria.
  double as_strain = 0.0;
};

/// Whether shortfall `s` excuses `miss` in member `member` of tier `tier`: the same tier, member (or
/// its class, "impact/*"), criterion and region, and the miss's value within the shortfall's bound
/// (an order at or above it; a falling miss whenever the rest matches).
[[nodiscard]] bool excuses(const Shortfall& s, std::string_view tier, std::string_view member, const CriterionMiss& miss);

struct MemberCheck {
  std::string member;
  std::optional<StudyResult> study;  ///< empty when the run failed
  std::string error;                 ///< why it failed to run
  std::vector<CriterionMiss> misses;
  double worst_plateau = 0.0;        ///< at the finest N
  double worst_yield_deficit = 0.0;  ///< at the finest N (0 if no plastic region)
  double order_u = 0.0, order_sigma = 0.0, order_s_xx = 0.0;
  [[nodiscard]] bool passed() const noexcept;  ///< ran, and every miss is a known shortfall
  /// Ran, and would meet every criterion if s_xx were read as strain: each plateau and yield miss
  /// has as_strain <= criteria.plateau_max (the bound on rho, itself a strain), each falling miss
  /// as_strain below the floor under which falling is not asked; the orders as they are. A
  /// measurement for the report, not a criterion (plateau.hpp, "The same s_xx error as a strain").
  [[nodiscard]] bool clean_with_s_as_strain(const FamilyCriteria& criteria) const noexcept;
};

/// The shortfalls of `tier` that concern none of `checks`' misses (no miss of their member, criterion
/// and region, within the bound or not). Once the whole tier has run with the default scheme on its
/// own ladder these are stale: the member got better, and the recorded bound would excuse a
/// regression back to it. `ep1d family check` fails on them (re-record with record_shortfalls.py).
[[nodiscard]] std::vector<Shortfall> stale_shortfalls(const FamilySpec& spec, const FamilyTier& tier,
                                                      const std::vector<MemberCheck>& checks);

/// Runs one member's ladder (the tier's, or `cells` when given) with the `sets` applied and checks it
/// against the tier's criteria and shortfalls (which are the default scheme's: with `sets`, or with
/// another ladder, the misses are reported and none is "known").
[[nodiscard]] MemberCheck check_member(const FamilyMember& m, const FamilySpec& spec, const FamilyTier& tier,
                                       const std::vector<std::string>& sets, const std::vector<std::size_t>& cells,
                                       unsigned threads);

[[nodiscard]] io::OrderedJson to_json(const MemberCheck& c);
/// A shortfall as its file records it: tier, member, criterion, region (when it has one), bound,
/// measured value and reason.
[[nodiscard]] io::OrderedJson to_json(const Shortfall& s);
/// What a shortfall concerns, for a Markdown line: "tier, `member`, criterion" and ", region k".
[[nodiscard]] std::string label(const Shortfall& s);
/// The family's recorded shortfalls as a Markdown list, one item per diagnosis (reason, in the order
/// of the file) with the tier, member, criterion, region, measured value and bound of each.
[[nodiscard]] std::string shortfalls_markdown(const FamilySpec& spec);
/// A Markdown table of the members' checks.
[[nodiscard]] std::string family_markdown(const std::vector<MemberCheck>& checks);

/// Progress of a long sweep on a terminal: "runs done / runs (percent), time left" on one line of
/// stderr, rewritten in place; silent when stderr is not a terminal.
class Progress {
 public:
  Progress(std::string what, std::size_t total);
  void advance(std::size_t done = 1);
  void finish();

 private:
  std::string what_;
  std::size_t total_, done_ = 0;
  double start_;
  bool tty_;
};

}  // namespace ep1d::harness
