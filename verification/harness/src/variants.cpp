#include "ep1d/harness/variants.hpp"

#include <array>

#include "ep1d/core/error.hpp"
#include "ep1d/core/suggest.hpp"

namespace ep1d::harness {
namespace {

using Sets = std::string_view;

constexpr std::array<Sets, 0> kNone{};
constexpr std::array<Sets, 1> kMhllcep{"scheme.riemann=mhllcep"};
constexpr std::array<Sets, 1> kHllce{"scheme.riemann=hllce"};
constexpr std::array<Sets, 3> kMhllcepFirst{"scheme.riemann=mhllcep", "scheme.reconstruction=first-order",
                                            "scheme.time=euler"};
constexpr std::array<Sets, 3> kHllceFirst{"scheme.riemann=hllce", "scheme.reconstruction=first-order",
                                          "scheme.time=euler"};
constexpr std::array<Sets, 5> kPaper{"scheme.riemann=mhllcep", "scheme.weights=liu", "scheme.mesh=uniform",
                                     "scheme.flattening=none", "scheme.stress_update=rate"};
constexpr std::array<Sets, 2> kMhllcepZ4{"scheme.riemann=mhllcep", "scheme.weights=z4"};
constexpr std::array<Sets, 2> kMhllcepNoFlattening{"scheme.riemann=mhllcep", "scheme.flattening=none"};
constexpr std::array<Sets, 2> kMhllcepZSquared{"scheme.riemann=mhllcep", "scheme.weights=z-squared"};
constexpr std::array<Sets, 2> kHllceZ4{"scheme.riemann=hllce", "scheme.weights=z4"};
constexpr std::array<Sets, 2> kMhllcepLiu{"scheme.riemann=mhllcep", "scheme.weights=liu"};
constexpr std::array<Sets, 2> kHllceLiu{"scheme.riemann=hllce", "scheme.weights=liu"};
constexpr std::array<Sets, 3> kMhllcepPrimitiveLiu{"scheme.riemann=mhllcep", "scheme.variables=primitive",
                                                   "scheme.weights=liu"};
constexpr std::array<Sets, 3> kHllcePrimitiveLiu{"scheme.riemann=hllce", "scheme.variables=primitive",
                                                 "scheme.weights=liu"};
constexpr std::array<Sets, 2> kMhllcepLiuRelative{"scheme.riemann=mhllcep", "scheme.weights=liu-relative"};
constexpr std::array<Sets, 2> kHllceLiuRelative{"scheme.riemann=hllce", "scheme.weights=liu-relative"};
constexpr std::array<Sets, 3> kMhllcepCharSLiuRelative{"scheme.riemann=mhllcep", "scheme.variables=characteristic-s",
                                                       "scheme.weights=liu-relative"};
constexpr std::array<Sets, 3> kHllceCharSLiuRelative{"scheme.riemann=hllce", "scheme.variables=characteristic-s",
                                                     "scheme.weights=liu-relative"};
constexpr std::array<Sets, 3> kMhllcepPrimitiveZ4{"scheme.riemann=mhllcep", "scheme.variables=primitive",
                                                  "scheme.weights=z4"};
constexpr std::array<Sets, 3> kMhllcepPrimitiveEosZ4{"scheme.riemann=mhllcep", "scheme.variables=primitive-eos",
                                                     "scheme.weights=z4"};

// The golden variants first (mhllcep ... reference: the order `ep1d golden` lists them in), then
// the studies' variants. The reference variant is for scenes that need a fine-mesh reference
// (Wilkins to 5 us: MODEL.md section 5, exact only until ~0.8 us; the paper used N = 4000, the
// harness 8000).
constexpr std::array<Variant, 21> kVariants{{
    {"mhllcep", kMhllcep, "mhllcep weno3", "the scene's scheme with MHLLCEP"},
    {"hllce", kHllce, "hllce weno3", "the scene's scheme with HLLCE"},
    {"mhllcep-first-order", kMhllcepFirst, "mhllcep first-order", "first order (Godunov + forward Euler) with MHLLCEP"},
    {"hllce-first-order", kHllceFirst, "hllce first-order", "first order (Godunov + forward Euler) with HLLCE"},
    {"reference", kNone, "reference N = 8000", "fine-mesh reference (N = 8000), the scene's scheme", 8000},
    {"default", kNone, "default", "the scene's scheme (no overrides)"},
    {"paper", kPaper, "mhllcep weno3-liu (paper)",
     "the paper's scheme as printed: MHLLCEP, liu weights, uniform-mesh coefficients, no flattening, rate form (4.15)"},
    {"mhllcep-z4", kMhllcepZ4, "mhllcep weno3-z4", "MHLLCEP, characteristic WENO3 with the four-point z4 weights"},
    {"mhllcep-no-flattening", kMhllcepNoFlattening, "mhllcep weno3 unflattened",
     "MHLLCEP, characteristic WENO3 with the z-hybrid weights and no flattening at strong shocks"},
    {"mhllcep-z-squared", kMhllcepZSquared, "mhllcep weno3-z-squared",
     "MHLLCEP, characteristic WENO3 with the z-squared weights (z4 with the WENO3-Z indicator)"},
    {"hllce-z4", kHllceZ4, "hllce weno3-z4", "HLLCE, characteristic WENO3 with the four-point z4 weights"},
    {"mhllcep-liu", kMhllcepLiu, "mhllcep weno3-liu", "MHLLCEP, characteristic WENO3 with the paper's liu weights"},
    {"hllce-liu", kHllceLiu, "hllce weno3-liu", "HLLCE, characteristic WENO3 with the paper's liu weights"},
    {"mhllcep-primitive-liu", kMhllcepPrimitiveLiu, "mhllcep weno3-liu primitive",
     "MHLLCEP, primitive-variable WENO3 with the liu weights (Table 5.1's configuration)"},
    {"hllce-primitive-liu", kHllcePrimitiveLiu, "hllce weno3-liu primitive",
     "HLLCE, primitive-variable WENO3 with the liu weights"},
    {"mhllcep-liu-relative", kMhllcepLiuRelative, "mhllcep weno3-liu-relative",
     "MHLLCEP, characteristic WENO3 with the scale-invariant liu-relative weights"},
    {"hllce-liu-relative", kHllceLiuRelative, "hllce weno3-liu-relative",
     "HLLCE, characteristic WENO3 with the scale-invariant liu-relative weights"},
    {"mhllcep-characteristic-s-liu-relative", kMhllcepCharSLiuRelative, "mhllcep weno3-liu-relative characteristic-s",
     "MHLLCEP, characteristic WENO3 with s_xx component-wise, liu-relative weights"},
    {"hllce-characteristic-s-liu-relative", kHllceCharSLiuRelative, "hllce weno3-liu-relative characteristic-s",
     "HLLCE, characteristic WENO3 with s_xx component-wise, liu-relative weights"},
    {"mhllcep-primitive-z4", kMhllcepPrimitiveZ4, "mhllcep weno3-z4 primitive",
     "MHLLCEP, primitive-variable WENO3 (p of a cell the average of p) with the z4 weights"},
    {"mhllcep-primitive-eos-z4", kMhllcepPrimitiveEosZ4, "mhllcep weno3-z4 primitive-eos",
     "MHLLCEP, primitive-variable WENO3 (p of a cell the EOS of its averages) with the z4 weights"},
}};

}  // namespace

std::span<const Variant> variants() noexcept { return kVariants; }

const Variant& find_variant(std::string_view name, const std::string& path, std::string_view what) {
  for (const auto& v : variants())
    if (v.name == name) return v;
  throw InputError(path, "unknown " + std::string(what) + " \"" + std::string(name) + "\"; expected " + name_list(variants(), &Variant::name) +
                             did_you_mean(name, variants(), &Variant::name));
}

std::vector<std::string> variant_sets(const Variant& v) { return {v.sets.begin(), v.sets.end()}; }

std::vector<std::string> variant_sets(std::string_view name, const std::string& path) {
  return variant_sets(find_variant(name, path));
}

}  // namespace ep1d::harness
