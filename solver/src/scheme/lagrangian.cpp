// The cell-centred Lagrangian scheme (scheme/lagrangian.hpp): the operator L and the Shu-Osher stages,
// as sweeps over explicit data (sweep_data.hpp). One evaluation of L, per segment of one material:
//   Step 1   the cells' primitives from the conserved totals                 (faces.hpp)
//   Step 1b  scheme.variables=primitive: p of a cell as its cell average     (faces.hpp)
//   Step 2   the face states: the segment and its ghosts (4.17)-(4.18) into a padded stencil,
//            WENO3 (4.7)-(4.8) or first order, the radial return (3.40) of the faces (sweeps.hpp, faces.hpp)
//   Step 3   every node's Riemann problem: u*, sigma* (4.2), one retry-then-stop path; boundary
//            nodes by their rules (sweeps.hpp, nodes.hpp, boundaries.hpp)
// then Step 4, the stage U = a U^(0) + b (U + dt L(U)) (4.19)-(4.21) with the radial return (stage.hpp).
//
// Dispatch: each sweep visits the choices it depends on once per stage (sweeps.hpp: Step 2 the
// reconstruction, Step 3 the Riemann solver and its wave speeds), and each segment's material once
// per sweep with with_medium, each interface with with_media. The loops over cells and faces are
// statically typed: no virtual call, std::function or variant visit per face, and no allocation
// (every array is sized in the constructor).
#include "ep1d/scheme/lagrangian.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>

#include "ep1d/core/error.hpp"
#include "faces.hpp"
#include "stage.hpp"
#include "sweep_data.hpp"
#include "sweeps.hpp"

namespace ep1d::scheme {

/// The one place that reads the scheme's members: it lends them to the sweeps as views.
struct LagrangianScheme::Impl {
  [[nodiscard]] static op::Cells cells(const LagrangianScheme& S) noexcept {
    return {S.rho_, S.u_, S.p_, S.rho_energy_, S.mesh_.s, S.mesh_.x, S.mesh_.mass, S.mesh_.material};
  }
  [[nodiscard]] static op::SegmentEnd end(const LagrangianScheme& S, const Segment& seg, op::Side side) noexcept {
    return op::segment_end(S.mesh_.material, seg, side, S.left_, S.right_);
  }

  /// The operator L at the current state, Steps 1-3 (node results into u_star_, sigma_*).
  static void evaluate(LagrangianScheme& S) {
    const Options& o = S.options_;
    const auto& segs = S.mesh_.segments;
    const auto medium = [&](const Segment& seg, const auto& f) { return with_medium(S.materials_[seg.material], f); };
    using op::Side;
    // Step 1.
    const op::MeshTotals totals{S.mesh_.x, S.mesh_.mass, S.mesh_.momentum, S.mesh_.energy};
    const op::CellPrimitives prim{S.rho_, S.u_, S.p_, S.rho_energy_};
    for (const Segment& seg : segs) medium(seg, [&](const auto& m) { op::primitives(m, totals, seg, prim); });
    const op::Cells c = cells(S);
    const op::Stencil st{S.stencil_values_, S.stencil_width_, S.stencil_mass_, S.stencil_jump_};
    // Step 1b: every segment's change first (a ghost reads its neighbour segment's p), then p += dp.
    if (o.reconstruction != Reconstruction::first_order && o.variables == ReconVariables::primitive) {
      for (const Segment& seg : segs)
        medium(seg, [&](const auto& m) {
          op::average_pressures(m, c, seg, end(S, seg, Side::left), end(S, seg, Side::right), st, S.dp_);
        });
      for (std::size_t i = 0; i < S.p_.size(); ++i) S.p_[i] += S.dp_[i];
    }
    // Step 2.
    op::sweep_faces(o, segs, S.materials_, S.left_, S.right_, c, st, op::Faces{S.face_left_, S.face_right_});
    // Step 3.
    op::sweep_nodes(o, segs, S.materials_, S.left_, S.right_, op::ConstFaces{S.face_left_, S.face_right_}, c,
                    op::Nodes{S.u_star_, S.sigma_left_, S.sigma_right_});
  }

  /// Step 4: one Shu-Osher stage from the node results of the last evaluation.
  static void update(LagrangianScheme& S, double dt, ShuOsherStage st) {
    Mesh& mesh = S.mesh_;
    op::shu_osher_stage(mesh.segments, S.materials_, S.periodic_, S.options_.stress_update, dt, st,
                        op::ConstNodes{S.u_star_, S.sigma_left_, S.sigma_right_}, S.u_,
                        op::ConservedStart{S.x0_, S.momentum0_, S.energy0_, S.s0_}, S.work0_,
                        op::Conserved{mesh.x, mesh.momentum, mesh.energy, mesh.s}, S.work_);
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
  stencil_jump_.assign(n + 2 * op::kPad, 0.0);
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

void LagrangianScheme::evaluate_nodes() { Impl::evaluate(*this); }

void LagrangianScheme::step(double dt) {
  std::copy(mesh_.x.begin(), mesh_.x.end(), x0_.begin());
  std::copy(mesh_.momentum.begin(), mesh_.momentum.end(), momentum0_.begin());
  std::copy(mesh_.energy.begin(), mesh_.energy.end(), energy0_.begin());
  std::copy(mesh_.s.begin(), mesh_.s.end(), s0_.begin());
  work0_ = work_;
  const std::span<const ShuOsherStage> stages =
      options_.time == TimeIntegrator::euler ? std::span<const ShuOsherStage>(kEuler) : std::span<const ShuOsherStage>(kSsprk3);
  for (const ShuOsherStage& st : stages) {
    Impl::evaluate(*this);
    Impl::update(*this, dt, st);
  }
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
