// ep1d/core/error.hpp — the two kinds of failure ep1d reports.
//
// InputError: bad input (a scene, a state, a material, a command-line value). It names the field by
//   its JSON path ("layers[1].initial.rho") and says what was expected. The CLI adds the file name
//   and exits with code 2.
// PhysicsError: a state the model cannot continue from (rho <= 0, c^2 <= 0, the EOS singularity,
//   NaN, no bracket for a root). Kernels return or throw it with where it happened; a run that
//   stops on it exits with code 3.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace ep1d {

/// A number as error messages print it: 17 significant digits, so the value round-trips.
[[nodiscard]] inline std::string format_number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

class InputError : public std::runtime_error {
 public:
  InputError(std::string path, const std::string& what)
      : std::runtime_error(path.empty() ? what : path + ": " + what), path_(std::move(path)) {}
  /// JSON path (or option name) of the offending field; empty when the whole input is at fault.
  const std::string& path() const noexcept { return path_; }

  /// The same error, its message prefixed with the file it came from ("scene.json: layers[0].x: ...").
  [[nodiscard]] InputError in_file(const std::string& file) const {
    InputError e("", file + ": " + what());
    e.path_ = path_;
    return e;
  }

 private:
  std::string path_;
};

class PhysicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ep1d
