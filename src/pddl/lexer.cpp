#include "pddl/lexer.hpp"

#include <string>

namespace asymov::pddl {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

TokenList::TokenList(std::string_view text, std::string file) : file_(std::move(file)), text_(text) {
  for (char& c : text_)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');

  tokens_.reserve(text_.size() / 4 + 1);
  std::vector<std::size_t> open;  // indices of the '(' not yet closed
  const std::size_t n = text_.size();
  std::size_t i = 0;
  int line = 1;
  std::size_t lineStart = 0;
  auto column = [&](std::size_t pos) { return static_cast<int>(pos - lineStart) + 1; };

  while (i < n) {
    const char c = text_[i];
    if (c == '\n') {
      ++i;
      ++line;
      lineStart = i;
    } else if (isSpace(c)) {
      ++i;
    } else if (c == ';') {
      while (i < n && text_[i] != '\n') ++i;
    } else if (c == '(') {
      Token t{Token::Kind::kOpen, std::string_view(text_).substr(i, 1), line, column(i), 0};
      if (static_cast<int>(open.size()) >= kMaxNesting)
        throw InputError({file_, t.line, t.column},
                         "expressions nested too deeply (more than " + std::to_string(kMaxNesting) + " levels)");
      open.push_back(tokens_.size());
      tokens_.push_back(t);
      ++i;
    } else if (c == ')') {
      Token t{Token::Kind::kClose, std::string_view(text_).substr(i, 1), line, column(i), 0};
      if (open.empty())
        throw InputError({file_, t.line, t.column}, "unbalanced parentheses: this ')' has no matching '('");
      t.match = open.back();
      tokens_[open.back()].match = tokens_.size();
      open.pop_back();
      tokens_.push_back(t);
      ++i;
    } else {
      const std::size_t start = i;
      while (i < n && !isSpace(text_[i]) && text_[i] != '(' && text_[i] != ')' && text_[i] != ';') ++i;
      tokens_.push_back({Token::Kind::kWord, std::string_view(text_).substr(start, i - start), line, column(start), 0});
    }
  }
  if (!open.empty()) {
    const Token& t = tokens_[open.back()];
    throw InputError({file_, t.line, t.column}, "unbalanced parentheses: this '(' is never closed");
  }
  tokens_.push_back({Token::Kind::kEnd, std::string_view(), line, column(n), 0});
}

}  // namespace asymov::pddl
