#include "pddl/parser.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "pddl/lexer.hpp"

namespace asymov::pddl {

namespace {

using Kind = Token::Kind;

// ---------------------------------------------------------------------------------------------
// Small text helpers

bool isLetter(char c) { return c >= 'a' && c <= 'z'; }
bool isNameChar(char c) { return isLetter(c) || (c >= '0' && c <= '9') || c == '-' || c == '_'; }

// A PDDL name: a letter, then letters, digits, '-' and '_' (the text is already lower-case).
bool isValidName(std::string_view s) {
  if (s.empty() || !isLetter(s[0])) return false;
  return std::all_of(s.begin() + 1, s.end(), isNameChar);
}

bool startsLikeNumber(std::string_view s) {
  return !s.empty() && ((s[0] >= '0' && s[0] <= '9') || s[0] == '.' || s[0] == '-');
}

// Token text as it may appear in a message: printable, and cut when very long (garbage input).
std::string quote(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (s.size() > kMax) out += "...";
  return out + "'";
}

bool isVariableText(std::string_view s) { return !s.empty() && s[0] == '?'; }
bool isKeywordText(std::string_view s) { return !s.empty() && s[0] == ':'; }

// "'x'" for one type, "(either a b)" for several, "'object'" for none.
std::string describeTypes(const std::vector<std::string>& types) {
  if (types.empty()) return "'object'";
  if (types.size() == 1) return "'" + types[0] + "'";
  std::string out = "(either";
  for (const auto& t : types) out += " " + t;
  return out + ")";
}

// Words that the grammar gives a meaning to; a predicate with such a name could not be used.
bool isReservedWord(std::string_view s) {
  static const std::unordered_set<std::string_view> kReserved = {
      "and",    "or",         "not",      "imply",    "exists", "forall",   "when",
      "either", "preference", "increase", "decrease", "assign", "scale-up", "scale-down"};
  return kReserved.count(s) > 0;
}

// Requirements we support, and what each one implies.
const std::vector<std::string>& impliedRequirements(std::string_view r) {
  static const std::vector<std::string> kNone;
  static const std::vector<std::string> kAdl = {"strips",
                                                "typing",
                                                "negative-preconditions",
                                                "disjunctive-preconditions",
                                                "equality",
                                                "quantified-preconditions",
                                                "existential-preconditions",
                                                "universal-preconditions",
                                                "conditional-effects"};
  static const std::vector<std::string> kQuantified = {"existential-preconditions", "universal-preconditions"};
  if (r == "adl") return kAdl;
  if (r == "quantified-preconditions") return kQuantified;
  return kNone;
}

bool isSupportedRequirement(std::string_view r) {
  static const std::unordered_set<std::string_view> kSupported = {"strips",
                                                                  "typing",
                                                                  "negative-preconditions",
                                                                  "disjunctive-preconditions",
                                                                  "equality",
                                                                  "existential-preconditions",
                                                                  "universal-preconditions",
                                                                  "quantified-preconditions",
                                                                  "conditional-effects",
                                                                  "adl",
                                                                  "action-costs"};
  return kSupported.count(r) > 0;
}

bool isKnownUnsupportedRequirement(std::string_view r) {
  static const std::unordered_set<std::string_view> kUnsupported = {"durative-actions",
                                                                    "duration-inequalities",
                                                                    "continuous-effects",
                                                                    "fluents",
                                                                    "numeric-fluents",
                                                                    "object-fluents",
                                                                    "derived-predicates",
                                                                    "preferences",
                                                                    "constraints",
                                                                    "timed-initial-literals",
                                                                    "time",
                                                                    "domain-axioms",
                                                                    "expression-evaluation",
                                                                    "safety-constraints",
                                                                    "open-world",
                                                                    "true-negation",
                                                                    "ucpop",
                                                                    "non-deterministic",
                                                                    "probabilistic-effects",
                                                                    "rewards",
                                                                    "multi-agent",
                                                                    "factored-privacy",
                                                                    "unfactored-privacy"};
  return kUnsupported.count(r) > 0;
}

std::vector<std::string> completeRequirements(std::vector<std::string> declared) {
  if (declared.empty()) declared.push_back("strips");
  std::vector<std::string> out;
  auto add = [&](const std::string& r) {
    if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
  };
  for (const auto& r : declared) add(r);
  for (const auto& r : declared)
    for (const auto& implied : impliedRequirements(r)) add(implied);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Names known while parsing: types, predicates, functions, constants and objects.

class Symbols {
 public:
  explicit Symbols(const Domain& domain) : domain_(domain) {}

  // Registers everything the domain declares (used when parsing a problem).
  void addDomain() {
    for (std::size_t i = 0; i < domain_.types.size(); ++i) addType(domain_.types[i].name);
    for (const auto& decl : domain_.types)
      for (const auto& p : decl.parents) addType(p);
    for (std::size_t i = 0; i < domain_.predicates.size(); ++i) predicates_.emplace(domain_.predicates[i].name, i);
    for (std::size_t i = 0; i < domain_.functions.size(); ++i) functions_.emplace(domain_.functions[i].name, i);
    for (const auto& c : domain_.constants) objects_.emplace(c.name, c.types);
  }

  void addType(const std::string& name) {
    if (name != "object") types_.insert(name);
  }
  bool isType(const std::string& name) const { return name == "object" || types_.count(name); }

  void addPredicate(const std::string& name, std::size_t index) { predicates_.emplace(name, index); }
  const PredicateDecl* predicate(const std::string& name) const {
    auto it = predicates_.find(name);
    return it == predicates_.end() ? nullptr : &domain_.predicates[it->second];
  }

  void addFunction(const std::string& name, std::size_t index) { functions_.emplace(name, index); }
  const FunctionDecl* function(const std::string& name) const {
    auto it = functions_.find(name);
    return it == functions_.end() ? nullptr : &domain_.functions[it->second];
  }

  // Returns false when the name is already taken.
  bool addObject(const std::string& name, const std::vector<std::string>& types) {
    return objects_.emplace(name, types).second;
  }
  const std::vector<std::string>* objectTypes(const std::string& name) const {
    auto it = objects_.find(name);
    return it == objects_.end() ? nullptr : &it->second;
  }

  // True when `type` is `ancestor` or descends from it; "object" is everybody's ancestor.
  bool isSubtype(const std::string& type, const std::string& ancestor) const {
    if (type == ancestor || ancestor == "object") return true;
    std::string key = type;
    key += '\n';
    key += ancestor;
    auto it = subtypeCache_.find(key);
    if (it != subtypeCache_.end()) return it->second;
    const bool result = domain_.isSubtype(type, ancestor);
    subtypeCache_.emplace(std::move(key), result);
    return result;
  }

  // An object of `objectTypes` can stand for a parameter of `parameterTypes` (lists are
  // "either" lists, empty meaning object).
  bool fits(const std::vector<std::string>& objectTypes, const std::vector<std::string>& parameterTypes) const {
    if (parameterTypes.empty()) return true;
    static const std::vector<std::string> kObject = {"object"};
    const auto& mine = objectTypes.empty() ? kObject : objectTypes;
    for (const auto& t : mine)
      for (const auto& p : parameterTypes)
        if (isSubtype(t, p)) return true;
    return false;
  }

 private:
  const Domain& domain_;
  std::unordered_set<std::string> types_;
  std::unordered_map<std::string, std::size_t> predicates_;
  std::unordered_map<std::string, std::size_t> functions_;
  std::unordered_map<std::string, std::vector<std::string>> objects_;
  mutable std::unordered_map<std::string, bool> subtypeCache_;
};

// ---------------------------------------------------------------------------------------------
// The parts shared by domain and problem: token handling, typed lists, terms, atoms and
// conditions.

class ParserBase {
 protected:
  ParserBase(const TokenList& tokens, const Domain& domain, const char* objectWord)
      : tokens_(tokens), domain_(domain), symbols_(domain), objectWord_(objectWord) {}

  // --- tokens

  const Token& peek(std::size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  const Token& next() {
    const Token& t = tokens_[pos_];
    if (t.kind != Kind::kEnd) ++pos_;
    return t;
  }
  bool atClose() const { return peek().kind == Kind::kClose; }
  bool peekWord(std::string_view w, std::size_t ahead = 0) const {
    return peek(ahead).kind == Kind::kWord && peek(ahead).text == w;
  }
  // From a '(' to the token after its ')'.
  void skipGroup() {
    const Token& t = peek();
    if (t.kind == Kind::kOpen)
      pos_ = t.match + 1;
    else
      next();
  }

  SourceLocation where(const Token& t) const { return tokens_.where(t); }

  [[noreturn]] void fail(const Token& t, const std::string& message) const { throw InputError(where(t), message); }
  [[noreturn]] void unsupported(const Token& t, const std::string& what) const {
    throw InputError(where(t), what, /*unsupported=*/true);
  }

  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Kind::kOpen: return "'('";
      case Kind::kClose: return "')'";
      case Kind::kEnd: return "the end of the file";
      case Kind::kWord: break;
    }
    return quote(t.text);
  }

  // "(define (<kind> <name>)" at the start of a file, where `other` is the other kind of file
  // (domain/problem). Returns the name; `location` gets the place of the define.
  std::string parseDefineHeader(const std::string& kind, const std::string& other, SourceLocation& location) {
    if (peek().kind == Kind::kEnd) fail(peek(), "unexpected end of file: expected '(define (" + kind + " ...) ...)'");
    const Token& define = expectOpen("to start '(define (" + kind + " ...) ...)'");
    location = where(define);
    expectWord("define", "after '('");
    expectOpen("to start '(" + kind + " <name>)' after 'define'");
    if (peekWord(other))
      fail(peek(), "expected '" + kind + "' after '(define (', found '" + other + "': this is a " + other +
                       " file, not a " + kind);
    expectWord(kind, "after '(define ('");
    std::string name(expectName(kind + " name").text);
    expectClose("after the " + kind + " name");
    return name;
  }

  const Token& expectOpen(const std::string& what) {
    const Token& t = next();
    if (t.kind != Kind::kOpen) fail(t, "expected '(' " + what + ", found " + describe(t));
    return t;
  }
  const Token& expectClose(const std::string& what) {
    const Token& t = next();
    if (t.kind != Kind::kClose) fail(t, "expected ')' " + what + ", found " + describe(t));
    return t;
  }
  // A word equal to `w`.
  const Token& expectWord(std::string_view w, const std::string& what) {
    const Token& t = next();
    if (t.kind != Kind::kWord || t.text != w)
      fail(t, "expected '" + std::string(w) + "' " + what + ", found " + describe(t));
    return t;
  }
  // A valid name; `what` says which ("domain name", "action name", ...).
  const Token& expectName(const std::string& what) {
    const Token& t = next();
    if (t.kind != Kind::kWord)
      fail(t, std::string("expected ") + (what[0] == 'a' ? "an " : "a ") + what + ", found " + describe(t));
    checkName(t, what);
    return t;
  }
  void checkName(const Token& t, const std::string& what) const {
    // `what` may come with an article ("an object name"), as in "expected an object name".
    std::string_view noun = what;
    for (std::string_view article : {"a ", "an "})
      if (noun.substr(0, article.size()) == article) noun.remove_prefix(article.size());
    if (!isValidName(t.text))
      fail(t, quote(t.text) + " is not a valid " + std::string(noun) +
                  " (a name starts with a letter and has only letters, digits, '-' and '_')");
  }
  void checkVariable(const Token& t) const {
    if (!isVariableText(t.text)) fail(t, "expected a variable such as '?x', found " + describe(t));
    if (!isValidName(t.text.substr(1))) fail(t, quote(t.text) + " is not a valid variable name");
  }

  double parseNumber(const Token& t) const {
    if (t.kind != Kind::kWord) fail(t, "expected a number, found " + describe(t));
    const std::string_view s = t.text;
    const char first = s[0];
    const bool plausible = (first >= '0' && first <= '9') || first == '-' || first == '.';
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (!plausible || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value))
      fail(t, "expected a number, found " + describe(t));
    return value;
  }

