// Scene input the parser must never see, or must answer in bounded work: files that are not
// regular or too large, nesting deeper than the limits (the TOML parser recurses once per
// level), floods of unknown keys, and control characters that would reach a terminal raw.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "suffusion/common/config.hpp"
#include "suffusion/element_files/element_scene.hpp"
#include "scene_diagnostics.hpp"
#include "temp_dir.hpp"

namespace suffusion::config {
namespace {

const SchemaRegistry kinds = {&element_schema()};

std::vector<Diagnostic> diagnostics_of(const std::string& text) { return testing::diagnostics_of(text, kinds); }

std::string load_error(const std::string& path) {
  try {
    load_scene(path, kinds);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

std::string repeated(const std::string& part, int times) {
  std::string text;
  for (int k = 0; k < times; ++k) text += part;
  return text;
}

TEST(SceneInputLimits, ADirectoryOrADeviceIsRefusedBeforeItIsRead) {
  testing::TempDir dir;
  EXPECT_EQ(load_error(dir.path().string()), dir.path().string() + ": is a directory; a TOML file is expected");
  EXPECT_EQ(load_error("/dev/zero"),
            "/dev/zero: is not a regular file (a device, pipe or socket); a TOML file is expected");
}

TEST(SceneInputLimits, AFileOverOneMebibyteIsRefusedReadingOneByteMore) {
  testing::TempDir dir;
  const auto big = dir / "big.toml";
  std::ofstream(big) << "kind = \"element\"\nname = \"x\"\n" << std::string(1 << 20, '#') << '\n';
  EXPECT_EQ(load_error(big.string()),
            big.string() + ": is larger than 1048576 bytes (1 MiB), the largest TOML file accepted");
}

TEST(SceneInputLimits, DeepDottedKeysAndHeadersAreRefusedWhereTheyStand) {
  const std::string deep_key = "kind = \"element\"\nname = \"x\"\n" + repeated("a.", 50000) + "a = 1\n";
  auto d = diagnostics_of(deep_key);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where.line, 3u);
  EXPECT_EQ(d[0].where.column, 32u);  // the 16th dot
  EXPECT_EQ(d[0].message, "a key or table header of more than 16 dotted parts; at most 16 are accepted");

  d = diagnostics_of("kind = \"element\"\n[" + repeated("t.", 60000) + "t]\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where.line, 2u);

  d = diagnostics_of("kind = \"element\"\nx = {" + repeated("a.", 20) + "b = 1}\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("dotted parts"), std::string::npos);
}

TEST(SceneInputLimits, DeepArraysAndInlineTablesAreRefused) {
  auto d = diagnostics_of("kind = \"element\"\nx = " + repeated("[", 100000) + "\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message, "arrays and inline tables nested more than 16 deep; at most 16 are accepted");
  d = diagnostics_of("kind = \"element\"\nx = " + repeated("{a = ", 100) + "1" + repeated("}", 100) + "\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("nested more than 16 deep"), std::string::npos);
}

// Dots and brackets inside strings and comments, numbers and dates are no nesting.
TEST(SceneInputLimits, StringsCommentsAndNumbersDoNotCount) {
  const std::string text = "kind = \"element\"\nname = \"" + repeated("a.[{", 40) + "\"\n# " + repeated("a.b[", 40) +
                           "\ndescription = '''\n" + repeated("x.y.[", 40) + "\n'''\n[loading]\nschedule = \"steps\"\n"
                           "times = [0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5, 10.5, 11.5, 12.5, 13.5, 14.5, "
                           "15.5, 16.5, 17.5]\ngradients = [" + repeated("1.5, ", 17) + "1.5]\n";
  for (const Diagnostic& d : diagnostics_of(text)) {
    EXPECT_EQ(d.message.find("dotted parts"), std::string::npos) << d.format();
    EXPECT_EQ(d.message.find("nested more than"), std::string::npos) << d.format();
  }
  EXPECT_NO_THROW(parse_scene("kind = \"element\"\nname = \"x\"\n"
                              "[loading]\nschedule = \"constant\"\ngradient = 1.5\n",
                              "scene.toml", kinds));
}

TEST(SceneInputLimits, AFloodOfUnknownKeysGivesFiftyMessagesAndTheirCount) {
  std::string text = "kind = \"element\"\nname = \"x\"\n";
  for (int k = 0; k < 40000; ++k) text += "unknown_" + std::to_string(k) + " = 1\n";
  const auto d = diagnostics_of(text);
  ASSERT_EQ(d.size(), 51u);
  EXPECT_EQ(d[0].where.line, 3u);
  EXPECT_EQ(d[50].message, "and 39950 more problems (the first 50 are shown)");
}

TEST(SceneInputLimits, ControlCharactersAndNulAreEscapedInMessages) {
  std::string text = "kind = \"element\"\nname = \"x\"\n[permeability]\nlaw = \"a\\u0000b\\u001b[31m\"\n";
  try {
    parse_scene(text, "scene.toml", kinds);
    FAIL() << "an unknown permeability law was accepted";
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("key 'permeability.law' = \"a\\0b\\x1b[31m\": not an accepted value"), std::string::npos)
        << message;
    EXPECT_EQ(message.find('\x1b'), std::string::npos);
  }
}

}  // namespace
}  // namespace suffusion::config
