// The cell-centred Lagrangian scheme (scheme/lagrangian.hpp): operator L and the Shu-Osher stages.
//
// Dispatch: step() visits the Riemann solver kind and the reconstruction once per step; inside, each
// segment (one material) is visited once per stage with with_medium, each interface with with_media.
// The loops over cells and faces are statically typed: no virtual call, std::function or variant
// visit per face, and no allocation (every array is sized in the constructor).
#include "ep1d/scheme/lagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <cstdint>
#include <string>
#include <type_traits>

#include "ep1d/core/inline.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/riemann/solvers.hpp"
#include "ep1d/scheme/reconstruction.hpp"
#include "faces.hpp"
#include "nodes.hpp"

namespace ep1d::scheme {
struct LagrangianScheme::Impl {
  /// The operator's sweeps. Each sweep is a template over only what it depends on (the primitives
  /// over the EOS; the reconstruction over EOS and reconstruction; the nodes over solver and wave
  /// speeds), so the solver x speeds x reconstruction product is instantiated only in this thin
  /// driver, not in the kernels (each kernel is compiled once per type it actually depends on).
  template <class Solver, class Speeds, class Recon>
  static void evaluate(LagrangianScheme& S, const Solver& solver, Speeds ws, Recon recon) {
    const auto& segs = S.mesh_.segments;
    const auto medium = [&](const Segment& seg, const auto& f) { return with_medium(S.materials_[seg.material], f); };
    const auto end = [&](const Segment& seg, op::Side side) {
      return op::segment_end(S.mesh_.material, seg, side, S.left_, S.right_);
    };
    // Step 1 per segment; one EOS dispatch per segment.
    const op::MeshTotals totals{S.mesh_.x, S.mesh_.mass, S.mesh_.momentum, S.mesh_.energy};
    const op::CellPrimitives prim{S.rho_, S.u_, S.p_, S.rho_energy_};
    for (const Segment& seg : segs) medium(seg, [&](const auto& m) { op::primitives(m, totals, seg, prim); });
    const op::Cells c = cells(S);
    const op::Stencil st{S.stencil_values_, S.stencil_width_, S.stencil_mass_};
    if constexpr (!std::is_same_v<Recon, op::FirstOrderTag>) {
      if (S.options_.variables == ReconVariables::primitive) {
        // Step 1b: every segment's change first (a ghost reads its neighbour segment's p), then p += dp.
        for (const Segment& seg : segs)
          medium(seg, [&](const auto& m) {
            op::average_pressures(m, c, seg, end(seg, op::Side::left), end(seg, op::Side::right), st, S.dp_);
          });
        for (std::size_t i = 0; i < S.p_.size(); ++i) S.p_[i] += S.dp_[i];
      }
    }
    // Step 2 per segment.
    const op::Faces faces{S.face_left_, S.face_right_};
    for (const Segment& seg : segs)
      medium(seg, [&](const auto& m) {
        op::reconstruct(m, c, seg, end(seg, op::Side::left), end(seg, op::Side::right), st, faces, recon);
      });
    solve_nodes(S, solver, ws);
  }

  /// The cells as Steps 1b-3 read them.
  [[nodiscard]] static op::Cells cells(const LagrangianScheme& S) noexcept {
    return {S.rho_, S.u_, S.p_, S.rho_energy_, S.mesh_.s, S.mesh_.x, S.mesh_.mass, S.mesh_.material};
  }

  /// Step 3: every node's Riemann problem (nodes.hpp).
  template <class Solver, class Speeds>
  static void solve_nodes(LagrangianScheme& S, const Solver& solver, Speeds ws) {
    op::solve_nodes(solver, ws, S.mesh_.segments, S.materials_, S.left_, S.right_,
                    op::ConstFaces{S.face_left_, S.face_right_}, cells(S),
                    op::Nodes{S.u_star_, S.sigma_left_, S.sigma_right_});
  }

  // ---- Step 4: one Shu-Osher stage U = a U0 + b (U + dt L(U)) (4.19)-(4.21) ---------------------
  /// The cells of one segment. The physics is a template choice made once per segment: a fluid
  /// segment has no stress update at all; a solid one the rate form (4.15), with or without the
  /// covariance term of its volume average.
  enum class Deviator { none, rate, average_rate };