  // --- types and typed lists

  // After '-': a type name or (either t1 t2 ...). Returns the raw names with their tokens.
  std::vector<std::pair<std::string, const Token*>> parseTypeSpec() {
    std::vector<std::pair<std::string, const Token*>> out;
    const Token& t = next();
    if (t.kind == Kind::kWord) {
      checkName(t, "type name");
      out.emplace_back(std::string(t.text), &t);
      return out;
    }
    if (t.kind != Kind::kOpen) fail(t, "expected a type after '-', found " + describe(t));
    expectWord("either", "in a type after '-' (only (either ...) may appear here)");
    while (!atClose()) {
      const Token& name = next();
      if (name.kind != Kind::kWord) fail(name, "expected a type name inside (either ...), found " + describe(name));
      checkName(name, "type name");
      out.emplace_back(std::string(name.text), &name);
    }
    if (out.empty()) fail(peek(), "(either) needs at least one type");
    next();
    return out;
  }

  void checkTypeDeclared(const std::string& name, const Token& t) const {
    if (!symbols_.isType(name)) fail(t, "unknown type '" + name + "'");
  }

  // A checked type list for a TypedName: "object" (alone or inside "either") means no
  // restriction and gives the empty list.
  std::vector<std::string> parseCheckedType() {
    std::vector<std::string> types;
    bool anything = false;
    for (const auto& [name, tok] : parseTypeSpec()) {
      checkTypeDeclared(name, *tok);
      if (name == "object") anything = true;
      if (std::find(types.begin(), types.end(), name) == types.end()) types.push_back(name);
    }
    if (anything) types.clear();
    return types;
  }

