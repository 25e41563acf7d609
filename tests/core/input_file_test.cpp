// Strict reading of input files: regular files of bounded size holding UTF-8 text, and YAML
// without duplicate keys, runaway nesting or alias bombs.
#include "varplan/kit/loading/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/plugin/errors.h"

namespace varplan::detail {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name, const std::string& bytes) {
  const fs::path dir = fs::path(testing::TempDir()) / "input_file_test";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

std::string errorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(InputFile, ByteOrderMarkAndCrlfAreAcceptedAndNormalised) {
  const fs::path file = scratch("bom.yaml",
                                "\xEF\xBB\xBF"
                                "a: 1\r\nb: caf\xC3\xA9\r\n");
  EXPECT_EQ(readInputText(file), "a: 1\nb: caf\xC3\xA9\n");
  EXPECT_EQ(loadYamlFile(file)["b"].Scalar(), "caf\xC3\xA9");
}

TEST(InputFile, InvalidUtf8AndNulAreRefusedWithTheirLine) {
  EXPECT_NE(errorOf([] {
              readInputText(scratch("latin1.yaml", "a: 1\nb: caf\xE9\n"));
            }).find("latin1.yaml:2: is not UTF-8"),
            std::string::npos);
  EXPECT_NE(errorOf([] { readInputText(scratch("overlong.yaml", "a: \xC0\x80\n")); }).find("is not UTF-8"),
            std::string::npos);
  EXPECT_NE(
      errorOf([] { readInputText(scratch("surrogate.yaml", "a: \xED\xA0\x80\n")); }).find("is not UTF-8"),
      std::string::npos);
  EXPECT_NE(errorOf([] {
              readInputText(scratch("nul.yaml", std::string("a: 1\n\0", 6)));
            }).find("nul.yaml:2: holds a NUL byte"),
            std::string::npos);
}

TEST(InputFile, DirectoriesFifosAndLargeFilesAreRefusedUnread) {
  const fs::path dir = fs::path(testing::TempDir()) / "input_file_test";
  fs::create_directories(dir);
  EXPECT_NE(errorOf([&] { readInputText(dir); }).find("is a directory"), std::string::npos);
  const fs::path fifo = dir / "fifo.yaml";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorOf([&] { readInputText(fifo); }).find("is not a regular file"),
            std::string::npos);  // no block
  EXPECT_NE(errorOf([&] { readInputText(dir / "absent.yaml"); }).find("absent.yaml: file not found"),
            std::string::npos);
  const fs::path big = scratch("big.yaml", std::string(2000, 'x'));
  EXPECT_NE(errorOf([&] {
              readInputText(big, 1000);
            }).find("is 2000 bytes; the largest file varplan reads is 1000"),
            std::string::npos);
}

TEST(YamlText, DuplicateKeysAtAnyDepthNameBothLines) {
  EXPECT_NE(errorOf([] {
              loadYamlText("a: 1\nb:\n  c: 1\n  c: 2\n", "x.yaml");
            }).find("x.yaml:4:3: duplicate key 'c' (first at line 3)"),
            std::string::npos);
  EXPECT_NE(errorOf([] { loadYamlText("list:\n  - {p: 1, p: 2}\n", "x.yaml"); }).find("duplicate key 'p'"),
            std::string::npos);
  EXPECT_EQ(loadYamlText("a: {p: 1}\nb: {p: 1}\n", "x.yaml")["b"]["p"].as<int>(), 1);  // same key, other maps
}

TEST(YamlText, KeysThatAreNotNamesAreRefused) {  // fuzz_set found `bvp_solver={,: 1}` crashing
  EXPECT_NE(
      errorOf([] { loadYamlText("bvp_solver: {,: 1}\n", "x.yaml"); }).find("a key must be a non-empty name"),
      std::string::npos);
  EXPECT_NE(errorOf([] { loadYamlText("? [a, b]\n: 1\n", "x.yaml"); }).find("a key must be a non-empty name"),
            std::string::npos);
}

TEST(YamlText, DeepNestingAndAliasBombsAreRefused) {
  const std::string deep = "a: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_NE(errorOf([&] { loadYamlText(deep, "deep.yaml"); }).find("deep.yaml:1: YAML nested more than 100"),
            std::string::npos);
  std::ostringstream bomb;  // ten times more nodes at each level: 10^9 through aliases
  bomb << "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 9; ++level) {
    bomb << 'a' << level << ": &a" << level << " [";
    for (int k = 0; k < 10; ++k) bomb << (k ? ", " : "") << "*a" << level - 1;
    bomb << "]\n";
  }
  EXPECT_NE(errorOf([&] { loadYamlText(bomb.str(), "bomb.yaml"); }).find("counting each use of an alias"),
            std::string::npos);
}

}  // namespace
}  // namespace varplan::detail
