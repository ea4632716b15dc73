// The scheme protocol (scheme_protocol.hpp).
#include "ep1d/harness/scheme_protocol.hpp"

#include <signal.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "child_process.hpp"
#include "ep1d/core/error.hpp"
#include "ep1d/core/material.hpp"
#include "ep1d/io/model_json.hpp"

namespace ep1d::harness {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string substitute(std::string cmd, const std::string& key, const std::string& value) {
  for (std::size_t pos = cmd.find(key); pos != std::string::npos; pos = cmd.find(key, pos + value.size()))
    cmd.replace(pos, key.size(), value);
  return cmd;
}

}  // namespace

io::OrderedJson protocol_scene(const io::Json& doc, const scheme::Scene& scene) {
  io::OrderedJson out = io::OrderedJson::parse(doc.dump());
  // Materials inline: a built-in name becomes its parameters.
  for (auto& [key, m] : out.at("materials").items()) {
    if (m.is_string()) {
      io::OrderedJson inline_m = io::to_json(builtin_material(m.get<std::string>()));
      inline_m.erase("name");
      m = std::move(inline_m);
    }
  }
  auto& layers = out.at("layers");
  for (std::size_t k = 0; k < layers.size() && k < scene.layers.size(); ++k) layers[k]["cells"] = scene.layers[k].cells;
  out.erase("options");  // ep1d's scheme options are not the external code's
  return out;
}

LevelRunner command_level_runner(std::string command, io::Json scene_doc, std::string work_dir, double timeout) {
  return [command = std::move(command), doc = std::move(scene_doc), dir = std::move(work_dir), timeout](
             const scheme::Scene& scene, std::size_t cells) {
    namespace fs = std::filesystem;
    std::string stem = scene.name + "-" + std::to_string(cells);  // a family member's name has slashes
    for (char& ch : stem)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '.') ch = '_';
    const fs::path scene_file = fs::path(dir) / (stem + ".scene.json");
    const fs::path out_file = fs::path(dir) / (stem + ".out.json");
    fs::remove(out_file);
    io::write_file_atomic(scene_file.string(), protocol_scene(doc, scene).dump(1) + "\n");
    std::string cmd = substitute(command, "{scene}", quote(scene_file.string()));
    cmd = substitute(cmd, "{cells}", std::to_string(cells));
    cmd = substitute(cmd, "{out}", quote(out_file.string()));
    const std::string where = "scene " + scene.name + ", N = " + std::to_string(cells);
    ::signal(SIGPIPE, SIG_IGN);
    std::string out, err, status;
    const auto t0 = std::chrono::steady_clock::now();
    bool in_time = false;
    {
      detail::Child child(cmd);
      in_time = child.communicate("", t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(timeout)),
                                  out, err);
      status = child.wait();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string note = detail::stderr_note(err, 400);
    if (!in_time) throw std::runtime_error(where + ": the command did not finish within " + std::to_string(timeout) + " s" + note);
    if (!status.empty()) throw std::runtime_error(where + ": the command ended with " + status + note);
    if (!fs::exists(out_file)) throw std::runtime_error(where + ": the command wrote no " + out_file.string() + note);
    io::Json j;
    try {
      j = io::read_json_file(out_file.string());
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    LevelRun run;
    try {
      run.profile = profile_of(j, out_file.string());
    } catch (const InputError& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    run.t = j.contains("t") && j.at("t").is_number() ? j.at("t").get<double>() : scene.t_end;
    run.wall_s = wall;
    run.options = nullptr;
    return run;
  };
}

}  // namespace ep1d::harness
