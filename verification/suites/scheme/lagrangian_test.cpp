// The operator L of the Lagrangian scheme (scheme/lagrangian.cpp) on its own: what the node
// Riemann problems see at t = 0 for smooth data, before any time step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ep1d/scheme/lagrangian.hpp"
#include "scheme_test_support.hpp"

namespace ep1d::scheme {
namespace {

/// max over nodes of |sigma* - sigma(x_node)| at t = 0 on the accuracy scene at N cells: the error of
/// the face states the reconstruction hands to the Riemann solver (the data are smooth, so sigma* is
/// the faces' sigma to the faces' own accuracy).
double node_sigma_error(const std::string& variables, std::size_t n) {
  const Scene sc = test::load_scene("accuracy", {"scheme.weights=z4", "scheme.variables=" + variables}, n);
  LagrangianScheme scheme(sc, sc.options);
  scheme.evaluate_nodes();
  const InitialData& init = sc.layers.front().initial;
  double e = 0.0;
  for (std::size_t f = 0; f <= n; ++f) {
    const double x = scheme.mesh().x[f];
    e = std::max(e, std::abs(scheme.node_sigma_left()[f] - init.at(x).sigma()));
  }
  return e;
}

TEST(CellPressure, PrimitiveVariablesReconstructTheAverageOfPAndTheEosOfTheAveragesDoesNot) {
  // scheme.variables=primitive reconstructs p from each cell's average of p (Step 1b, the two-point
  // rule); primitive-eos from the EOS of the cell's averages, which is O(dx^2) off the average. On
  // the accuracy scene's smooth data (Gauss-averaged initial cells, z4 at its ideal weights) the
  // node stress sigma* at t = 0 then converges at third order with the average and at second with
  // the EOS of the averages. Measured max-norm orders between N = 200 and 400: primitive 4.0,
  // primitive-eos 2.0, characteristic 4.0 (the control: it reconstructs the conserved variables,
  // which are exact averages; the two faces' O(dx^3) terms cancel in sigma* here, hence 4). Bounds:
  // the design order less 0.2 (2.8) for the third-order ones; the EOS of the averages must stay
  // below 2.3 (the mechanism the choice exists to show).
  const auto order = [](const char* variables) {
    return std::log2(node_sigma_error(variables, 200) / node_sigma_error(variables, 400));
  };
  const double primitive = order("primitive"), eos = order("primitive-eos"), characteristic = order("characteristic");
  EXPECT_GE(primitive, 2.8);
  EXPECT_GE(characteristic, 2.8);
  EXPECT_LT(eos, 2.3);
  EXPECT_LT(node_sigma_error("primitive", 400), node_sigma_error("primitive-eos", 400));
  RecordProperty("primitive_order", std::to_string(primitive));
  RecordProperty("primitive_eos_order", std::to_string(eos));
  RecordProperty("characteristic_order", std::to_string(characteristic));
}

}  // namespace
}  // namespace ep1d::scheme
