#include "ep1d/harness/provenance.hpp"

#include <array>
#include <cstdio>

#ifndef EP1D_COMPILER
#define EP1D_COMPILER "unknown"
#endif
#ifndef EP1D_BUILD_TYPE
#define EP1D_BUILD_TYPE "unknown"
#endif
#ifndef EP1D_SOURCE_DIR
#define EP1D_SOURCE_DIR "."
#endif
#ifndef EP1D_VERSION
#define EP1D_VERSION "0"
#endif

namespace ep1d::harness {
namespace {

std::string run_git(const std::string& args) {
  const std::string cmd = "git -C '" + std::string(EP1D_SOURCE_DIR) + "' " + args + " 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return {};
  std::string out;
  std::array<char, 256> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  if (::pclose(p) != 0) return {};
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

const Provenance& provenance() {
  static const Provenance p = [] {
    Provenance q;
    q.git_sha = run_git("rev-parse HEAD");
    if (q.git_sha.empty()) q.git_sha = "unknown";
    q.git_dirty = !run_git("status --porcelain --untracked-files=no").empty();
    q.compiler = EP1D_COMPILER;
    q.build_type = EP1D_BUILD_TYPE;
    q.version = EP1D_VERSION;
    return q;
  }();
  return p;
}

io::OrderedJson to_json(const Provenance& p) {
  return io::OrderedJson{{"git_sha", p.git_sha}, {"git_dirty", p.git_dirty}, {"compiler", p.compiler},
                     {"build_type", p.build_type}, {"ep1d_version", p.version}};
}

std::string source_dir() { return EP1D_SOURCE_DIR; }

}  // namespace ep1d::harness
