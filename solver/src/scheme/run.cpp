// The time loop (scheme/run.hpp).
#include "ep1d/scheme/run.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "ep1d/core/error.hpp"

namespace ep1d::scheme {

CellData cell_data(const LagrangianScheme& scheme) {
  const Mesh& mesh = scheme.mesh();
  const std::size_t n = mesh.cells();
  CellData c;
  for (auto* v : {&c.x, &c.dx, &c.rho, &c.u, &c.p, &c.s, &c.sigma, &c.e}) v->resize(n);
  c.material = mesh.material;
  for (std::size_t i = 0; i < n; ++i) {
    const State w = scheme.cell_state(i);
    c.x[i] = 0.5 * (mesh.x[i] + mesh.x[i + 1]);
    c.dx[i] = mesh.dx(i);
    c.rho[i] = w.rho;
    c.u[i] = w.u;
    c.p[i] = w.p;
    c.s[i] = w.s;
    c.sigma[i] = w.sigma();
    c.e[i] = scheme.cell_internal_energy(i);
  }
  return c;
}

RunResult run(const Scene& scene, const RunControl& control) { return run(scene, scene.options, control); }

RunResult run(const Scene& scene, const Options& options, const RunControl& control) {
  LagrangianScheme scheme(scene, options);
  RunResult out;
  out.scene = scene.name;
  out.options = options;
  out.initial = scheme.totals();
  for (const auto& m : scene.materials) out.material_names.push_back(m.name);

  const auto start = std::chrono::steady_clock::now();
  double t = 0.0;
  std::size_t steps = 0;
  while (t < scene.t_end) {
    double dt = scheme.stable_dt(steps, t);
    // The last step lands exactly on t_end.
    const bool last = t + dt >= scene.t_end;
    if (last) dt = scene.t_end - t;
    if (!(dt > 0.0) || steps >= control.max_steps) {
      std::ostringstream os;
      os.precision(10);
      os << "the time step collapsed at step " << steps << ", t = " << t << " (dt = " << dt << ")";
      throw PhysicsError(os.str());
    }
    try {
      scheme.step(dt);
    } catch (const PhysicsError& e) {
      // The scheme names the node or cell; the step and time are known here.
      std::ostringstream os;
      os.precision(10);
      os << e.what() << "; at step " << steps << ", t = " << t << " (dt = " << dt << ")";
      throw PhysicsError(os.str());
    }
    t = last ? scene.t_end : t + dt;
    ++steps;
    if (control.on_step) control.on_step(steps, t);
  }
  (void)scheme.stable_dt(steps, t);  // the final state is checked too
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  scheme.evaluate_nodes();  // u* at t
  out.t = t;
  out.steps = steps;
  out.final = scheme.totals();
  out.boundary_work = scheme.boundary_work();
  out.cells = cell_data(scheme);
  out.node_x = scheme.mesh().x;
  out.node_u = scheme.node_velocity();
  out.node_sigma_left = scheme.node_sigma_left();
  out.node_sigma_right = scheme.node_sigma_right();
  out.mesh = scheme.mesh();
  return out;
}

}  // namespace ep1d::scheme
