// libFuzzer target: the scene parser (io::parse_scene) on arbitrary bytes, and for what it accepts
// the mesh build and a few steps of the scheme.
// Contract checked: no crash, no undefined behaviour (ASan + UBSan), no exception other than
// InputError (bad input) and PhysicsError (a blow-up: the documented diagnostic); a run that ends
// has every value finite, rho > 0 and dx > 0. Bounded work per input: at most 400 cells (larger
// scenes stop after the parse) and 20 steps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "ep1d/core/error.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/scene_json.hpp"
#include "ep1d/scheme/run.hpp"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_scene: invariant violated: %s\n", what);
  std::abort();
}

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ep1d;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const io::Json doc = io::parse_json_text(text, "fuzz");
    scheme::Scene sc = io::parse_scene(doc);
    if (!(sc.t_end > 0.0) || sc.layers.empty() || sc.materials.empty()) fail("parse_scene accepted an invalid scene");
    if (sc.total_cells() > 400) return 0;
    scheme::RunControl control;
    control.max_steps = 20;
    const scheme::RunResult r = scheme::run(sc, control);
    const auto& c = r.cells;
    if (!finite(c.rho) || !finite(c.u) || !finite(c.p) || !finite(c.s) || !finite(c.e) || !finite(c.dx))
      fail("a finished run has a non-finite value");
    for (std::size_t i = 0; i < c.rho.size(); ++i)
      if (!(c.rho[i] > 0.0) || !(c.dx[i] > 0.0)) fail("a finished run has rho <= 0 or dx <= 0");
  } catch (const InputError&) {
  } catch (const PhysicsError&) {
  }
  return 0;
}
