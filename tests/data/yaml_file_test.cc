// The toolkit's YAML reader: aliases are fine until they expand without bound, a key given twice
// is refused with its line, and only regular files are read.

#include "rose/data/yaml_file.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "test_support.h"

namespace rose::data {
namespace {

void expect_refused(const std::filesystem::path& path, const std::string& words) {
  try {
    load_yaml_file(path);
    ADD_FAILURE() << path << " was read";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
  }
}

TEST(YamlFile, ReadsAliasesThatStaySmall) {
  testing::TemporaryFolder folder;
  testing::write_text(folder / "a.yaml",
                      "base: &base {lr: 2.0e-4, steps: 10}\n"
                      "first: *base\nsecond: *base\n");
  const YAML::Node root = load_yaml_file(folder / "a.yaml");
  EXPECT_EQ(root["second"]["steps"].as<int>(), 10);
}

TEST(YamlFile, RefusesAliasesThatExpandWithoutBound) {
  testing::TemporaryFolder folder;
  // Nine levels of nine aliases each: 471 bytes that stand for 9^9 (387 million) values.
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (char level = 'b'; level <= 'i'; ++level) {
    const char previous = static_cast<char>(level - 1);
    text += std::string(1, level) + ": &" + level + " [";
    for (int i = 0; i < 9; ++i) text += std::string(i ? ", " : "") + "*" + previous;
    text += "]\n";
  }
  testing::write_text(folder / "bomb.yaml", text);
  ASSERT_LT(text.size(), 600u);
  expect_refused(folder / "bomb.yaml", "expands to more than 1000000 values");
}

TEST(YamlFile, RefusesAKeyGivenTwice) {
  testing::TemporaryFolder folder;
  testing::write_text(folder / "twice.yaml", "name: a\nsteps: 10\nloss:\n  tau: 1\n  tau: 2\n");
  expect_refused(folder / "twice.yaml", "line 5: the key 'tau' appears twice in one mapping");
}

TEST(YamlFile, ReadsOnlyRegularFiles) {
  testing::TemporaryFolder folder;
  expect_refused("/dev/zero", "not a regular file");
  expect_refused(folder.path(), "not a regular file");
  expect_refused(folder / "absent.yaml", "file does not exist");
  EXPECT_THROW(load_yaml_file(""), core::UsageError);
}

TEST(YamlFile, AFileThatMustBeAMapSaysWhatItMustBe) {
  testing::TemporaryFolder folder;
  for (const std::string text : {"- a\n- b\n", "42\n", ""}) {
    testing::write_text(folder / "x.yaml", text);
    try {
      load_yaml_map(folder / "x.yaml", "a benchmark suite");
      ADD_FAILURE() << "'" << text << "' was read";
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), folder / "x.yaml");
      EXPECT_NE(std::string(error.what()).find("a benchmark suite must be a map of key: value"),
                std::string::npos)
          << error.what();
    }
  }
  testing::write_text(folder / "x.yaml", "name: a\n");
  EXPECT_EQ(load_yaml_map(folder / "x.yaml", "a suite")["name"].as<std::string>(), "a");
}

}  // namespace
}  // namespace rose::data
