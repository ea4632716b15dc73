// ep1d/harness/riemann_protocol.hpp — the Riemann protocol: JSON lines between the harness and a
// solver, in the `ep1d riemann --batch` format, and the subjects that speak it.
//
// Problem line (one per problem, stdin of the solver):
//   {"name": ID, "left": STATE, "right": STATE}
//   STATE = {"rho", "u", "p", "s_xx", "material": {"eos": {...}, "shear_modulus", "yield_strength"}}
//   (materials inline, as io::to_json writes them: ep1d/io/model_json.hpp).
// Answer line (one per problem, in order, stdout of the solver):
//   required: "u_star", "sigma_star"
//   optional: "sigma_star_right" (when the stress may jump at the contact), "left_star", "right_star"
//             ({"rho", "u", "p", "s_xx"[, "e"]}), "lambda_left", "lambda_right", "plastic_left",
//             "plastic_right", "precursor_left", "precursor_right" ({"lambda", "state"} or null),
//             and what `ep1d riemann` echoes: "name", "solver", "wave_speeds", "waves".
//   or {"error": MESSAGE} when the solver cannot solve the problem.
// An answer with an unknown key, a non-number where a number belongs, or a non-finite value is a
// bad answer naming the key; so is a missing line, a line after the process ended, and every
// line not written before the timeout.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "ep1d/core/options.hpp"
#include "ep1d/harness/riemann_checks.hpp"
#include "ep1d/io/json_reader.hpp"
#include "ep1d/io/model_json.hpp"

namespace ep1d::harness {

/// The problem line of `p`.
[[nodiscard]] io::OrderedJson problem_json(const RiemannProblem& p);

/// A built-in solver's answer to one problem (the answer line's object, without "name"); throws
/// PhysicsError when the solver cannot solve it or returns a non-finite number.
[[nodiscard]] io::OrderedJson answer_json(const io::StateWithMaterial& left, const io::StateWithMaterial& right,
                                          RiemannSolverKind solver, WaveSpeeds ws);

/// One line of `ep1d riemann --batch`: the answer of a built-in solver to a problem line, or
/// {"error": WHERE: MESSAGE} (bad input or a non-finite result). `failed` is set for an error line.
[[nodiscard]] std::string answer_line(std::string_view problem_line, RiemannSolverKind solver, WaveSpeeds ws,
                                      const std::string& where, bool& failed);

/// An answer line read back; a bad line gives an answer whose `error` says why.
[[nodiscard]] RiemannAnswer parse_answer(std::string_view line);

/// A built-in solver behind the protocol: each problem goes through problem_json, answer_line and
/// parse_answer, the path an external command's answers take.
[[nodiscard]] std::unique_ptr<RiemannSubject> builtin_subject(RiemannSolverKind solver, WaveSpeeds ws);

/// An external command (run with /bin/sh -c), fed all problems of a batch on stdin and read line by
/// line; killed after `timeout_seconds` for the batch. Its stderr is kept (the last 2 kB) for messages.
[[nodiscard]] std::unique_ptr<RiemannSubject> command_subject(std::string command, double timeout_seconds);

/// The report card as JSON (with provenance) and as Markdown: per check the invariant, whether it is
/// claimed, the problems, the worst residual and its problem, the bound and its reason, the verdict;
/// then the error against the exact solver by problem class and the cost per problem.
[[nodiscard]] io::OrderedJson to_json(const RiemannCard& card);
[[nodiscard]] std::string to_markdown(const RiemannCard& card);

/// Several solvers' cards side by side (the league table): per solver the checks it holds and
/// fails, its sigma* error against the exact solver (median) by problem class and impact speed,
/// and its cost per problem.
[[nodiscard]] io::OrderedJson league_json(std::span<const RiemannCard> cards);
[[nodiscard]] std::string league_markdown(std::span<const RiemannCard> cards);

}  // namespace ep1d::harness
