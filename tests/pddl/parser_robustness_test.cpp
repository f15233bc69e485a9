// Hostile input: truncated and corrupted real files, random bytes, random token soup, deep
// nesting. Every case must either parse or throw InputError; anything else (another exception,
// a crash, a sanitizer report in the sanitizer build) fails.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "pddl/lexer.hpp"
#include "pddl/parser.hpp"

namespace asymov::pddl {
namespace {

const std::string kDir = std::string(ASYMOV_SOURCE_DIR) + "/benchmarks/pddl/";

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

enum class Outcome { kParsed, kInputError, kOther };

Outcome tryDomain(const std::string& text) {
  try {
    parseDomain(text, "fuzz.pddl");
    return Outcome::kParsed;
  } catch (const InputError& e) {
    // The message always names the place.
    if (std::string(e.what()).rfind("fuzz.pddl:", 0) != 0) return Outcome::kOther;
    return Outcome::kInputError;
  } catch (...) {
    return Outcome::kOther;
  }
}

Outcome tryProblem(const std::string& text, const Domain& domain) {
  try {
    parseProblem(text, "fuzz.pddl", domain);
    return Outcome::kParsed;
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind("fuzz.pddl:", 0) != 0) return Outcome::kOther;
    return Outcome::kInputError;
  } catch (...) {
    return Outcome::kOther;
  }
}

// Domains with the most varied syntax: ADL, action costs, types and constants.
const std::vector<std::string> kDomains = {"miconic-fulladl", "woodworking-opt08-strips", "schedule", "storage",
                                           "citycar-opt14-adl"};

TEST(PddlParserRobustness, TruncatedDomainsNeverCrash) {
  for (const auto& name : kDomains) {
    SCOPED_TRACE(name);
    const std::string text = readText(kDir + name + "/domain.pddl");
    ASSERT_FALSE(text.empty());
    ASSERT_EQ(tryDomain(text), Outcome::kParsed);
    int errors = 0;
    for (std::size_t cut = 0; cut < text.size(); cut += 13) {
      const Outcome o = tryDomain(text.substr(0, cut));
      ASSERT_NE(o, Outcome::kOther) << "cut at " << cut;
      errors += o == Outcome::kInputError;
    }
    EXPECT_GT(errors, 0);
  }
}

// Cut, then close every '(' still open: the text balances, so the parser proper (not only the
// parenthesis check) sees every kind of half-written section, action and condition.
std::string truncateAndClose(const std::string& text, std::size_t cut) {
  std::string out = text.substr(0, cut);
  int depth = 0;
  bool comment = false;
  for (char c : out) {
    if (c == '\n')
      comment = false;
    else if (c == ';')
      comment = true;
    else if (!comment && c == '(')
      ++depth;
    else if (!comment && c == ')')
      --depth;
  }
  out += "\n";
  for (int i = 0; i < depth; ++i) out += ')';
  return out;
}

TEST(PddlParserRobustness, TruncatedAndClosedDomainsNeverCrash) {
  for (const auto& name : kDomains) {
    SCOPED_TRACE(name);
    const std::string text = readText(kDir + name + "/domain.pddl");
    int parsed = 0, errors = 0;
    constexpr std::size_t kCuts = 600;  // spread over the file; keeps the sanitizer run short
    for (std::size_t i = 0; i < kCuts; ++i) {
      const std::size_t cut = i * text.size() / kCuts;
      const Outcome o = tryDomain(truncateAndClose(text, cut));
      ASSERT_NE(o, Outcome::kOther) << "cut at " << cut;
      parsed += o == Outcome::kParsed;
      errors += o == Outcome::kInputError;
    }
    // Cutting between two actions leaves a valid smaller domain; cutting inside one does not.
    EXPECT_GT(parsed, 0);
    EXPECT_GT(errors, 0);
  }
}

TEST(PddlParserRobustness, TruncatedProblemsNeverCrash) {
  const std::string name = "elevators-opt08-strips";
  Domain d = parseDomainFile(kDir + name + "/domain.pddl");
  const std::string text = readText(kDir + name + "/p01.pddl");
  for (std::size_t cut = 0; cut < text.size(); cut += 5) {
    ASSERT_NE(tryProblem(text.substr(0, cut), d), Outcome::kOther) << "cut at " << cut;
    ASSERT_NE(tryProblem(truncateAndClose(text, cut), d), Outcome::kOther) << "cut at " << cut;
  }
}

TEST(PddlParserRobustness, CorruptedFilesNeverCrash) {
  std::mt19937 rng(12345);
  const std::string alphabet = "()();?:-= \n\tab0x";
  for (const auto& name : kDomains) {
    SCOPED_TRACE(name);
    const std::string text = readText(kDir + name + "/domain.pddl");
    for (int round = 0; round < 400; ++round) {
      std::string mutated = text;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % mutated.size();
        switch (rng() % 4) {
          case 0: mutated[at] = alphabet[rng() % alphabet.size()]; break;
          case 1: mutated.erase(at, 1 + rng() % 8); break;
          case 2: mutated.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
          default: mutated[at] = static_cast<char>(rng() % 256); break;
        }
        if (mutated.empty()) mutated.push_back('(');
      }
      ASSERT_NE(tryDomain(mutated), Outcome::kOther) << "round " << round;
    }
  }
}

