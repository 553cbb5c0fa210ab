// The shared YAML reads (grf/yaml_read.hpp): where errors point, what they say was found, the
// typed reads, key checks of a map, documents and files.
#include "grf/yaml_read.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace grf::yaml {
namespace {

// The message of the ScenarioError `f` throws ("" if none).
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return {};
}

Value valueOf(const Source& src, const std::string& text) {
  const YAML::Node n = YAML::Load("\n" + text);  // the value on line 2
  return Value(src, n, "k", n.Mark());
}

TEST(YamlRead, LocationIsTheLineOrTheOverride) {
  Source src{"f.yaml", {}};
  YAML::Mark line3;
  line3.line = 2;
  EXPECT_EQ(location(src, "a.b", line3), "f.yaml:3");
  EXPECT_EQ(location(src, "a.b", YAML::Mark::null_mark()), "f.yaml");
  src.overrides = {{"a", "a={b: 1}"}, {"c.d", "c.d=2"}};
  EXPECT_EQ(location(src, "a.b", line3), "--set a={b: 1}");  // set a map above the key
  EXPECT_EQ(location(src, "c", line3), "--set c.d=2");       // changed inside the key
  EXPECT_EQ(location(src, "e", line3), "f.yaml:3");
  EXPECT_EQ(errorOf([&] { fail(src, "e", line3, "bad"); }), "f.yaml:3: e: bad");
  EXPECT_EQ(errorOf([&] { fail(src, "", line3, "bad"); }), "f.yaml:3: bad");
}

TEST(YamlRead, DescribeSaysWhatWasFound) {
  EXPECT_EQ(describe(YAML::Load("~")), "null");
  EXPECT_EQ(describe(YAML::Load("[1]")), "a list");
  EXPECT_EQ(describe(YAML::Load("{a: 1}")), "a map");
  EXPECT_EQ(describe(YAML::Load("abc")), "'abc'");
  EXPECT_EQ(describe(YAML::Load("\"abc\"")), "the string \"abc\"");
}

TEST(YamlRead, Numbers) {
  const Source src{"f.yaml", {}};
  EXPECT_EQ(valueOf(src, "+2.5").number(kPositive), 2.5);
  EXPECT_EQ(errorOf([&] { valueOf(src, "0").number(kPositive); }), "f.yaml:2: k: must be > 0, got 0");
  EXPECT_EQ(errorOf([&] { valueOf(src, "\"1\"").number(kAny); }),
            "f.yaml:2: k: expected a number, got the string \"1\"");
  EXPECT_EQ(errorOf([&] { valueOf(src, ".inf").number(kAny); }), "f.yaml:2: k: must be a finite number, got .inf");
  EXPECT_EQ(errorOf([&] { valueOf(src, "1").number(kUnitHalfOpen); }), "f.yaml:2: k: must be in [0, 1), got 1");
  EXPECT_EQ(parseDouble("1e3"), 1000.0);
  EXPECT_FALSE(parseDouble("++1"));
  EXPECT_FALSE(parseDouble("1x"));
}

TEST(YamlRead, Integers) {
  const Source src{"f.yaml", {}};
  EXPECT_EQ(valueOf(src, "+010").unsignedInt(0, 100), 10u);
  EXPECT_EQ(valueOf(src, "-0").unsignedInt(0, 100), 0u);
  EXPECT_EQ(errorOf([&] { valueOf(src, "-1").unsignedInt(0, 100); }), "f.yaml:2: k: must be in [0, 100], got -1");
  EXPECT_EQ(errorOf([&] { valueOf(src, "1.5").unsignedInt(0, 100); }), "f.yaml:2: k: must be an integer, got 1.5");
  EXPECT_EQ(errorOf([&] { valueOf(src, "0x10").unsignedInt(0, 100); }), "f.yaml:2: k: expected an integer, got '0x10'");
  EXPECT_EQ(parseDigits("18446744073709551615"), 18446744073709551615ull);
  EXPECT_FALSE(parseDigits("18446744073709551616"));
  EXPECT_FALSE(parseDigits("+1"));
  EXPECT_FALSE(parseDigits(""));
}