  /// The covariance term of the volume average of s over a moving cell (CONVENTIONS.md, "The
  /// deviator as a volume average"): d s_i / dt = ((4/3) mu du* + int (s - s_i) u_x dx) / dx_i, and
  /// int (s - s_i) u_x dx = s_x u_xx dx^3 / 12 + O(dx^5). s_x and u_xx from the three cell values
  /// about i (centres c), on the non-uniform mesh; sm, s0, sp, um, u0, up of cells i-1, i, i+1.
  [[nodiscard]] EP1D_INLINE static double covariance_rate(double cm, double c0, double cp, double sm, double sp,
                                                        double um, double u0, double up, double dx) noexcept {
    const double s_x = (sp - sm) / (cp - cm);
    const double u_xx = 2.0 * ((up - u0) / (cp - c0) - (u0 - um) / (c0 - cm)) / (cp - cm);
    return s_x * u_xx * dx * dx * (1.0 / 12.0);
  }

  template <Deviator D, bool Yield>
  static void update_segment(LagrangianScheme& S, const Segment& seg, double dt, ShuOsherStage st, double k43mu,
                             double y0) {
    Mesh& mesh = S.mesh_;
    const double a = st.a, b = st.b;
    // average-rate reads s and u of both neighbours (the stage's values: s before this loop writes
    // it); across a segment end only the periodic wrap of a one-material domain is a neighbour, and
    // an end cell without one takes (4.15) alone.
    const std::size_t n = mesh.cells();
    const double period = mesh.x[n] - mesh.x[0];
    const bool wrap = S.periodic_ && seg.begin == 0 && seg.end == n;  // the segment is its own neighbour
    const auto centre = [&](std::size_t k) { return 0.5 * (mesh.x[k] + mesh.x[k + 1]); };
    double s_left = wrap ? mesh.s[n - 1] : 0.0;   // s of cell i-1 before this stage's update
    const double s_first = mesh.s[seg.begin];        // for the wrap at the right end
    for (std::size_t i = seg.begin; i < seg.end; ++i) {
      // (4.4)-(4.5): d(m u)/dt = sigma*_{i+1/2} - sigma*_{i-1/2}, d(m E)/dt = (sigma* u*)_{i+1/2} - (sigma* u*)_{i-1/2};
      // each cell takes the stress on its own side of the contact.
      const double sr = S.sigma_left_[i + 1], sl = S.sigma_right_[i];
      const double ur = S.u_star_[i + 1], ul = S.u_star_[i];
      const double dmom = sr - sl;
      const double de = sr * ur - sl * ul;
      mesh.momentum[i] = a * S.momentum0_[i] + b * (mesh.momentum[i] + dt * dmom);
      mesh.energy[i] = a * S.energy0_[i] + b * (mesh.energy[i] + dt * de);
      if constexpr (D != Deviator::none) {
        // Step 4a (4.15): the rate form; average-rate adds the covariance term.
        const double dx = mesh.x[i + 1] - mesh.x[i];
        double ds = k43mu * dt * (ur - ul) / dx;
        const double s_own = mesh.s[i];
        if constexpr (D == Deviator::average_rate) {
          const bool has_l = i > seg.begin || wrap, has_r = i + 1 < seg.end || wrap;
          if (has_l && has_r) [[likely]] {
            const std::size_t l = i > seg.begin ? i - 1 : n - 1, r = i + 1 < seg.end ? i + 1 : 0;
            const double cl = i > seg.begin ? centre(l) : centre(l) - period;
            const double cr = i + 1 < seg.end ? centre(r) : centre(r) + period;
            const double s_right = i + 1 < seg.end ? mesh.s[r] : s_first;
            ds += dt * covariance_rate(cl, centre(i), cr, s_left, s_right, S.u_[l], S.u_[i], S.u_[r], dx);
          }
          s_left = s_own;
        }
        // The radial return (3.40) after every stage (a material with a yield surface only).
        const double s_trial = a * S.s0_[i] + b * (s_own + ds);
        mesh.s[i] = Yield ? radial_return(s_trial, y0) : s_trial;
      }
    }
  }