  // "a b - t c - (either u v) d" up to the closing ')', which is not consumed. Items are
  // ?variables when `variables`, names otherwise; each must be new within the list unless
  // `allowRepeats` (predicate declarations such as logistics' "(in ?obj ?obj)" repeat names).
  std::vector<TypedName> parseTypedList(bool variables, const std::string& itemWhat, bool allowRepeats = false) {
    std::vector<TypedName> out;
    std::unordered_map<std::string_view, int> firstLine;
    std::size_t groupStart = 0;
    while (!atClose()) {
      const Token& t = next();
      if (t.kind == Kind::kWord && t.text == "-") {
        if (groupStart == out.size()) fail(t, "expected " + itemWhat + " before '-'");
        std::vector<std::string> types = parseCheckedType();
        for (std::size_t i = groupStart; i < out.size(); ++i) out[i].types = types;
        groupStart = out.size();
        continue;
      }
      if (t.kind != Kind::kWord) fail(t, "expected " + itemWhat + " or ')', found " + describe(t));
      if (variables)
        checkVariable(t);
      else
        checkName(t, itemWhat);
      auto [it, fresh] = firstLine.emplace(t.text, t.line);
      if (!fresh && !allowRepeats)
        fail(t, "'" + std::string(t.text) + "' is declared twice in the same list (first at line " +
                    std::to_string(it->second) + ")");
      out.push_back({std::string(t.text), {}, where(t)});
    }
    return out;
  }

  std::vector<TypedName> parseVariableList(const std::string& context) {
    expectOpen("to start the variable list " + context);
    std::vector<TypedName> vars = parseTypedList(true, "a variable such as '?x'");
    next();  // ')'
    return vars;
  }

  // --- terms and atoms

  bool isBound(std::string_view variable) const {
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
      if (*it == variable) return true;
    return false;
  }
  void pushScope(const std::vector<TypedName>& vars) {
    for (const auto& v : vars) scope_.push_back(v.name);
  }
  void popScope(std::size_t count) { scope_.resize(scope_.size() - count); }

  Term parseTerm(const std::string& context) {
    const Token& t = next();
    if (t.kind == Kind::kOpen) unsupported(t, "function terms as arguments (object fluents) in " + context);
    if (t.kind != Kind::kWord) fail(t, "expected an argument of " + context + ", found " + describe(t));
    Term term;
    term.where = where(t);
    term.name = std::string(t.text);
    if (isVariableText(t.text)) {
      checkVariable(t);
      if (!isBound(t.text)) fail(t, "unbound variable '" + term.name + "'");
      term.isVariable = true;
      return term;
    }
    if (!isValidName(t.text))
      fail(t, "expected a ?variable or " + std::string(objectWord_) + " name as argument of " + context + ", found " +
                  describe(t));
    if (!symbols_.objectTypes(term.name)) fail(t, "unknown " + std::string(objectWord_) + " '" + term.name + "'");
    return term;
  }

  // Arguments up to and including the closing ')', checked against `parameters`.
  // `head` is the name token, `kindWord` "predicate" or "function".
  void parseArguments(const Token& head, const std::string& kindWord, const std::vector<TypedName>& parameters,
                      std::vector<Term>& arguments) {
    const std::string context = kindWord + " '" + std::string(head.text) + "'";
    std::vector<const Token*> argTokens;
    while (!atClose()) {
      argTokens.push_back(&peek());
      arguments.push_back(parseTerm(context));
    }
    next();
    if (arguments.size() != parameters.size())
      fail(head, context + " expects " + std::to_string(parameters.size()) + " argument" +
                     (parameters.size() == 1 ? "" : "s") + ", got " + std::to_string(arguments.size()));
    for (std::size_t i = 0; i < arguments.size(); ++i) {
      if (arguments[i].isVariable) continue;
      const std::vector<std::string>* types = symbols_.objectTypes(arguments[i].name);
      if (types && !symbols_.fits(*types, parameters[i].types))
        fail(*argTokens[i], "argument " + std::to_string(i + 1) + " of " + context + " must be of type " +
                                describeTypes(parameters[i].types) + ", but '" + arguments[i].name + "' is of type " +
                                describeTypes(*types));
    }
  }

