// Strict JSON reading (io/json_reader.hpp): every error names the JSON path; files are written
// atomically.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ep1d/core/error.hpp"
#include "ep1d_test.hpp"
#include "ep1d/io/json_reader.hpp"

namespace ep1d::io {
namespace {

TEST(JsonReader, UnknownKeysAreErrorsNamingThePath) {
  const Json j = Json::parse(R"({"a": 1, "b": 2})");
  ObjectReader r(j, "top");
  (void)r.number("a");
  EXPECT_EQ(test::input_error_message([&] { r.finish(); }).rfind("top.b: unknown key", 0), 0u);
}

TEST(JsonReader, MissingAndMistypedFields) {
  const Json j = Json::parse(R"({"a": "x", "t": true})");
  ObjectReader r(j, "m");
  EXPECT_EQ(test::input_error_message([&] { (void)r.number("zz"); }), "m.zz: missing required field");
  EXPECT_EQ(test::input_error_message([&] { (void)r.number("a"); }), "m.a: expected a number, got a string \"x\"");
  EXPECT_EQ(test::input_error_message([&] { (void)r.number("t"); }), "m.t: expected a number, got a boolean");
  EXPECT_EQ(test::input_error_message([] { ObjectReader(Json::array(), "m"); }), "m: expected an object, got an array");
}

TEST(JsonReader, MalformedJsonIsAnInputError) {
  EXPECT_NE(test::input_error_message([] { (void)parse_json_text("{\"a\": ", "--left"); }).find("--left: malformed JSON"),
            std::string::npos);
}

TEST(JsonReader, AtomicWriteLeavesNoTemporaryFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ep1d_atomic_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomic((dir / "out.json").string(), "{\"x\": 1}\n");
  std::ifstream in(dir / "out.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "{\"x\": 1}\n");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // no temporary left behind
  EXPECT_NE(test::input_error_message([&] { write_file_atomic((dir / "missing" / "x.json").string(), "{}"); }), "(no error)");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ep1d::io
