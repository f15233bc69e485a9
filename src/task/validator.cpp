#include "task/validator.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace asymov::task {

// ------------------------------------------------------------------------------------------
// Plan files

std::vector<PlanStep> parsePlan(const std::string& text, const std::string& file) {
  std::vector<PlanStep> steps;
  int lineNo = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    ++lineNo;
    std::size_t i = 0;
    auto skipSpace = [&] {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    };
    auto fail = [&](const std::string& what) -> void {
      throw InputError({file, lineNo, static_cast<int>(i) + 1}, what);
    };
    skipSpace();
    if (i == line.size() || line[i] == ';') continue;
    // Optional "time:" prefix.
    if (line[i] != '(') {
      std::size_t j = i;
      while (j < line.size() && (std::isdigit(static_cast<unsigned char>(line[j])) || line[j] == '.')) ++j;
      if (j > i && j < line.size() && line[j] == ':') {
        i = j + 1;
        skipSpace();
      }
    }
    if (i == line.size() || line[i] != '(') fail("expected '(' starting a plan step");
    const int column = static_cast<int>(i) + 1;
    ++i;
    std::vector<std::string> words;
    while (true) {
      skipSpace();
      if (i == line.size()) fail("missing ')' closing the plan step");
      if (line[i] == ')') {
        ++i;
        break;
      }
      if (line[i] == '(' || line[i] == ';') fail(fmt::format("unexpected '{}' in a plan step", line[i]));
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j])) && line[j] != ')' && line[j] != '(')
        ++j;
      std::string w = line.substr(i, j - i);
      std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
      words.push_back(std::move(w));
      i = j;
    }
    if (words.empty()) {
      i = static_cast<std::size_t>(column);
      fail("empty plan step '()'");
    }
    skipSpace();
    // Optional "[duration]" suffix, then only a comment may follow.
    if (i < line.size() && line[i] == '[') {
      std::size_t close = line.find(']', i);
      if (close == std::string::npos) fail("missing ']' after a duration");
      i = close + 1;
      skipSpace();
    }
    if (i < line.size() && line[i] != ';') fail("unexpected text after the plan step");
    PlanStep step;
    step.action = words.front();
    step.arguments.assign(words.begin() + 1, words.end());
    step.where = {file, lineNo, column};
    steps.push_back(std::move(step));
  }
  return steps;
}

std::vector<PlanStep> parsePlanFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open plan file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parsePlan(buffer.str(), path);
}

// ------------------------------------------------------------------------------------------
// Validation

namespace {

using Binding = std::vector<std::pair<std::string, std::string>>;  // variable -> object

class Validator {
 public:
  Validator(const pddl::Domain& d, const pddl::Problem& p) : domain_(d), problem_(p) {
    for (const auto& c : d.constants) addObject(c);
    for (const auto& o : p.objects) addObject(o);
    for (const auto& a : p.init) state_.insert(key(a.predicate, groundArgs(a.arguments, {})));
    for (const auto& v : p.initValues)
      functionValues_[key(v.function.predicate, groundArgs(v.function.arguments, {}))] = v.value;
  }

  ValidationResult run(const std::vector<PlanStep>& plan) {
    ValidationResult r;
    r.generalCost = problem_.minimizeTotalCost;
    r.steps = static_cast<int>(plan.size());
    double cost = 0.0;
    for (std::size_t s = 0; s < plan.size(); ++s) {
      std::string why;
      double stepCost = 0.0;
      if (!apply(plan[s], why, stepCost)) {
        r.failedStep = static_cast<int>(s) + 1;
        r.reason = why;
        return r;
      }
      cost += r.generalCost ? stepCost : 1.0;
    }
    std::string why;
    if (!holds(problem_.goal, {}, &why)) {
      r.goalFailed = true;
      r.reason = "the goal does not hold at the end: " + why;
      return r;
    }
    r.valid = true;
    r.cost = static_cast<std::int64_t>(std::llround(cost));
    return r;
  }

 private:
  void addObject(const pddl::TypedName& o) {
    std::vector<std::string> types = o.types;
    if (types.empty()) types.push_back("object");
    auto [it, fresh] = objectTypes_.emplace(o.name, types);
    if (fresh) objectOrder_.push_back(o.name);
  }

  bool hasType(const std::string& object, const std::vector<std::string>& wanted) const {
    if (wanted.empty()) return objectTypes_.count(object) > 0;
    auto it = objectTypes_.find(object);
    if (it == objectTypes_.end()) return false;
    for (const auto& t : it->second)
      for (const auto& w : wanted)
        if (domain_.isSubtype(t, w)) return true;
    return false;
  }

