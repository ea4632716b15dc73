// The Riemann protocol (riemann_protocol.hpp): problem and answer lines, the built-in subject, and
// an external command as a subject (a child process fed through pipes, with a deadline).
#include "ep1d/harness/riemann_protocol.hpp"

#include <signal.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "child_process.hpp"

#include "ep1d/core/error.hpp"
#include "ep1d/exact/exact.hpp"
#include "ep1d/io/model_json.hpp"
#include "ep1d/riemann/riemann.hpp"

namespace ep1d::harness {
namespace {

bool all_finite(const RiemannResult& r) {
  const double v[] = {r.u_star, r.sigma_star, r.sigma_star_right, r.left_star.rho, r.left_star.p, r.left_star.e,
                      r.right_star.rho, r.right_star.p, r.right_star.e, r.lambda_left, r.lambda_right};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// The exact solver's wave list, in x order: {"side", "kind", "speed" | "head"/"tail", "state"}
// ("state": the state behind the wave, towards the contact; for the contact, the left star state).
io::OrderedJson exact_waves_json(const io::StateWithMaterial& l, const io::StateWithMaterial& r) {
  const exact::ExactSolution x = exact::solve_exact(l.state, r.state, l.material, r.material);
  io::OrderedJson waves = io::OrderedJson::array();
  const std::size_t nl = x.left_waves().size();
  std::size_t i = 0;
  for (const exact::Wave& w : x.waves()) {
    io::OrderedJson j;
    j["side"] = i < nl ? "left" : (i == nl ? "contact" : "right");
    j["kind"] = ep1d::name_of(w.kind);
    if (exact::is_fan(w.kind)) {
      j["head"] = w.head;
      j["tail"] = w.tail;
    } else {
      j["speed"] = w.speed();
    }
    j["state"] = io::to_json(w.behind);
    if (w.kind == exact::WaveKind::contact) j["state"] = io::to_json(x.left_star);
    waves.push_back(std::move(j));
    ++i;
  }
  return waves;
}

io::OrderedJson state_json(const State& w, const Material& m) {
  io::OrderedJson j{{"rho", w.rho}, {"u", w.u}, {"p", w.p}, {"s_xx", w.s}};
  io::OrderedJson mat = io::to_json(m);
  mat.erase("name");  // the protocol's material is its parameters: no table of names is assumed
  j["material"] = std::move(mat);
  return j;
}

ReportedState read_state(const io::Json& j, const std::string& path) {
  io::ObjectReader r(j, path);
  ReportedState s;
  s.rho = r.number("rho");
  s.u = r.number("u");
  s.p = r.number("p");
  s.s = r.number("s_xx");
  s.e = r.optional_number("e");
  r.finish();
  return s;
}

}  // namespace

io::OrderedJson problem_json(const RiemannProblem& p) {
  return io::OrderedJson{{"name", p.id},
                         {"left", state_json(p.left, p.left_material)},
                         {"right", state_json(p.right, p.right_material)}};
}

io::OrderedJson answer_json(const io::StateWithMaterial& left, const io::StateWithMaterial& right, RiemannSolverKind solver,
                            WaveSpeeds ws) {
  const RiemannResult res = solve_riemann(solver, ws, left.state, right.state, left.material, right.material);
  if (!all_finite(res)) throw PhysicsError("the solver returned a non-finite result for these states");
  io::OrderedJson out = io::riemann_to_json(res, solver, ws);
  if (solver == RiemannSolverKind::exact) out["waves"] = exact_waves_json(left, right);
  return out;
}

std::string answer_line(std::string_view line, RiemannSolverKind solver, WaveSpeeds ws, const std::string& where,
                        bool& failed) {
  failed = false;
  try {
    const io::Json problem = io::parse_json_text(line, "");
    io::ObjectReader r(problem, "");
    const auto name = r.optional_string("name");  // an optional label, echoed first
    const auto left = io::parse_state(r.at("left"), "left");
    const auto right = io::parse_state(r.at("right"), "right");
    r.finish();
    io::OrderedJson out;
    if (name) out["name"] = *name;
    out.update(answer_json(left, right, solver, ws));
    return out.dump();
  } catch (const std::exception& e) {
    failed = true;
    return io::OrderedJson{{"error", where + ": " + e.what()}}.dump();
  }
}

RiemannAnswer parse_answer(std::string_view line) {
  RiemannAnswer a;
  try {
    const io::Json j = io::parse_json_text(line, "answer");
    io::ObjectReader r(j, "");
    if (const io::Json* err = r.find("error")) {
      (void)r.find("name");
      a.error = "the solver reported: " + (err->is_string() ? err->get<std::string>() : err->dump());
      return a;
    }
    for (std::string_view echoed : {"name", "solver", "wave_speeds", "waves"}) (void)r.find(echoed);
    a.u_star = r.number("u_star");
    a.sigma_star = r.number("sigma_star");
    a.sigma_star_right = r.optional_number("sigma_star_right");
    if (const io::Json* s = r.find("left_star")) a.left_star = read_state(*s, "left_star");
    if (const io::Json* s = r.find("right_star")) a.right_star = read_state(*s, "right_star");
    a.lambda_left = r.optional_number("lambda_left");
    a.lambda_right = r.optional_number("lambda_right");
    const auto flag = [&](std::string_view key) {
      const io::Json* f = r.find(key);
      if (!f) return false;
      if (!f->is_boolean()) throw InputError(std::string(key), "expected true or false, got " + f->dump());
      return f->get<bool>();
    };
    a.plastic_left = flag("plastic_left");
    a.plastic_right = flag("plastic_right");
    const auto precursor = [&](std::string_view key, std::optional<ReportedState>& state, std::optional<double>& lambda) {
      const io::Json* p = r.find(key);
      if (!p || p->is_null()) return;
      io::ObjectReader pr(*p, std::string(key));
      lambda = pr.number("lambda");
      state = read_state(pr.at("state"), pr.path("state"));
      pr.finish();
    };
    precursor("precursor_left", a.precursor_left, a.lambda_precursor_left);
    precursor("precursor_right", a.precursor_right, a.lambda_precursor_right);
    r.finish();
  } catch (const std::exception& e) {
    RiemannAnswer bad;
    bad.error = std::string("bad answer: ") + e.what();
    return bad;
  }
  return a;
}

namespace {

class BuiltinSubject final : public RiemannSubject {
 public:
  BuiltinSubject(RiemannSolverKind solver, WaveSpeeds ws) : solver_(solver), ws_(ws) {}
  std::string name() const override {
    return std::string(name_of(solver_)) + (solver_ == RiemannSolverKind::exact ? "" : " (" + std::string(name_of(ws_)) + ")");
  }
  std::vector<RiemannAnswer> solve(std::span<const RiemannProblem> problems) override {
    std::vector<RiemannAnswer> out;
    out.reserve(problems.size());
    for (const RiemannProblem& p : problems) {
      bool failed = false;
      out.push_back(parse_answer(answer_line(problem_json(p).dump(), solver_, ws_, p.id, failed)));
    }
    return out;
  }