TEST(YamlRead, StringsAndBooleans) {
  const Source src{"f.yaml", {}};
  EXPECT_EQ(valueOf(src, "abc").string(), "abc");
  EXPECT_EQ(errorOf([&] { valueOf(src, "[a]").string("a path"); }), "f.yaml:2: k: expected a path, got a list");
  for (const char* yes : {"true", "True", "TRUE", "yes", "on", "y"}) {
    EXPECT_TRUE(valueOf(src, yes).boolean()) << yes;
  }
  for (const char* no : {"false", "no", "Off", "n"}) EXPECT_FALSE(valueOf(src, no).boolean()) << no;
  EXPECT_EQ(errorOf([&] { valueOf(src, "maybe").boolean(); }), "f.yaml:2: k: expected true or false, got 'maybe'");
  EXPECT_EQ(errorOf([&] { valueOf(src, "{a: 1}").boolean(); }), "f.yaml:2: k: expected true or false, got a map");
}

TEST(YamlRead, SectionChecksItsKeys) {
  const Source src{"f.yaml", {}};
  auto section = [&](const std::string& text) {
    const YAML::Node n = YAML::Load(text);
    return Section(src, n, "s", n.Mark(), {"a", "b"});
  };
  const Section ok = section("b: 2\na: [1]\n");
  EXPECT_TRUE(ok.has("a"));
  EXPECT_EQ(ok.get("b")->key(), "s.b");
  EXPECT_EQ(ok.markOf("b").line, 0);  // a scalar: its own line
  EXPECT_EQ(ok.markOf("a").line, 1);  // a list: its key's line
  EXPECT_FALSE(ok.get("c"));
  EXPECT_EQ(errorOf([&] { section("a: 1\nc: 2\n"); }), "f.yaml:2: s.c: unknown key (known keys in s: a, b)");
  EXPECT_EQ(errorOf([&] { section("a: 1\na: 2\n"); }), "f.yaml:2: s.a: duplicate key");
  EXPECT_EQ(errorOf([&] { section("? [a]\n: 1\n"); }), "f.yaml:1: s: keys must be plain names, got a list");
  EXPECT_EQ(errorOf([&] { section("[1]"); }), "f.yaml:1: s: expected a map of keys, got a list");
  EXPECT_FALSE(section("~").has("a"));  // null: an empty section
}

TEST(YamlRead, OneDocument) {
  EXPECT_TRUE(loadDocument("", "f.yaml", "scenario file").IsNull());
  EXPECT_EQ(loadDocument("a: 1\n", "f.yaml", "scenario file")["a"].Scalar(), "1");
  EXPECT_EQ(errorOf([] { loadDocument("a: 1\n---\nb: 2\n", "f.yaml", "experiment file"); }),
            "f.yaml:3: an experiment file holds one YAML document, this is the second");
  EXPECT_EQ(
      errorOf([] { loadDocument("a: 1\n  b: 2\n", "f.yaml", "scenario file"); }).rfind("f.yaml:2: invalid YAML: ", 0),
      0u);
}

TEST(YamlRead, Files) {
  const auto dir = std::filesystem::temp_directory_path() / "grf_yaml_read_test";
  std::filesystem::create_directories(dir);
  const std::string missing = (dir / "missing.yaml").string();
  EXPECT_EQ(errorOf([&] { readTextFile(missing, "scenario file"); }), missing + ": scenario file not found");
  EXPECT_EQ(errorOf([&] { readTextFile(dir.string(), "experiment file"); }),
            dir.string() + ": is a directory, not an experiment file");
  std::ofstream(dir / "x.yaml") << "a: 1\n";
  EXPECT_EQ(readTextFile((dir / "x.yaml").string(), "scenario file"), "a: 1\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace grf::yaml
