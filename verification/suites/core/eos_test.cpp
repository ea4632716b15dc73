// EOS invariants (core/eos.hpp): inversion, the closed-form f' against the derivative of f, and
// the sound speed (3.5) against -d sigma / d rho along the isentrope.
#include <gtest/gtest.h>

#include <boost/math/differentiation/finite_difference.hpp>

#include "ep1d/core/eos.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d_test.hpp"

namespace ep1d {
namespace {

template <class E>
struct EosCase {
  E eos;
  double rho_lo, rho_hi, p_lo, p_hi;
};

std::vector<Material> eos_materials() {
  return {builtin_material("copper"), builtin_material("aluminium"), builtin_material("tantalum"),
          builtin_material("steel-304"),
          Material{"air", make_ideal_gas(1.4), Hydrodynamic{}},
          Material{"water", make_stiffened_gas(4.4, 6e8), Hydrodynamic{}}};
}

TEST(Eos, PressureInvertsEnergy) {
  // p(rho, e(rho, p)) = p: one subtraction and one multiply-add, so a few ulps of max(|p|, |A|).
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Material& m : eos_materials()) {
    with_medium(m, [&](const auto& md) {
      for (int i = 0; i < 500; ++i) {
        const double rho0 = m.has_strength() ? std::get<MieGruneisen>(m.eos).rho0 : 1000.0;
        const double rho = rho0 * (0.7 + 0.8 * unit(rng));
        const double p = 1e10 * unit(rng) + 1e5;
        const double e = internal_energy(md.eos, rho, p);
        const LinearInE l = md.eos.linear(rho);
        EXPECT_LE(test::rel_diff(pressure(md.eos, rho, e), p, std::abs(l.A)), 8 * test::kEps) << m.name << " rho=" << rho;
      }
    });
  }
}

TEST(Eos, MieGruneisenDerivativeMatchesFiniteDifference) {
  // f' (MODEL.md section 1) against a 6th-order central difference of f; the difference has
  // truncation ~h^6 and round-off ~eps/h, so 1e-9 relative is ample and still catches any slip.
  for (const char* name : {"copper", "aluminium", "tantalum", "steel-304"}) {
    const auto& mg = std::get<MieGruneisen>(builtin_material(name).eos);
    for (double eta : {0.8, 0.95, 1.0, 1.05, 1.3, 1.6}) {
      const double rho = eta * mg.rho0;
      const auto f_of_eta = [&](double x) { return mg.f(x * mg.rho0); };
      const double fd = boost::math::differentiation::finite_difference_derivative<decltype(f_of_eta), double, 6>(f_of_eta, eta);
      EXPECT_NEAR(mg.df_deta(rho), fd, 1e-9 * std::fmax(1.0, std::abs(fd))) << name << " eta=" << eta;
    }
  }
}

TEST(Eos, SoundSpeedIsIsentropicStressDerivative) {
  // c^2 = -(1/rho) d sigma / d(1/rho) ... in density form: c^2 = -d sigma / d rho along the path
  // de = (p - s)/rho^2 drho, ds = -(4/3) mu drho / rho (elastic). Integrate one tiny step each way
  // (second order in h) and compare the central difference: relative error ~ (h/rho)^2 ~ 1e-12
  // plus round-off eps |sigma| / h, so 1e-6 relative is a safe, still-discriminating bound
  // (a missing term such as B s / rho^2 is ~1e-3 relative for these states).
  for (const char* name : {"copper", "aluminium", "tantalum"}) {
    const Material& m = builtin_material(name);
    with_medium(m, [&](const auto& md) {
      const double rho0 = std::get<MieGruneisen>(m.eos).rho0;
      for (double eta : {0.97, 1.0, 1.02, 1.1}) {
        for (double s : {-0.5 * md.s_yield(), 0.0, 0.5 * md.s_yield()}) {
          const State w{eta * rho0, 0.0, 2e9 * (eta - 0.99), s};
          const double e = internal_energy(md.eos, w.rho, w.p);
          const auto sigma_at = [&](double h) {
            // midpoint rule for e along the isentrope; exact log law for s
            const double rho1 = w.rho + h;
            const double rho_mid = w.rho + 0.5 * h;
            double e1 = e + (w.p - w.s) / (w.rho * w.rho) * h;  // predictor
            const double s1 = elastic_deviator(w.s, w.rho, rho1, md.mu);
            const double smid = elastic_deviator(w.s, w.rho, rho_mid, md.mu);
            const double pmid = pressure(md.eos, rho_mid, 0.5 * (e + e1));
            e1 = e + (pmid - smid) / (rho_mid * rho_mid) * h;
            return -pressure(md.eos, rho1, e1) + s1;
          };
          const double h = 1e-4 * w.rho;
          const double c2_fd = -(sigma_at(h) - sigma_at(-h)) / (2 * h);
          EXPECT_LE(test::rel_diff(elastic_sound_speed2(md, w), c2_fd), 1e-6) << name << " eta=" << eta << " s=" << s;
        }
      }
    });
  }
}

TEST(Eos, IdealGasSoundSpeed) {
  // a^2 = gamma p / rho for the ideal gas, (gamma (p + p_inf) / rho) for the stiffened gas.
  const IdealGas g = make_ideal_gas(1.4);
  EXPECT_NEAR(bulk_sound_speed2(g, 1.0, 1e5), 1.4e5, 1e5 * 4 * test::kEps);
  const StiffenedGas w = make_stiffened_gas(4.4, 6e8);
  EXPECT_NEAR(bulk_sound_speed2(w, 1000.0, 1e5), 4.4 * (1e5 + 6e8) / 1000.0, 2640.0 * 8 * test::kEps);
}

TEST(Eos, MieGruneisenSingularity) {
  const auto& cu = std::get<MieGruneisen>(builtin_material("copper").eos);
  EXPECT_DOUBLE_EQ(cu.rho_max(), 8930.0 * 1.49 / 0.49);
}

}  // namespace
}  // namespace ep1d