 private:
  RiemannSolverKind solver_;
  WaveSpeeds ws_;
};

class CommandSubject final : public RiemannSubject {
 public:
  CommandSubject(std::string command, double timeout) : command_(std::move(command)), timeout_(timeout) {}
  std::string name() const override { return command_; }
  std::vector<RiemannAnswer> solve(std::span<const RiemannProblem> problems) override {
    std::string input;
    for (const RiemannProblem& p : problems) input += problem_json(p).dump() + "\n";
    ::signal(SIGPIPE, SIG_IGN);  // a child that exits early must not take the harness with it
    std::string out, err;
    bool in_time = false;
    std::string status;
    {
      detail::Child child(command_);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                    std::chrono::duration<double>(timeout_));
      in_time = child.communicate(input, deadline, out, err);
      status = child.wait();
    }
    std::vector<RiemannAnswer> answers;
    answers.reserve(problems.size());
    std::size_t pos = 0;
    while (answers.size() < problems.size() && pos < out.size()) {
      const std::size_t nl = out.find('\n', pos);
      if (nl == std::string::npos) break;  // an unterminated last line is not an answer
      answers.push_back(parse_answer(std::string_view(out).substr(pos, nl - pos)));
      pos = nl + 1;
    }
    const std::size_t got = answers.size();
    std::string extra;
    if (pos < out.size() && got == problems.size()) extra = "; it wrote more lines than problems";
    // Lines that never came, and why.
    std::string why;
    if (!in_time) why = "no answer within the timeout of " + std::to_string(timeout_) + " s for the batch (the command was killed)";
    else if (!status.empty()) why = "no answer: the command ended (" + status + ") after " + std::to_string(got) + " of " + std::to_string(problems.size()) + " lines";
    else why = "no answer: the command wrote " + std::to_string(got) + " lines for " + std::to_string(problems.size()) + " problems";
    why += detail::stderr_note(err, 300);
    while (answers.size() < problems.size()) {
      RiemannAnswer a;
      a.error = why;
      answers.push_back(std::move(a));
    }
    // A process that failed (non-zero exit, a signal, the timeout) or over-answered: the lines it did
    // write are not taken as answers either.
    if (!extra.empty() || !status.empty() || !in_time) {
      const std::string suspect = !in_time ? "answered, but the command was killed at the timeout"
                                  : !status.empty() ? "answered, but the command then ended with " + status
                                                    : "the command wrote more lines than problems";
      for (RiemannAnswer& a : answers)
        if (a.ok()) a.error = suspect;
    }
    return answers;
  }

 private:
  std::string command_;
  double timeout_;
};

}  // namespace

std::unique_ptr<RiemannSubject> builtin_subject(RiemannSolverKind solver, WaveSpeeds ws) {
  return std::make_unique<BuiltinSubject>(solver, ws);
}

std::unique_ptr<RiemannSubject> command_subject(std::string command, double timeout_seconds) {
  return std::make_unique<CommandSubject>(std::move(command), timeout_seconds);
}

}  // namespace ep1d::harness
