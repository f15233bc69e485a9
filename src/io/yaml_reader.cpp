#include "io/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace asymov::io::yaml {

namespace {
SourceLocation locate(const std::string& file, const YAML::Mark& mark) {
  SourceLocation where{file, 0, 0};
  if (mark.line >= 0) where.line = mark.line + 1;
  if (mark.line >= 0 && mark.column >= 0) where.column = mark.column + 1;
  return where;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
}  // namespace

Document Document::fromString(const std::string& text, std::string file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(locate(file, e.mark), "YAML syntax: " + e.msg);
  }
  return Document(std::move(root), std::move(file));
}

Document Document::fromFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(SourceLocation{path.string()}, "file not found");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(SourceLocation{path.string()}, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path.string()}, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return fromString(text.str(), path.string());
}

SourceLocation Document::at(const YAML::Node& node) const {
  if (!node.IsDefined()) return SourceLocation{file_};
  return locate(file_, node.Mark());
}

void Document::fail(const YAML::Node& node, const std::string& message) const { throw InputError(at(node), message); }

std::string Document::kindOf(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "'" + node.Scalar() + "'";
}

std::string Document::string(const YAML::Node& node, const std::string& what) const {
  if (!node.IsDefined() || !node.IsScalar() || node.Scalar().empty())
    fail(node, "expected a name for " + what + ", got " + kindOf(node));
  return node.Scalar();
}

double Document::number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsDefined() || !node.IsScalar()) fail(node, "expected a number for " + what + ", got " + kindOf(node));
  std::string_view text = node.Scalar();
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    fail(node, "expected a number for " + what + ", got '" + node.Scalar() + "'");
  return value;
}

bool Document::boolean(const YAML::Node& node, const std::string& what) const {
  if (node.IsDefined() && node.IsScalar()) {
    std::string v = lower(node.Scalar());
    if (v == "true") return true;
    if (v == "false") return false;
  }
  fail(node, "expected true or false for " + what + ", got " + kindOf(node));
}

std::vector<YAML::Node> Document::sequence(const YAML::Node& node, const std::string& what, bool allowNull) const {
  std::vector<YAML::Node> out;
  if (allowNull && (!node.IsDefined() || node.IsNull())) return out;
  if (!node.IsDefined() || !node.IsSequence()) fail(node, "expected a list for " + what + ", got " + kindOf(node));
  for (const auto& item : node) out.push_back(item);
  return out;
}

std::vector<double> Document::numbers(const YAML::Node& node, const std::string& what, std::size_t count) const {
  if (!node.IsDefined() || !node.IsSequence() || node.size() != count)
    fail(node, "expected a list of " + std::to_string(count) + " numbers for " + what + ", got " +
                   (node.IsDefined() && node.IsSequence() ? "a list of " + std::to_string(node.size()) : kindOf(node)));
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(number(node[i], what));
  return out;
}

Map::Map(const Document& doc, const YAML::Node& node, std::string what, std::initializer_list<std::string_view> allowed)
    : doc_(&doc), node_(node), what_(std::move(what)) {
  if (!node.IsDefined() || !node.IsMap())
    doc.fail(node, "expected a map for " + what_ + ", got " + Document::kindOf(node));
  for (const auto& kv : node) {
    const YAML::Node& key = kv.first;
    if (!key.IsScalar()) doc.fail(key, "keys of " + what_ + " must be plain names");
    std::string name = key.Scalar();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      std::string hint = name == "<<" ? " (YAML merge keys are not supported; use models)" : "";
      doc.fail(key, "unknown key '" + name + "' in " + what_ + "; expected one of: " + list + hint);
    }
    for (const auto& e : entries_)
      if (e.key == name)
        doc.fail(key, "duplicate key '" + name + "' in " + what_ + " (first at line " +
                          std::to_string(doc.at(e.keyNode).line) + ")");
    entries_.push_back(Entry{name, key, kv.second});
  }
}

bool Map::has(std::string_view key) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
}

YAML::Node Map::get(std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key == key) return e.value;
  return YAML::Node();
}

YAML::Node Map::require(std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key == key) return e.value;
  doc_->fail(node_, "missing required key '" + std::string(key) + "' in " + what_);
}

YAML::Node Map::keyNode(std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key == key) return e.keyNode;
  return node_;
}

}  // namespace asymov::io::yaml