  // After the '(' : predicate name, arguments, ')'.
  Atom parseAtomBody() {
    const Token& head = next();
    if (head.kind != Kind::kWord) fail(head, "expected a predicate name after '(', found " + describe(head));
    const std::string name(head.text);
    if (name == "=" || isReservedWord(name))
      fail(head, "expected an atom such as (p ?x) here, found '(" + name + " ...)'");
    const PredicateDecl* decl = symbols_.predicate(name);
    if (!decl) fail(head, "unknown predicate " + quote(name));
    Atom atom;
    atom.predicate = name;
    atom.where = where(head);
    parseArguments(head, "predicate", decl->parameters, atom.arguments);
    return atom;
  }

  // After the '(' : function name, arguments, ')'.
  Atom parseFunctionTermBody(const std::string& context) {
    const Token& head = next();
    if (head.kind != Kind::kWord)
      fail(head, "expected a function name after '(' in " + context + ", found " + describe(head));
    const std::string name(head.text);
    if (name == "+" || name == "-" || name == "*" || name == "/")
      unsupported(head, "arithmetic expressions ('" + name + "') in " + context);
    const FunctionDecl* decl = symbols_.function(name);
    if (!decl) fail(head, "unknown function " + quote(name));
    Atom f;
    f.predicate = name;
    f.where = where(head);
    parseArguments(head, "function", decl->parameters, f.arguments);
    return f;
  }

  // --- conditions

  // A condition at the top of a precondition or goal: also accepts "()" for "nothing".
  Condition parseTopCondition() {
    if (peek().kind == Kind::kOpen && peek(1).kind == Kind::kClose) {
      Condition c;
      c.kind = Condition::Kind::kAnd;
      c.where = where(next());
      next();
      return c;
    }
    return parseCondition();
  }

  Condition parseCondition() {
    const Token& open = expectOpen("to start a condition");
    Condition c;
    c.where = where(open);
    const Token& head = peek();
    if (head.kind != Kind::kWord)
      fail(head, "expected a predicate name or a connective after '(', found " + describe(head));
    const std::string_view h = head.text;

    if (h == "and" || h == "or") {
      next();
      c.kind = h == "and" ? Condition::Kind::kAnd : Condition::Kind::kOr;
      while (!atClose()) c.children.push_back(parseCondition());
      next();
    } else if (h == "not") {
      next();
      c.kind = Condition::Kind::kNot;
      c.children.push_back(parseCondition());
      expectClose("after the condition of 'not' (it takes exactly one)");
    } else if (h == "imply") {
      next();
      c.kind = Condition::Kind::kImply;
      c.children.push_back(parseCondition());
      c.children.push_back(parseCondition());
      expectClose("after the two conditions of 'imply'");
    } else if (h == "exists" || h == "forall") {
      next();
      c.kind = h == "exists" ? Condition::Kind::kExists : Condition::Kind::kForall;
      c.variables = parseVariableList("of '" + std::string(h) + "'");
      pushScope(c.variables);
      c.children.push_back(parseCondition());
      popScope(c.variables.size());
      expectClose("after the condition of '" + std::string(h) + "' (it takes exactly one)");
    } else if (h == "=") {
      next();
      c.kind = Condition::Kind::kEquals;
      c.atom.predicate = "=";
      c.atom.where = where(head);
      while (!atClose()) {
        if (peek().kind == Kind::kOpen) unsupported(peek(), "numeric conditions ('=' on function terms)");
        c.atom.arguments.push_back(parseTerm("'='"));
      }
      next();
      if (c.atom.arguments.size() != 2)
        fail(head, "'=' expects 2 arguments, got " + std::to_string(c.atom.arguments.size()));
    } else if (h == "<" || h == ">" || h == "<=" || h == ">=") {
      unsupported(head, "numeric conditions ('" + std::string(h) + "')");
    } else if (h == "preference") {
      unsupported(head, "preferences ('preference')");
    } else if ((h == "at" || h == "over") && !symbols_.predicate(std::string(h)) &&
               (peekWord("start", 1) || peekWord("end", 1) || peekWord("all", 1))) {
      unsupported(
          head, "temporal conditions ('" + std::string(h) + " " + std::string(peek(1).text) + "') of durative actions");
    } else if (h == "when" || h == "increase" || h == "decrease" || h == "assign") {
      fail(head, "'" + std::string(h) + "' is an effect and cannot appear in a condition");
    } else {
      c.kind = Condition::Kind::kAtom;
      c.atom = parseAtomBody();
    }
    return c;
  }

  const TokenList& tokens_;
  std::size_t pos_ = 0;
  const Domain& domain_;
  Symbols symbols_;
  const char* objectWord_;  // "constant" in a domain, "object" in a problem
  std::vector<std::string> scope_;
};

// Top-level sections of a define: the keyword token index of each, in file order.
struct Section {
  std::string keyword;
  std::size_t open;  // index of its '('
};

// ---------------------------------------------------------------------------------------------

class DomainParser : public ParserBase {
 public:
  DomainParser(const TokenList& tokens, Domain& out) : ParserBase(tokens, out, "constant"), out_(out) {}

