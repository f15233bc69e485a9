// The names of a TAMP benchmark problem against its PDDL problem file (tamp_xml_detail.hpp).
// The PDDL files distributed with the benchmark have flaws of their own (undeclared types and
// names), so they are scanned for tokens, not parsed.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/tamp_xml_detail.hpp"

namespace asymov::io::detail {

namespace fs = std::filesystem;

namespace {

struct Token {
  std::string text;  // lower case
  int line = 0;
};

std::vector<Token> tokens(const std::string& text) {
  std::vector<Token> out;
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (c == '(' || c == ')') {
      out.push_back({std::string(1, c), line});
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    std::string word;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '(' && text[i] != ')' &&
           text[i] != ';')
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i++])));
    out.push_back({word, line});
  }
  return out;
}

// The tokens of the section that opens with "(" `key`, up to its closing ")".
std::vector<Token> section(const std::vector<Token>& all, const std::string& key) {
  for (std::size_t i = 1; i < all.size(); ++i) {
    if (all[i].text != key || all[i - 1].text != "(") continue;
    std::vector<Token> out;
    int depth = 1;
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (all[j].text == "(") ++depth;
      if (all[j].text == ")" && --depth == 0) return out;
      out.push_back(all[j]);
    }
    return out;
  }
  return {};
}

// The rules, in order: the name itself; '_' to '-'; the first word dropped; the first letter and
// the trailing number ("disc1" -> "d1").
std::vector<std::pair<std::string, std::string>> candidates(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  std::vector<std::pair<std::string, std::string>> out{{lower, "the same name"}};
  std::string hyphen = lower;
  std::replace(hyphen.begin(), hyphen.end(), '_', '-');
  out.emplace_back(hyphen, "'_' written '-'");
  const auto sep = lower.find_first_of("_-");
  if (sep != std::string::npos && sep + 1 < lower.size()) out.emplace_back(lower.substr(sep + 1), "the first word dropped");
  std::size_t digits = lower.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(lower[digits - 1]))) --digits;
  if (digits > 1 && digits < lower.size() && std::isalpha(static_cast<unsigned char>(lower[0])))
    out.emplace_back(lower.substr(0, 1) + lower.substr(digits), "its first letter and its number");
  return out;
}

}  // namespace

void compareTampNames(const TampProblem& problem, const fs::path& pddl, std::vector<TampDiagnostic>& diagnostics) {
  std::ifstream in(pddl, std::ios::binary);
  if (!in) throw InputError(SourceLocation{pddl.string(), 0, 0}, "file not found or not readable (--pddl)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const auto all = tokens(buffer.str());
  std::map<std::string, int> declared;  // name -> line
  const auto objects = section(all, ":objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].text == "-") {
      ++i;  // the type
      continue;
    }
    declared.emplace(objects[i].text, objects[i].line);
  }
  auto add = [&](TampDiagnostic::Kind kind, const std::string& file, int line, const std::string& m) {
    diagnostics.push_back({kind, file, line, m});
  };
  std::set<std::string> matched;
  for (const auto& o : problem.objects) {
    std::string found, rule;
    for (const auto& [candidate, why] : candidates(o.name))
      if (declared.count(candidate)) {
        found = candidate;
        rule = why;
        break;
      }
    if (found.empty()) {
      add(TampDiagnostic::Kind::kNote, problem.file, o.nameLine,
          "object '" + o.name + "' has no counterpart in " + pddl.filename().string() + "'s :objects (geometry only)");
      continue;
    }
    matched.insert(found);
    if (rule != "the same name")
      add(TampDiagnostic::Kind::kWarning, problem.file, o.nameLine,
          "object '" + o.name + "' is '" + found + "' in " + pddl.filename().string() + " (line " +
              std::to_string(declared.at(found)) + "; rule 'pddl-name': " + rule +
              "): the world keeps the file's name; the links file must map them");
  }
  for (const auto& [name, line] : declared)
    if (!matched.count(name))
      add(TampDiagnostic::Kind::kWarning, pddl.string(), line,
          "PDDL object '" + name + "' is no object of " + fs::path(problem.file).filename().string());
  // Names the facts use but :objects does not declare.
  for (const char* key : {":init", ":goal"}) {
    const auto facts = section(all, key);
    for (std::size_t i = 0; i + 1 < facts.size(); ++i) {
      if (facts[i].text != "(") continue;
      const std::string& head = facts[i + 1].text;
      if (head == "and" || head == "or" || head == "not" || head == "(") continue;
      for (std::size_t j = i + 2; j < facts.size() && facts[j].text != ")" && facts[j].text != "("; ++j)
        if (!declared.count(facts[j].text) && facts[j].text[0] != '?')
          add(TampDiagnostic::Kind::kWarning, pddl.string(), facts[j].line,
              "(" + head + " ...) in " + key + " names '" + facts[j].text + "', which :objects does not declare");
    }
  }
}

}  // namespace asymov::io::detail