  static std::string key(const std::string& predicate, const std::vector<std::string>& args) {
    std::string k = predicate;
    for (const auto& a : args) {
      k += ' ';
      k += a;
    }
    return k;
  }
  static std::string atomText(const std::string& predicate, const std::vector<std::string>& args) {
    return fmt::format("({})", key(predicate, args));
  }

  static const std::string& lookup(const Binding& b, const pddl::Term& t) {
    if (!t.isVariable) return t.name;
    for (auto it = b.rbegin(); it != b.rend(); ++it)
      if (it->first == t.name) return it->second;
    // The parser guarantees every variable is bound; reaching here is a bug.
    throw std::logic_error("validator: unbound variable " + t.name);
  }
  static std::vector<std::string> groundArgs(const std::vector<pddl::Term>& terms, const Binding& b) {
    std::vector<std::string> out;
    out.reserve(terms.size());
    for (const auto& t : terms) out.push_back(lookup(b, t));
    return out;
  }

  // Every assignment of objects to `vars`, calling f(binding) until it returns false.
  template <typename F>
  bool forEachAssignment(const std::vector<pddl::TypedName>& vars, Binding& b, std::size_t i, F&& f) const {
    if (i == vars.size()) return f(b);
    for (const auto& obj : objectOrder_) {
      if (!hasType(obj, vars[i].types)) continue;
      b.emplace_back(vars[i].name, obj);
      bool go = forEachAssignment(vars, b, i + 1, f);
      b.pop_back();
      if (!go) return false;
    }
    return true;
  }

  std::string text(const pddl::Condition& c, const Binding& b) const {
    using K = pddl::Condition::Kind;
    auto list = [&](const char* op) {
      std::string s(1, '(');
      s += op;
      for (const auto& ch : c.children) {
        s += ' ';
        s += text(ch, b);
      }
      s += ')';
      return s;
    };
    auto vars = [&] {
      std::string s = "(";
      for (std::size_t i = 0; i < c.variables.size(); ++i) s += (i ? " " : "") + c.variables[i].name;
      return s + ")";
    };
    switch (c.kind) {
      case K::kAtom: return atomText(c.atom.predicate, groundArgs(c.atom.arguments, b));
      case K::kEquals: return atomText("=", groundArgs(c.atom.arguments, b));
      case K::kNot: return fmt::format("(not {})", text(c.children[0], b));
      case K::kAnd: return list("and");
      case K::kOr: return list("or");
      case K::kImply: return list("imply");
      case K::kExists: return fmt::format("(exists {} {})", vars(), text(c.children[0], b));
      case K::kForall: return fmt::format("(forall {} {})", vars(), text(c.children[0], b));
    }
    return "";
  }

  // Evaluates `c` under `b` in the current state. When false and `why` is given, explains.
  bool holds(const pddl::Condition& c, const Binding& b, std::string* why) const {
    using K = pddl::Condition::Kind;
    switch (c.kind) {
      case K::kAtom: {
        auto args = groundArgs(c.atom.arguments, b);
        bool t = state_.count(key(c.atom.predicate, args)) > 0;
        if (!t && why) *why = atomText(c.atom.predicate, args) + " is false";
        return t;
      }
      case K::kEquals: {
        auto args = groundArgs(c.atom.arguments, b);
        bool t = args.size() == 2 && args[0] == args[1];
        if (!t && why) *why = fmt::format("{} and {} are different objects", args[0], args[1]);
        return t;
      }
      case K::kNot: {
        bool t = !holds(c.children[0], b, nullptr);
        if (!t && why) *why = text(c.children[0], b) + " is true but must be false";
        return t;
      }
      case K::kAnd:
        for (const auto& ch : c.children)
          if (!holds(ch, b, why)) return false;
        return true;
      case K::kOr:
        for (const auto& ch : c.children)
          if (holds(ch, b, nullptr)) return true;
        if (why) *why = "none of the alternatives of " + text(c, b) + " holds";
        return false;
      case K::kImply: {
        if (!holds(c.children[0], b, nullptr)) return true;
        std::string inner;
        bool t = holds(c.children[1], b, &inner);
        if (!t && why) *why = text(c.children[0], b) + " holds but " + inner;
        return t;
      }
      case K::kExists: {
        Binding local = b;
        bool found = false;
        forEachAssignment(c.variables, local, 0, [&](Binding& bb) {
          found = holds(c.children[0], bb, nullptr);
          return !found;
        });
        if (!found && why) *why = "no objects satisfy " + text(c, b);
        return found;
      }
      case K::kForall: {
        Binding local = b;
        bool all = true;
        forEachAssignment(c.variables, local, 0, [&](Binding& bb) {
          std::string inner;
          if (!holds(c.children[0], bb, why ? &inner : nullptr)) {
            all = false;
            if (why) {
              std::string values;
              for (std::size_t i = 0; i < c.variables.size(); ++i)
                values += fmt::format("{}{} = {}", i ? ", " : "", c.variables[i].name,
                                      bb[bb.size() - c.variables.size() + i].second);
              *why = "for " + values + ": " + inner;
            }
            return false;
          }
          return true;
        });
        return all;
      }
    }
    return false;
  }