  void run() {
    out_.file = tokens_.file();
    out_.name = parseDefineHeader("domain", "problem", out_.where);

    std::vector<Section> sections = collectSections();
    next();  // the define's ')'
    if (peek().kind != Kind::kEnd)
      fail(peek(), "unexpected " + describe(peek()) + " after the end of the domain definition");

    auto each = [&](const char* keyword, auto&& parse) {
      for (const auto& s : sections)
        if (s.keyword == keyword) {
          pos_ = s.open + 2;
          parse(s);
        }
    };
    bool sawRequirements = false;
    each(":requirements", [&](const Section&) {
      sawRequirements = true;
      out_.requirements = parseRequirements();
    });
    if (!sawRequirements) out_.requirements = completeRequirements({});
    each(":types", [&](const Section&) { parseTypes(); });
    each(":constants", [&](const Section&) { parseConstants(); });
    each(":predicates", [&](const Section&) { parsePredicates(); });
    each(":functions", [&](const Section&) { parseFunctions(); });
    each(":action", [&](const Section&) { parseAction(); });
  }

 private:
  // Checks each top-level "(:keyword ...)" and returns them; stops at the define's ')'.
  std::vector<Section> collectSections() {
    static const std::unordered_set<std::string_view> kOnce = {":requirements", ":types", ":constants", ":predicates",
                                                               ":functions"};
    std::vector<Section> sections;
    while (!atClose()) {
      const Token& open = peek();
      if (open.kind != Kind::kOpen)
        fail(open, "expected '(' to start a domain section such as (:predicates ...), found " + describe(open));
      const Token& key = peek(1);
      const std::string k(key.text);
      if (key.kind != Kind::kWord || !isKeywordText(key.text))
        fail(key, "expected a domain section keyword such as ':predicates' or ':action', found " + describe(key));
      if (k == ":durative-action") unsupported(key, "durative actions (':durative-action')");
      if (k == ":derived") unsupported(key, "derived predicates (':derived')");
      if (k == ":constraints") unsupported(key, "constraints (':constraints')");
      if (k == ":process" || k == ":event") unsupported(key, "processes and events ('" + k + "')");
      if (!kOnce.count(k) && k != ":action") fail(key, "unknown domain section " + quote(k));
      if (kOnce.count(k))
        for (const auto& s : sections)
          if (s.keyword == k)
            fail(key, "the domain has a second '" + k + "' section (the first is at line " +
                          std::to_string(tokens_[s.open].line) + ")");
      sections.push_back({k, pos_});
      skipGroup();
    }
    return sections;
  }

  std::vector<std::string> parseRequirements() {
    std::vector<std::string> declared;
    while (!atClose()) {
      const Token& t = next();
      if (t.kind != Kind::kWord || !isKeywordText(t.text))
        fail(t, "expected a requirement such as ':strips', found " + describe(t));
      const std::string r(t.text.substr(1));
      if (isKnownUnsupportedRequirement(r)) unsupported(t, "requirement " + quote(t.text));
      if (!isSupportedRequirement(r)) fail(t, "unknown requirement " + quote(t.text));
      declared.push_back(r);
    }
    return completeRequirements(std::move(declared));
  }

  // Types may be declared more than once (IPC files do it) and a parent need not be declared
  // on its own; both just add to the hierarchy.
  void parseTypes() {
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < out_.types.size(); ++i) index.emplace(out_.types[i].name, i);
    auto declare = [&](const std::string& name, const Token& t) -> TypeDecl& {
      auto it = index.find(name);
      if (it != index.end()) return out_.types[it->second];
      index.emplace(name, out_.types.size());
      out_.types.push_back({name, {"object"}, where(t)});
      symbols_.addType(name);
      return out_.types.back();
    };
    auto addParents = [&](TypeDecl& decl, const std::vector<std::string>& parents) {
      for (const auto& p : parents)
        if (p != "object" && std::find(decl.parents.begin(), decl.parents.end(), p) == decl.parents.end())
          decl.parents.push_back(p);
      if (decl.parents.size() > 1)
        decl.parents.erase(std::remove(decl.parents.begin(), decl.parents.end(), "object"), decl.parents.end());
    };

    std::vector<const Token*> group;
    auto flush = [&](const std::vector<std::pair<std::string, const Token*>>& spec) {
      std::vector<std::string> parents;
      for (const auto& entry : spec) parents.push_back(entry.first);
      const bool hasParent =
          std::any_of(parents.begin(), parents.end(), [](const std::string& p) { return p != "object"; });
      for (const Token* t : group) {
        const std::string name(t->text);
        if (name == "object") {
          if (hasParent) fail(*t, "the root type 'object' cannot have a parent type");
          continue;
        }
        declare(name, *t);
      }
      for (const auto& [name, tok] : spec)
        if (name != "object") declare(name, *tok);
      for (const Token* t : group)
        if (t->text != "object") addParents(declare(std::string(t->text), *t), parents);
      group.clear();
    };
    while (!atClose()) {
      const Token& t = next();
      if (t.kind == Kind::kWord && t.text == "-") {
        if (group.empty()) fail(t, "expected a type name before '-'");
        flush(parseTypeSpec());
        continue;
      }
      if (t.kind != Kind::kWord) fail(t, "expected a type name or ')', found " + describe(t));
      checkName(t, "type name");
      group.push_back(&t);
    }
    flush({});
    checkTypeCycles();
  }