TEST(PddlParserRobustness, RandomBytesAndTokenSoupNeverCrash) {
  std::mt19937 rng(777);
  Domain d = parseDomainFile(kDir + "woodworking-opt08-strips/domain.pddl");
  // clang-format off
  const std::vector<std::string> words = {
      "(", ")", "(", ")", "define", "domain", "problem", ":requirements", ":typing", ":adl",
      ":action-costs", ":types", "-", "either", "object", ":constants", ":predicates",
      ":functions", "number", ":action", ":parameters", ":precondition", ":effect", "and", "or",
      "not", "imply", "exists", "forall", "when", "=", "increase", "total-cost", "?x", "?y", "p",
      "q", "woodworking", ":domain", ":objects", ":init", ":goal", ":metric", "minimize", "3",
      "-1", "at", "start", "board", "part", "(either", ";", "\n"};
  // clang-format on
  for (int round = 0; round < 10000; ++round) {
    std::string text;
    const int length = static_cast<int>(rng() % 200);
    if (round % 2 == 0) {
      for (int i = 0; i < length; ++i) text += static_cast<char>(rng() % 256);
    } else {
      for (int i = 0; i < length; ++i) text += words[rng() % words.size()] + " ";
    }
    ASSERT_NE(tryDomain(text), Outcome::kOther) << "round " << round;
    ASSERT_NE(tryProblem(text, d), Outcome::kOther) << "round " << round;
  }
}

TEST(PddlParserRobustness, DeepNestingIsAnErrorNotAStackOverflow) {
  std::string deep = "(define (domain d) (:predicates (p)) (:action a :precondition ";
  for (int i = 0; i < 200000; ++i) deep += "(and ";
  EXPECT_EQ(tryDomain(deep), Outcome::kInputError);
  std::string unbalanced(100000, ')');
  EXPECT_EQ(tryDomain(unbalanced), Outcome::kInputError);
}

TEST(PddlParserRobustness, NestingJustUnderTheLimitParses) {
  // define (1) > action (2) > precondition nots (3 ...) > atom: the atom is at depth 3 + nots.
  const int nots = kMaxNesting - 3;
  std::string text = "(define (domain d) (:predicates (p)) (:action a :precondition ";
  for (int i = 0; i < nots; ++i) text += "(not ";
  text += "(p)";
  text += std::string(nots, ')');
  text += " :effect ";
  for (int i = 0; i < nots; ++i) text += "(and ";
  text += "(p)";
  text += std::string(nots, ')');
  text += "))";
  Domain d = parseDomain(text, "deep.pddl");
  const Effect* e = &d.actions[0].effect;
  int effectDepth = 0;
  while (e->kind == Effect::Kind::kAnd) {
    e = &e->children[0];
    ++effectDepth;
  }
  EXPECT_EQ(effectDepth, nots);
  EXPECT_EQ(e->atom.predicate, "p");
  const Condition* c = &d.actions[0].precondition;
  int depth = 0;
  while (c->kind == Condition::Kind::kNot) {
    c = &c->children[0];
    ++depth;
  }
  EXPECT_EQ(depth, nots);
  EXPECT_EQ(c->atom.predicate, "p");
}

}  // namespace
}  // namespace asymov::pddl
