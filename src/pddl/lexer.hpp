#pragma once
// Tokenizer for PDDL text: parentheses and words (names, ?variables, :keywords, numbers, '-').
//
// The whole text is lower-cased first (PDDL is case-insensitive); ';' starts a comment that runs
// to the end of the line. Tokenizing also checks that the parentheses balance and that they nest
// at most kMaxNesting deep, so that the recursive-descent parser can rely on both: every '('
// knows its matching ')', and recursion depth is bounded. Errors are InputError with the place.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace asymov::pddl {

// No real PDDL file comes close; the limit keeps recursion (and stack use) bounded on hostile
// input, including in sanitizer builds where stack frames are much larger.
inline constexpr int kMaxNesting = 1000;

struct Token {
  enum class Kind { kOpen, kClose, kWord, kEnd };
  Kind kind = Kind::kEnd;
  std::string_view text;  // lower-cased; empty for kEnd
  int line = 0;
  int column = 0;
  std::size_t match = 0;  // for kOpen and kClose: index of the matching parenthesis
};

// Owns the lower-cased text that the tokens point into; neither copyable nor movable, so that
// the views stay valid.
class TokenList {
 public:
  // Throws InputError on unbalanced parentheses or too deep nesting.
  TokenList(std::string_view text, std::string file);
  TokenList(const TokenList&) = delete;
  TokenList& operator=(const TokenList&) = delete;

  const std::string& file() const { return file_; }
  // The tokens, always ending with one kEnd token (placed at the end of the text).
  const std::vector<Token>& tokens() const { return tokens_; }
  const Token& operator[](std::size_t i) const { return tokens_[i]; }
  std::size_t size() const { return tokens_.size(); }

  SourceLocation where(const Token& t) const { return {file_, t.line, t.column}; }

 private:
  std::string file_;
  std::string text_;
  std::vector<Token> tokens_;
};

}  // namespace asymov::pddl
