#pragma once
// Strict reading of YAML documents with file:line:column in every error (used by the world
// loader, and meant for the other YAML files of asymov). Wraps yaml-cpp; every problem is
// reported as asymov::InputError, never as a yaml-cpp exception.
//
//   yaml::Document doc = yaml::Document::fromFile(path);
//   yaml::Map top(doc, doc.root(), "world file", {"name", "robots"});
//   std::string name = doc.string(top.require("name"), "name");
//
// Lines and columns in messages count from 1 (yaml-cpp's Mark counts from 0).
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"

namespace asymov::io::yaml {

class Document {
 public:
  // Parses `text`; `file` is the name used in messages. Throws InputError on a syntax error.
  static Document fromString(const std::string& text, std::string file);
  // Reads and parses a file. Throws InputError when it cannot be read or parsed.
  static Document fromFile(const std::filesystem::path& path);

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

  SourceLocation at(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

  // Typed scalars: each fails with "expected <kind> for <what>" when the node is of another kind.
  std::string string(const YAML::Node& node, const std::string& what) const;
  double number(const YAML::Node& node, const std::string& what) const;  // finite
  bool boolean(const YAML::Node& node, const std::string& what) const;   // true or false
  // A sequence (an empty one for a null node when allowNull).
  std::vector<YAML::Node> sequence(const YAML::Node& node, const std::string& what, bool allowNull = false) const;
  // A sequence of exactly `count` numbers.
  std::vector<double> numbers(const YAML::Node& node, const std::string& what, std::size_t count) const;
  // "a map", "a list", "a number or name", "nothing".
  static std::string kindOf(const YAML::Node& node);

 private:
  Document(YAML::Node root, std::string file) : root_(std::move(root)), file_(std::move(file)) {}
  YAML::Node root_;
  std::string file_;
};

// A YAML map whose keys are checked: unknown keys and duplicate keys are errors.
class Map {
 public:
  // Fails unless `node` is a map whose keys are all in `allowed`.
  Map(const Document& doc, const YAML::Node& node, std::string what, std::initializer_list<std::string_view> allowed);

  bool has(std::string_view key) const;
  // The value, or a null-typed invalid node when absent (check with has()).
  YAML::Node get(std::string_view key) const;
  // The value; fails with "missing required key" (at the map) when absent.
  YAML::Node require(std::string_view key) const;
  // The key node itself (for its location), or the map when absent.
  YAML::Node keyNode(std::string_view key) const;

  const YAML::Node& node() const { return node_; }
  const std::string& what() const { return what_; }

 private:
  struct Entry {
    std::string key;
    YAML::Node keyNode;
    YAML::Node value;
  };
  const Document* doc_;
  YAML::Node node_;
  std::string what_;
  std::vector<Entry> entries_;
};

}  // namespace asymov::io::yaml