  void checkTypeCycles() const {
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < out_.types.size(); ++i) index.emplace(out_.types[i].name, i);
    // Iterative depth-first search with colours: 0 new, 1 on the stack, 2 done.
    std::vector<int> colour(out_.types.size(), 0);
    for (std::size_t root = 0; root < out_.types.size(); ++root) {
      if (colour[root]) continue;
      std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
      colour[root] = 1;
      while (!stack.empty()) {
        auto& [node, nextParent] = stack.back();
        const auto& parents = out_.types[node].parents;
        if (nextParent == parents.size()) {
          colour[node] = 2;
          stack.pop_back();
          continue;
        }
        auto it = index.find(parents[nextParent++]);
        if (it == index.end()) continue;  // "object"
        if (colour[it->second] == 1) {
          const TypeDecl& t = out_.types[it->second];
          throw InputError(t.where, "type '" + t.name + "' is its own ancestor (the type hierarchy has a cycle)");
        }
        if (colour[it->second] == 0) {
          colour[it->second] = 1;
          stack.push_back({it->second, 0});
        }
      }
    }
  }

  void parseConstants() {
    std::vector<TypedName> constants = parseTypedList(false, "a constant name");
    for (auto& c : constants) {
      if (!symbols_.addObject(c.name, c.types)) {
        SourceLocation first;
        for (const auto& other : out_.constants)
          if (other.name == c.name) first = other.where;
        throw InputError(
            c.where, "constant '" + c.name + "' is declared twice (first at line " + std::to_string(first.line) + ")");
      }
      out_.constants.push_back(std::move(c));
    }
  }

  void parsePredicates() {
    while (!atClose()) {
      expectOpen("to start a predicate declaration such as (at ?x ?y)");
      const Token& name = expectName("predicate name");
      const std::string n(name.text);
      if (isReservedWord(n)) fail(name, "'" + n + "' is a reserved word and cannot name a predicate");
      if (const PredicateDecl* first = symbols_.predicate(n))
        fail(name, "predicate '" + n + "' is declared twice (first at line " + std::to_string(first->where.line) + ")");
      PredicateDecl decl;
      decl.name = n;
      decl.where = where(name);
      decl.parameters = parseTypedList(true, "a variable such as '?x'", /*allowRepeats=*/true);
      next();
      out_.predicates.push_back(std::move(decl));
      symbols_.addPredicate(n, out_.predicates.size() - 1);
    }
  }

  // (:functions (f ?a - t) (g) - number ...); only numeric functions exist for us.
  void parseFunctions() {
    while (!atClose()) {
      const Token& t = peek();
      if (t.kind == Kind::kWord && t.text == "-") {
        next();
        const Token& type = next();
        if (type.kind == Kind::kWord && type.text == "number") continue;
        if (type.kind == Kind::kWord)
          unsupported(type, "object fluents (functions of type '" + std::string(type.text) + "')");
        if (type.kind == Kind::kOpen) unsupported(type, "object fluents (functions of an 'either' type)");
        fail(type, "expected the function type 'number' after '-', found " + describe(type));
      }
      expectOpen("to start a function declaration such as (total-cost)");
      const Token& name = expectName("function name");
      const std::string n(name.text);
      if (const FunctionDecl* first = symbols_.function(n))
        fail(name, "function '" + n + "' is declared twice (first at line " + std::to_string(first->where.line) + ")");
      FunctionDecl decl;
      decl.name = n;
      decl.where = where(name);
      decl.parameters = parseTypedList(true, "a variable such as '?x'", /*allowRepeats=*/true);
      if (n == "total-cost" && !decl.parameters.empty())
        throw InputError(decl.parameters[0].where, "function 'total-cost' cannot have parameters");
      next();
      out_.functions.push_back(std::move(decl));
      symbols_.addFunction(n, out_.functions.size() - 1);
    }
  }

  void parseAction() {
    const Token& name = expectName("action name");
    const std::string n(name.text);
    for (const auto& a : out_.actions)
      if (a.name == n)
        fail(name, "action '" + n + "' is declared twice (first at line " + std::to_string(a.where.line) + ")");
    ActionDecl action;
    action.name = n;
    action.where = where(name);
    action.precondition.where = action.where;
    action.effect.where = action.where;

    // Gather the parts first, so that their order does not matter.
    std::size_t parameters = 0, precondition = 0, effect = 0;  // token index of the value
    while (!atClose()) {
      const Token& key = next();
      if (key.kind != Kind::kWord || !isKeywordText(key.text))
        fail(key, "expected ':parameters', ':precondition' or ':effect' in action '" + n + "', found " + describe(key));
      std::size_t* slot = nullptr;
      if (key.text == ":parameters")
        slot = &parameters;
      else if (key.text == ":precondition")
        slot = &precondition;
      else if (key.text == ":effect")
        slot = &effect;
      else if (key.text == ":duration")
        unsupported(key, "durative actions (':duration')");
      else
        fail(key, "unexpected " + quote(key.text) + " in action '" + n +
                      "' (expected ':parameters', ':precondition' or ':effect')");
      if (*slot) fail(key, "action '" + n + "' has a second '" + std::string(key.text) + "'");
      if (peek().kind != Kind::kOpen)
        fail(peek(), "expected '(' after '" + std::string(key.text) + "', found " + describe(peek()));
      *slot = pos_;
      skipGroup();
    }
    const std::size_t end = pos_;

    if (parameters) {
      pos_ = parameters + 1;
      action.parameters = parseTypedList(true, "a variable such as '?x'");
    }
    pushScope(action.parameters);
    if (precondition) {
      pos_ = precondition;
      action.precondition = parseTopCondition();
    }
    if (effect) {
      pos_ = effect;
      action.effect = parseTopEffect();
    }
    popScope(action.parameters.size());
    pos_ = end;
    out_.actions.push_back(std::move(action));
  }

  Effect parseTopEffect() {
    if (peek().kind == Kind::kOpen && peek(1).kind == Kind::kClose) {
      Effect e;
      e.where = where(next());
      next();
      return e;
    }
    return parseEffect();
  }

  Effect parseEffect() {
    const Token& open = expectOpen("to start an effect");
    Effect e;
    e.where = where(open);
    const Token& head = peek();
    if (head.kind != Kind::kWord)
      fail(head, "expected a predicate name or an effect keyword after '(', found " + describe(head));
    const std::string h(head.text);
    if (h == "and") {
      next();
      e.kind = Effect::Kind::kAnd;
      while (!atClose()) e.children.push_back(parseEffect());
      next();
    } else if (h == "not") {
      next();
      e.kind = Effect::Kind::kDelete;
      expectOpen("to start the atom of 'not' in an effect");
      if (peekWord("=")) fail(peek(), "an effect cannot change an equality");
      e.atom = parseAtomBody();
      expectClose("after the atom of 'not' (it takes exactly one)");
    } else if (h == "forall") {
      next();
      e.kind = Effect::Kind::kForall;
      e.variables = parseVariableList("of 'forall'");
      pushScope(e.variables);
      e.children.push_back(parseEffect());
      popScope(e.variables.size());
      expectClose("after the effect of 'forall' (it takes exactly one)");
    } else if (h == "when") {
      next();
      e.kind = Effect::Kind::kWhen;
      e.condition = parseCondition();
      e.children.push_back(parseEffect());
      expectClose("after the condition and effect of 'when'");
    } else if (h == "increase") {
      next();
      e.kind = Effect::Kind::kIncrease;
      parseIncrease(e);
    } else if (h == "decrease" || h == "assign" || h == "scale-up" || h == "scale-down") {
      unsupported(head, "numeric effects ('" + h + "'); only (increase (total-cost) ...) is supported");
    } else if (h == "=") {
      fail(head, "an effect cannot change an equality");
    } else if (h == "or" || h == "exists" || h == "imply") {
      fail(head, "'" + h + "' can appear in conditions only, not in an effect");
    } else {
      e.kind = Effect::Kind::kAdd;
      e.atom = parseAtomBody();
    }
    return e;
  }

  // After "(increase": (total-cost) and an amount, then ')'.
  void parseIncrease(Effect& e) {
    const Token& open = peek();
    if (open.kind != Kind::kOpen) fail(open, "expected '(total-cost)' after 'increase', found " + describe(open));
    const Token& target = peek(1);
    if (target.kind != Kind::kWord || target.text != "total-cost") {
      if (target.kind == Kind::kWord && symbols_.function(std::string(target.text)))
        unsupported(target, "numeric fluents (increase of '" + std::string(target.text) +
                                "'); only (increase (total-cost) ...) is supported");
      fail(target, "expected '(total-cost)' after 'increase', found " + describe(target));
    }
    next();
    e.atom = parseFunctionTermBody("'increase'");

    const Token& amount = peek();
    e.amount.where = where(amount);
    if (amount.kind == Kind::kOpen) {
      next();
      if (peekWord("total-cost")) unsupported(peek(), "(total-cost) as the amount of an increase");
      e.amount.kind = NumericExpression::Kind::kFunction;
      e.amount.function = parseFunctionTermBody("the amount of 'increase'");
    } else if (amount.kind == Kind::kWord) {
      next();
      if (isVariableText(amount.text)) unsupported(amount, "a variable as the amount of 'increase' (numeric fluents)");
      e.amount.kind = NumericExpression::Kind::kNumber;
      e.amount.number = parseNumber(amount);
      if (e.amount.number < 0) fail(amount, "an action cost must not be negative, got " + std::string(amount.text));
    } else {
      fail(amount, "expected the amount of 'increase' (a number or a function term), found " + describe(amount));
    }
    expectClose("after the amount of 'increase'");
  }

  Domain& out_;
};