  // Collects the effects of `e` under `b` (conditions evaluated in the current state).
  bool collect(const pddl::Effect& e, const Binding& b, std::vector<std::string>& adds, std::vector<std::string>& dels,
               double& cost, std::string& why) const {
    using K = pddl::Effect::Kind;
    switch (e.kind) {
      case K::kAnd:
        for (const auto& ch : e.children)
          if (!collect(ch, b, adds, dels, cost, why)) return false;
        return true;
      case K::kAdd: adds.push_back(key(e.atom.predicate, groundArgs(e.atom.arguments, b))); return true;
      case K::kDelete: dels.push_back(key(e.atom.predicate, groundArgs(e.atom.arguments, b))); return true;
      case K::kForall: {
        Binding local = b;
        bool ok = true;
        forEachAssignment(e.variables, local, 0, [&](Binding& bb) {
          ok = collect(e.children[0], bb, adds, dels, cost, why);
          return ok;
        });
        return ok;
      }
      case K::kWhen:
        if (e.condition && !holds(*e.condition, b, nullptr)) return true;
        return collect(e.children[0], b, adds, dels, cost, why);
      case K::kIncrease: {
        if (e.amount.kind == pddl::NumericExpression::Kind::kNumber) {
          cost += e.amount.number;
          return true;
        }
        auto args = groundArgs(e.amount.function.arguments, b);
        auto it = functionValues_.find(key(e.amount.function.predicate, args));
        if (it == functionValues_.end()) {
          why = "the cost " + atomText(e.amount.function.predicate, args) + " has no value in the init";
          return false;
        }
        cost += it->second;
        return true;
      }
    }
    return true;
  }

  bool apply(const PlanStep& step, std::string& why, double& cost) {
    const pddl::ActionDecl* action = domain_.findAction(step.action);
    if (!action) {
      why = "unknown action '" + step.action + "'";
      return false;
    }
    if (step.arguments.size() != action->parameters.size()) {
      why = fmt::format("action '{}' takes {} arguments, the plan gives {}", step.action, action->parameters.size(),
                        step.arguments.size());
      return false;
    }
    Binding b;
    for (std::size_t i = 0; i < step.arguments.size(); ++i) {
      const auto& param = action->parameters[i];
      const auto& arg = step.arguments[i];
      if (!objectTypes_.count(arg)) {
        why = "unknown object '" + arg + "'";
        return false;
      }
      if (!hasType(arg, param.types)) {
        std::string wanted;
        for (std::size_t t = 0; t < param.types.size(); ++t) wanted += (t ? " or " : "") + param.types[t];
        why = fmt::format("argument {} ('{}') is not of type {}", i + 1, arg, wanted);
        return false;
      }
      b.emplace_back(param.name, arg);
    }
    std::string inner;
    if (!holds(action->precondition, b, &inner)) {
      why = "precondition " + inner;
      return false;
    }
    std::vector<std::string> adds, dels;
    if (!collect(action->effect, b, adds, dels, cost, why)) return false;
    for (const auto& d : dels) state_.erase(d);
    for (auto& a : adds) state_.insert(std::move(a));
    return true;
  }

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  std::unordered_map<std::string, std::vector<std::string>> objectTypes_;
  std::vector<std::string> objectOrder_;
  std::unordered_set<std::string> state_;
  std::unordered_map<std::string, double> functionValues_;
};

}  // namespace

std::string ValidationResult::summary(const std::vector<PlanStep>& plan) const {
  if (valid)
    return fmt::format("plan valid: {} steps, cost {} ({})", steps, cost, generalCost ? "general cost" : "unit cost");
  if (goalFailed) return "plan invalid: " + reason;
  std::string stepText;
  if (failedStep >= 1 && failedStep <= static_cast<int>(plan.size())) {
    const PlanStep& s = plan[failedStep - 1];
    stepText = "(" + s.action;
    for (const auto& a : s.arguments) stepText += " " + a;
    stepText += ")";
    if (s.where.line > 0) stepText += fmt::format(" at {}", s.where.str());
  }
  return fmt::format("plan invalid: step {} {}: {}", failedStep, stepText, reason);
}

ValidationResult validatePlan(const pddl::Domain& domain, const pddl::Problem& problem,
                              const std::vector<PlanStep>& plan) {
  return Validator(domain, problem).run(plan);
}

}  // namespace asymov::task
