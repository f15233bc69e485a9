#pragma once
// A registry of named choices: the searches and heuristics of the task layer, the heuristic modes
// and learning strategies of the hybrid planner. Each entry has a name, a one-line description and
// a value (a factory, an enum value, or a struct of both with what the choice supports). The
// command line takes its choices, its --help text and its "unknown name" errors from here, so a
// new choice is one add() call.
//
//   Registry<Factory> heuristics("heuristic");
//   heuristics.add("ff", "relaxed plan", {&makeFF, {.preferredOperators = true}});
//   heuristics.at("lmcut");  // throws: unknown heuristic "lmcut" (expected one of: ff)
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace asymov {

template <class Value>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;  // one line, lower case, no final period
    Value value;
  };

  // `kind` names what the entries are, for messages: "search", "heuristic".
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  const std::string& kind() const { return kind_; }

  // Entries keep the order of registration (the order of --help). Throws std::logic_error for a
  // name registered twice or empty.
  Registry& add(std::string name, std::string description, Value value) {
    if (name.empty()) throw std::logic_error("Registry<" + kind_ + ">: an entry without a name");
    if (find(name)) throw std::logic_error("Registry<" + kind_ + ">: \"" + name + "\" registered twice");
    entries_.push_back({std::move(name), std::move(description), std::move(value)});
    return *this;
  }

  const std::vector<Entry>& entries() const { return entries_; }

  bool contains(std::string_view name) const { return find(name) != nullptr; }

  // The entry called `name`, or null.
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }

  // The entry called `name`; throws std::invalid_argument(unknownMessage(name)) otherwise.
  const Entry& at(std::string_view name) const {
    if (const Entry* e = find(name)) return *e;
    throw std::invalid_argument(unknownMessage(name));
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

  // "ff, add, max, goalcount".
  std::string nameList() const {
    std::string out;
    for (const Entry& e : entries_) out += (out.empty() ? "" : ", ") + e.name;
    return out;
  }

  // "unknown heuristic "lmcut" (expected one of: ff, add, max, goalcount)".
  std::string unknownMessage(std::string_view name) const {
    return "unknown " + kind_ + " \"" + std::string(name) + "\" (expected one of: " + nameList() + ")";
  }

  // "ff (relaxed plan), add (...), ...": the choices with their descriptions, for --help.
  std::string choicesHelp() const {
    return choicesHelp([](const Value&) { return std::string(); });
  }
  // The same with detail(value) after each description: "ff (relaxed plan; preferred operators)".
  template <class Detail>
  std::string choicesHelp(Detail detail) const {
    std::string out;
    for (const Entry& e : entries_) {
      std::string text = e.description;
      const std::string more = detail(e.value);
      if (!more.empty()) text += (text.empty() ? "" : "; ") + more;
      out += (out.empty() ? "" : ", ") + e.name + (text.empty() ? "" : " (" + text + ")");
    }
    return out;
  }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace asymov