// ---------------------------------------------------------------------------------------------

class ProblemParser : public ParserBase {
 public:
  ProblemParser(const TokenList& tokens, const Domain& domain, Problem& out)
      : ParserBase(tokens, domain, "object"), out_(out) {
    symbols_.addDomain();
  }

  void run() {
    out_.file = tokens_.file();
    out_.name = parseDefineHeader("problem", "domain", out_.where);

    std::vector<Section> sections = collectSections();
    const Token& close = next();
    if (peek().kind != Kind::kEnd)
      fail(peek(), "unexpected " + describe(peek()) + " after the end of the problem definition");

    auto find = [&](const char* keyword) -> const Section* {
      for (const auto& s : sections)
        if (s.keyword == keyword) return &s;
      return nullptr;
    };
    const Section* domainSection = find(":domain");
    if (!domainSection) fail(close, "the problem has no (:domain <name>) section");
    pos_ = domainSection->open + 2;
    const Token& dname = expectName("domain name");
    out_.domainName = std::string(dname.text);
    expectClose("after the domain name");
    if (out_.domainName != domain_.name)
      fail(dname, "the problem is for domain '" + out_.domainName + "', but the domain is '" + domain_.name + "'");

    if (const Section* s = find(":requirements")) {
      pos_ = s->open + 2;
      parseRequirements();
    }
    if (const Section* s = find(":objects")) {
      pos_ = s->open + 2;
      parseObjects();
    }
    const Section* init = find(":init");
    if (!init) fail(close, "the problem has no (:init ...) section");
    pos_ = init->open + 2;
    parseInit();
    const Section* goal = find(":goal");
    if (!goal) fail(close, "the problem has no (:goal ...) section");
    pos_ = goal->open + 2;
    if (atClose()) fail(peek(), "expected a goal condition after ':goal', found ')'");
    out_.goal = parseTopCondition();
    expectClose("after the goal condition (':goal' takes exactly one)");
    if (const Section* s = find(":metric")) {
      pos_ = s->open + 2;
      parseMetric();
    }
  }

