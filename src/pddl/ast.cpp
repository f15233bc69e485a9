#include "pddl/ast.hpp"

#include <algorithm>

namespace asymov::pddl {

bool Domain::hasRequirement(const std::string& r) const {
  return std::find(requirements.begin(), requirements.end(), r) != requirements.end();
}

const PredicateDecl* Domain::findPredicate(const std::string& n) const {
  for (const auto& p : predicates)
    if (p.name == n) return &p;
  return nullptr;
}

const FunctionDecl* Domain::findFunction(const std::string& n) const {
  for (const auto& f : functions)
    if (f.name == n) return &f;
  return nullptr;
}

const ActionDecl* Domain::findAction(const std::string& n) const {
  for (const auto& a : actions)
    if (a.name == n) return &a;
  return nullptr;
}

bool Domain::isSubtype(const std::string& type, const std::string& ancestor) const {
  if (type == ancestor || ancestor == "object") return true;
  // Depth-first over the declared parents; type graphs are tiny and acyclic (the parser checks).
  std::vector<std::string> stack{type};
  std::vector<std::string> seen;
  while (!stack.empty()) {
    std::string t = stack.back();
    stack.pop_back();
    if (t == ancestor) return true;
    if (std::find(seen.begin(), seen.end(), t) != seen.end()) continue;
    seen.push_back(t);
    for (const auto& decl : types)
      if (decl.name == t)
        for (const auto& p : decl.parents) stack.push_back(p);
  }
  return false;
}

}  // namespace asymov::pddl
