#include "io/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/temp_dir.hpp"

namespace asymov::io::yaml {
namespace {

// The message of the InputError that `fn` throws, or "" (with a test failure) if none.
template <class Fn>
std::string errorOf(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

TEST(YamlReader, SyntaxErrorsGiveFileLineAndColumn) {
  std::string message = errorOf([] { Document::fromString("a: 1\nb: [1, 2\nc: 3\n", "t.yaml"); });
  EXPECT_EQ(message.rfind("t.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("YAML syntax"), std::string::npos) << message;
  message = errorOf([] { Document::fromString("a: 1\n  b: 2\n", "t.yaml"); });
  EXPECT_NE(message.find("t.yaml:2:"), std::string::npos) << message;
}

TEST(YamlReader, DeepNestingIsAnErrorNotACrash) {
  std::string deep(100000, '[');
  std::string message = errorOf([&] { Document::fromString(deep, "deep.yaml"); });
  EXPECT_NE(message.find("deep.yaml"), std::string::npos);
}

TEST(YamlReader, TypedScalars) {
  auto doc = Document::fromString(
      "n: 2.5\nm: -1e-3\np: +4\ns: hello\nb: true\nbad: 2.5x\ninf: .inf\n"
      "nothing:\nlist: [1, 2, 3]\n",
      "t.yaml");
  Map m(doc, doc.root(), "test", {"n", "m", "p", "s", "b", "bad", "inf", "nothing", "list"});
  EXPECT_EQ(doc.number(m.get("n"), "n"), 2.5);
  EXPECT_EQ(doc.number(m.get("m"), "m"), -1e-3);
  EXPECT_EQ(doc.number(m.get("p"), "p"), 4);
  EXPECT_EQ(doc.string(m.get("s"), "s"), "hello");
  EXPECT_TRUE(doc.boolean(m.get("b"), "b"));
  EXPECT_EQ(doc.numbers(m.get("list"), "list", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(errorOf([&] { doc.number(m.get("bad"), "the size"); }),
            "t.yaml:6:6: error: expected a number for the size, got '2.5x'");
  EXPECT_NE(errorOf([&] { doc.number(m.get("inf"), "x"); }).find("t.yaml:7:"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.number(m.get("list"), "x"); }).find("got a list"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.string(m.get("nothing"), "x"); }).find("got nothing"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.boolean(m.get("s"), "x"); }).find("t.yaml:4:"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.numbers(m.get("list"), "x", 2); }).find("a list of 3"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.sequence(m.get("n"), "x"); }).find("expected a list"), std::string::npos);
}

TEST(YamlReader, MapChecksKeys) {
  auto doc = Document::fromString("top:\n  a: 1\n  colour: 2\n", "k.yaml");
  Map top(doc, doc.root(), "the file", {"top"});
  EXPECT_EQ(errorOf([&] {
              Map(doc, top.get("top"), "a shape", {"a", "color"});
            }),
            "k.yaml:3:3: error: unknown key 'colour' in a shape; expected one of: a, color");
  Map inner(doc, top.get("top"), "a shape", {"a", "colour", "name"});
  EXPECT_TRUE(inner.has("a"));
  EXPECT_FALSE(inner.has("name"));
  EXPECT_EQ(errorOf([&] { inner.require("name"); }), "k.yaml:2:3: error: missing required key 'name' in a shape");
  EXPECT_EQ(doc.at(inner.keyNode("colour")).line, 3);
}

TEST(YamlReader, DuplicateKeysAndMergeKeys) {
  auto doc = Document::fromString("a: 1\nb: 2\na: 3\n", "d.yaml");
  EXPECT_EQ(errorOf([&] {
              Map(doc, doc.root(), "the file", {"a", "b"});
            }),
            "d.yaml:3:1: error: duplicate key 'a' in the file (first at line 1)");
  auto merge = Document::fromString("base: &b {x: 1}\nother:\n  <<: *b\n", "m.yaml");
  Map top(merge, merge.root(), "the file", {"base", "other"});
  EXPECT_NE(errorOf([&] { Map(merge, top.get("other"), "other", {"x"}); }).find("merge keys"), std::string::npos);
}

TEST(YamlReader, NotAMap) {
  auto doc = Document::fromString("- 1\n- 2\n", "l.yaml");
  EXPECT_EQ(errorOf([&] { Map(doc, doc.root(), "the world file", {"a"}); }),
            "l.yaml:1:1: error: expected a map for the world file, got a list");
}

TEST(YamlReader, Files) {
  asymov::testing::TempDir dir;
  auto file = dir.write("ok.yaml", "a: 1\n");
  auto doc = Document::fromFile(file);
  EXPECT_EQ(doc.file(), file.string());
  EXPECT_EQ(errorOf([&] { Document::fromFile(dir.path() / "missing.yaml"); }),
            (dir.path() / "missing.yaml").string() + ": error: file not found");
  EXPECT_NE(errorOf([&] { Document::fromFile(dir.path()); }).find("directory"), std::string::npos);
}

}  // namespace
}  // namespace asymov::io::yaml