 private:
  std::vector<Section> collectSections() {
    static const std::unordered_set<std::string_view> kKnown = {":domain", ":requirements", ":objects",
                                                                ":init",   ":goal",         ":metric"};
    std::vector<Section> sections;
    while (!atClose()) {
      const Token& open = peek();
      if (open.kind != Kind::kOpen)
        fail(open, "expected '(' to start a problem section such as (:init ...), found " + describe(open));
      const Token& key = peek(1);
      const std::string k(key.text);
      if (key.kind != Kind::kWord || !isKeywordText(key.text))
        fail(key, "expected a problem section keyword such as ':objects' or ':init', found " + describe(key));
      if (k == ":constraints") unsupported(key, "constraints (':constraints')");
      if (k == ":length") unsupported(key, "plan length hints (':length')");
      if (!kKnown.count(k)) fail(key, "unknown problem section " + quote(k));
      for (const auto& s : sections)
        if (s.keyword == k)
          fail(key, "the problem has a second '" + k + "' section (the first is at line " +
                        std::to_string(tokens_[s.open].line) + ")");
      sections.push_back({k, pos_});
      skipGroup();
    }
    return sections;
  }

  // Problems may repeat requirements; they are checked but the domain's are the ones that count.
  void parseRequirements() {
    while (!atClose()) {
      const Token& t = next();
      if (t.kind != Kind::kWord || !isKeywordText(t.text))
        fail(t, "expected a requirement such as ':strips', found " + describe(t));
      const std::string r(t.text.substr(1));
      if (isKnownUnsupportedRequirement(r)) unsupported(t, "requirement " + quote(t.text));
      if (!isSupportedRequirement(r)) fail(t, "unknown requirement " + quote(t.text));
    }
  }

  void parseObjects() {
    std::vector<TypedName> objects = parseTypedList(false, "an object name");
    for (auto& o : objects) {
      if (const std::vector<std::string>* existing = symbols_.objectTypes(o.name)) {
        // Repeating a domain constant with the same type is harmless and common.
        if (*existing == o.types) continue;
        throw InputError(o.where, "object '" + o.name + "' is already a constant of the domain with type " +
                                      describeTypes(*existing));
      }
      symbols_.addObject(o.name, o.types);
      out_.objects.push_back(std::move(o));
    }
  }

  void parseInit() {
    std::unordered_map<std::string, int> valueLines;  // "f a b" -> line of its value
    while (!atClose()) {
      const Token& open = next();
      if (open.kind != Kind::kOpen)
        fail(open, "expected '(' to start a fact of the initial state, found " + describe(open));
      const Token& head = peek();
      if (head.kind != Kind::kWord) fail(head, "expected a predicate name after '(', found " + describe(head));
      if (head.text == "=") {
        next();
        parseFunctionValue(head, valueLines);
      } else if (head.text == "not") {
        // A negative literal only restates the closed-world assumption; it is checked and dropped.
        next();
        expectOpen("to start the atom of 'not'");
        parseGroundAtom();
        expectClose("after the atom of 'not' (it takes exactly one)");
      } else if (head.text == "at" && peek(1).kind == Kind::kWord && startsLikeNumber(peek(1).text)) {
        unsupported(head, "timed initial literals ('(at " + std::string(peek(1).text) + " ...)')");
      } else {
        out_.init.push_back(parseGroundAtom());
      }
    }
  }

  Atom parseGroundAtom() {
    const Token& head = peek();
    if (head.kind == Kind::kWord && isReservedWord(head.text))
      fail(head, "expected a ground atom in the initial state, found '" + std::string(head.text) + "'");
    return parseAtomBody();  // no variable is in scope, so any ?x is reported as unbound
  }

  void parseFunctionValue(const Token& eq, std::unordered_map<std::string, int>& valueLines) {
    const Token& open = peek();
    if (open.kind != Kind::kOpen)
      fail(open, "expected a function term such as (total-cost) after '=', found " + describe(open));
    next();
    FunctionValue v;
    v.where = where(eq);
    v.function = parseFunctionTermBody("the initial state");
    const Token& value = next();
    v.value = parseNumber(value);
    if (v.value < 0) fail(value, "the value of a cost function must not be negative, got " + std::string(value.text));
    expectClose("after the value in (= (" + v.function.predicate + " ...) <number>)");
    std::string key = v.function.predicate;
    for (const auto& a : v.function.arguments) key += " " + a.name;
    auto [it, fresh] = valueLines.emplace(key, eq.line);
    if (!fresh)
      fail(open, "the value of (" + key + ") is given twice (first at line " + std::to_string(it->second) + ")");
    out_.initValues.push_back(std::move(v));
  }

  void parseMetric() {
    const Token& direction = next();
    const Token& open = peek();
    const bool ok = direction.kind == Kind::kWord && direction.text == "minimize" && open.kind == Kind::kOpen &&
                    peekWord("total-cost", 1) && peek(2).kind == Kind::kClose && peek(3).kind == Kind::kClose;
    if (!ok) unsupported(direction, "metric other than 'minimize (total-cost)'");
    if (!symbols_.function("total-cost"))
      fail(peek(1), "unknown function 'total-cost' (the domain does not declare it)");
    pos_ += 3;
    out_.minimizeTotalCost = true;
  }

  Problem& out_;
};

std::string readFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError({path, 0, 0}, "cannot open file: no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError({path, 0, 0}, "cannot open file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read file");
  return buffer.str();
}

}  // namespace

Domain parseDomain(std::string_view text, const std::string& file) {
  TokenList tokens(text, file);
  Domain domain;
  DomainParser(tokens, domain).run();
  return domain;
}

Problem parseProblem(std::string_view text, const std::string& file, const Domain& domain) {
  TokenList tokens(text, file);
  Problem problem;
  ProblemParser(tokens, domain, problem).run();
  return problem;
}

Domain parseDomainFile(const std::string& path) { return parseDomain(readFile(path), path); }

Problem parseProblemFile(const std::string& path, const Domain& domain) {
  return parseProblem(readFile(path), path, domain);
}

}  // namespace asymov::pddl