  static void update(LagrangianScheme& S, double dt, ShuOsherStage st) {
    Mesh& mesh = S.mesh_;
    const std::size_t n = mesh.cells();
    const double a = st.a, b = st.b;
    const bool average_update = S.options_.stress_update == StressUpdate::average_rate;
    for (const Segment& seg : mesh.segments) {
      const Material& mat = S.materials_[seg.material];
      const double k43mu = (4.0 / 3.0) * mat.shear_modulus();
      const double y0 = mat.yield_strength();
      const bool yield = mat.can_yield();
      if (!mat.has_strength())
        update_segment<Deviator::none, false>(S, seg, dt, st, k43mu, y0);
      else if (average_update)
        yield ? update_segment<Deviator::average_rate, true>(S, seg, dt, st, k43mu, y0)
              : update_segment<Deviator::average_rate, false>(S, seg, dt, st, k43mu, y0);
      else
        yield ? update_segment<Deviator::rate, true>(S, seg, dt, st, k43mu, y0)
              : update_segment<Deviator::rate, false>(S, seg, dt, st, k43mu, y0);
    }
    // The boundary ledger, with the same weights.
    const double bm = S.sigma_left_[n] - S.sigma_right_[0];
    const double be = S.sigma_left_[n] * S.u_star_[n] - S.sigma_right_[0] * S.u_star_[0];
    S.work_.momentum = a * S.work0_.momentum + b * (S.work_.momentum + dt * bm);
    S.work_.energy = a * S.work0_.energy + b * (S.work_.energy + dt * be);
    // (4.2): nodes move with u*, with the same weights.
    for (std::size_t j = 0; j <= n; ++j) mesh.x[j] = a * S.x0_[j] + b * (mesh.x[j] + dt * S.u_star_[j]);
  }
};

LagrangianScheme::LagrangianScheme(std::vector<Material> materials, Mesh mesh, Boundary left, Boundary right,
                                   const Options& options)
    : materials_(std::move(materials)), mesh_(std::move(mesh)), left_(left), right_(right), options_(options) {
  const std::size_t n = mesh_.cells();
  if (n == 0) throw InputError("layers", "the mesh has no cells");
  if (const OptionsConflict c = options_conflict(options); !c.option.empty())
    throw InputError(std::string(c.option), std::string(c.why));
  if ((left_.kind == BoundaryKind::periodic) != (right_.kind == BoundaryKind::periodic))
    throw InputError("boundaries", "periodic must be given on both sides or on neither");
  periodic_ = left_.kind == BoundaryKind::periodic;
  // The marker (4.16) names materials, not keys: two entries with identical parameters are one
  // material, so no interface (ghost cells, two-material Riemann problem) separates them.
  std::vector<std::uint32_t> canonical(materials_.size());
  for (std::size_t k = 0; k < materials_.size(); ++k) {
    canonical[k] = static_cast<std::uint32_t>(k);
    for (std::size_t j = 0; j < k; ++j)
      if (same_parameters(materials_[j], materials_[k])) {
        canonical[k] = static_cast<std::uint32_t>(j);
        break;
      }
  }
  for (auto& id : mesh_.material) id = canonical.at(id);
  rebuild_segments(mesh_);
  x0_.resize(n + 1);
  momentum0_.resize(n);
  energy0_.resize(n);
  s0_.resize(n);
  rho_.resize(n);
  u_.resize(n);
  p_.resize(n);
  rho_energy_.resize(n);
  dp_.assign(n, 0.0);
  face_left_.resize(n + 1);
  face_right_.resize(n + 1);
  stencil_values_.assign(4 * (n + 2 * op::kPad), 0.0);
  stencil_width_.assign(n + 2 * op::kPad, 0.0);
  stencil_mass_.assign(n + 2 * op::kPad, 0.0);
  u_star_.assign(n + 1, 0.0);
  sigma_left_.assign(n + 1, 0.0);
  sigma_right_.assign(n + 1, 0.0);
}

LagrangianScheme::LagrangianScheme(const Scene& scene, const Options& options)
    : LagrangianScheme(scene.materials, build_mesh(scene), scene.left, scene.right, options) {}

double LagrangianScheme::stable_dt(std::size_t step_index, double t) const {
  double dt = std::numeric_limits<double>::infinity();
  for (const Segment& seg : mesh_.segments) {
    const Material& mat = materials_[seg.material];
    with_medium(mat, [&](const auto& m) {
      const double rho_max = m.eos.rho_max();
      for (std::size_t i = seg.begin; i < seg.end; ++i) {
        const double dx = mesh_.x[i + 1] - mesh_.x[i];
        const double rho = mesh_.mass[i] / dx;
        const double u = mesh_.momentum[i] / mesh_.mass[i];
        const double e = mesh_.energy[i] / mesh_.mass[i] - 0.5 * u * u;
        // One EOS evaluation per cell: p and c^2 (3.5) from the same coefficients.
        const LinearInE l = m.eos.linear(rho);
        const State w{rho, u, l.A + l.B * e, mesh_.s[i]};
        const double c2 = plastic_sound_speed2(l, w, e) + (4.0 / 3.0) * m.mu / rho;
        // NaN fails every comparison, so one test catches it too.
        if (!(dx > 0.0) || !(rho < rho_max) || !(c2 > 0.0) || !std::isfinite(c2) || !std::isfinite(w.p) ||
            !std::isfinite(u) || !std::isfinite(w.s)) {
          throw PhysicsError("blow-up in cell " + std::to_string(i) + " (" + mat.name + ", x = " +
                             format_number(0.5 * (mesh_.x[i] + mesh_.x[i + 1])) + ") at step " + std::to_string(step_index) +
                             ", t = " + format_number(t) + ": dx = " + format_number(dx) + ", rho = " + format_number(rho) + ", u = " + format_number(u) +
                             ", p = " + format_number(w.p) + ", s_xx = " + format_number(w.s) + ", c^2 = " + format_number(c2));
        }
        dt = std::min(dt, dx / std::sqrt(c2));
      }
    });
  }
  return options_.cfl * dt;
}

void LagrangianScheme::evaluate_nodes() {
  with_riemann_solver(options_.riemann, [&](auto solver) {
    with_wave_speeds(options_.wave_speeds, [&](auto ws) {
      op::with_reconstruction(options_, [&](auto recon) { Impl::evaluate(*this, solver, ws, recon); });
    });
  });
}

void LagrangianScheme::step(double dt) {
  std::copy(mesh_.x.begin(), mesh_.x.end(), x0_.begin());
  std::copy(mesh_.momentum.begin(), mesh_.momentum.end(), momentum0_.begin());
  std::copy(mesh_.energy.begin(), mesh_.energy.end(), energy0_.begin());
  std::copy(mesh_.s.begin(), mesh_.s.end(), s0_.begin());
  work0_ = work_;
  const std::span<const ShuOsherStage> stages =
      options_.time == TimeIntegrator::euler ? std::span<const ShuOsherStage>(kEuler) : std::span<const ShuOsherStage>(kSsprk3);
  // Dispatch once per step: solver x wave speeds x reconstruction become types for the sweeps.
  with_riemann_solver(options_.riemann, [&](auto solver) {
    with_wave_speeds(options_.wave_speeds, [&](auto ws) {
      op::with_reconstruction(options_, [&](auto recon) {
        for (const ShuOsherStage& st : stages) {
          Impl::evaluate(*this, solver, ws, recon);
          Impl::update(*this, dt, st);
        }
      });
    });
  });
}

Totals LagrangianScheme::totals() const noexcept {
  Totals t;
  for (std::size_t i = 0; i < mesh_.cells(); ++i) {
    t.mass += mesh_.mass[i];
    t.momentum += mesh_.momentum[i];
    t.energy += mesh_.energy[i];
  }
  return t;
}

State LagrangianScheme::cell_state(std::size_t i) const {
  return with_medium(materials_[mesh_.material[i]], [&](const auto& m) {
    const double rho = mesh_.mass[i] / mesh_.dx(i);
    const double u = mesh_.momentum[i] / mesh_.mass[i];
    const double e = mesh_.energy[i] / mesh_.mass[i] - 0.5 * u * u;
    return State{rho, u, pressure(m.eos, rho, e), mesh_.s[i]};
  });
}

double LagrangianScheme::cell_internal_energy(std::size_t i) const noexcept {
  const double u = mesh_.momentum[i] / mesh_.mass[i];
  return mesh_.energy[i] / mesh_.mass[i] - 0.5 * u * u;
}

}  // namespace ep1d::scheme
