#include "pddl/lexer.hpp"

#include <gtest/gtest.h>

#include <string>

namespace asymov::pddl {
namespace {

using K = Token::Kind;

TEST(PddlLexer, SplitsParenthesesAndWordsWithPositions) {
  TokenList t("(define (Domain X-1)\n\t(:predicates ?v - Type))", "f.pddl");
  ASSERT_EQ(t.size(), 14u);
  const char* texts[] = {"(", "define", "(", "domain", "x-1", ")", "(", ":predicates", "?v", "-", "type", ")", ")"};
  for (std::size_t i = 0; i + 1 < t.size(); ++i) EXPECT_EQ(t[i].text, texts[i]) << i;
  EXPECT_EQ(t[0].kind, K::kOpen);
  EXPECT_EQ(t[1].kind, K::kWord);
  EXPECT_EQ(t[5].kind, K::kClose);
  EXPECT_EQ(t[12].kind, K::kClose);
  EXPECT_EQ(t[13].kind, K::kEnd);
  EXPECT_EQ(t[4].line, 1);
  EXPECT_EQ(t[4].column, 17);
  EXPECT_EQ(t[7].line, 2);
  EXPECT_EQ(t[7].column, 3);  // a tab counts as one column
  EXPECT_EQ(t.where(t[9]).str(), "f.pddl:2:18");
}

TEST(PddlLexer, ParenthesesKnowTheirMatch) {
  TokenList t("(a (b) (c (d)))", "f");
  // 0( 1a 2( 3b 4) 5( 6c 7( 8d 9) 10) 11)
  EXPECT_EQ(t[0].match, 11u);
  EXPECT_EQ(t[11].match, 0u);
  EXPECT_EQ(t[2].match, 4u);
  EXPECT_EQ(t[4].match, 2u);
  EXPECT_EQ(t[5].match, 10u);
  EXPECT_EQ(t[7].match, 9u);
}

TEST(PddlLexer, CommentsRunToTheEndOfTheLine) {
  TokenList t("a ; b ( c\r\nd;e)\n;f", "f");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].text, "a");
  EXPECT_EQ(t[1].text, "d");
  EXPECT_EQ(t[1].line, 2);
  EXPECT_EQ(t[2].kind, K::kEnd);
  EXPECT_EQ(t[2].line, 3);
  EXPECT_EQ(t[2].column, 3);
}

TEST(PddlLexer, EmptyTextIsJustTheEnd) {
  TokenList t("", "f");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].kind, K::kEnd);
  EXPECT_EQ(t[0].line, 1);
  EXPECT_EQ(t[0].column, 1);
}

TEST(PddlLexer, UnbalancedParenthesesAreErrors) {
  try {
    TokenList t("(a\n  (b (c))\n  (d", "f");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f:3:3: error: unbalanced parentheses: this '(' is never closed");
  }
  try {
    TokenList t("(a))", "f");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f:1:4: error: unbalanced parentheses: this ')' has no matching '('");
  }
}

TEST(PddlLexer, NestingIsLimited) {
  const std::string ok = std::string(kMaxNesting, '(') + std::string(kMaxNesting, ')');
  EXPECT_NO_THROW(TokenList(ok, "f"));
  const std::string deep = std::string(kMaxNesting + 1, '(') + std::string(kMaxNesting + 1, ')');
  try {
    TokenList t(deep, "f");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f:1:" + std::to_string(kMaxNesting + 1) +
                                         ": error: expressions nested too deeply (more than " +
                                         std::to_string(kMaxNesting) + " levels)");
  }
}

TEST(PddlLexer, ArbitraryBytesBecomeWords) {
  const std::string bytes("\x01\xff\x00z", 4);
  TokenList t(bytes, "f");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].text.size(), 4u);
}

}  // namespace
}  // namespace asymov::pddl
