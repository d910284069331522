#include "script_args.h"

#include <string>

#include "script_error.h"

namespace shardkit::sim::detail {
namespace {

class ArgParser {
 public:
  ArgParser(const std::vector<Token>& tokens, std::size_t first) : tokens_(tokens), pos_(first) {}

  std::vector<Arg> top_level() {
    std::vector<Arg> args;
    while (!at_end()) {
      if (peek().kind == TokenKind::RParen) fail_at(peek().offset, "unexpected ')'");
      args.push_back(argument());
      skip_separator();
    }
    return args;
  }

 private:
  bool at_end() const { return pos_ >= tokens_.size(); }
  const Token& peek() const { return tokens_[pos_]; }
  bool next_is(TokenKind kind, std::size_t ahead = 0) const {
    return pos_ + ahead < tokens_.size() && tokens_[pos_ + ahead].kind == kind;
  }

  // One comma may separate arguments; a second one is a typo worth reporting.
  void skip_separator() {
    if (next_is(TokenKind::Comma)) ++pos_;
    if (next_is(TokenKind::Comma)) fail_at(peek().offset, "unexpected ','");
  }

  Arg argument() {
    Arg arg;
    if (next_is(TokenKind::Word) && next_is(TokenKind::Equals, 1)) {
      arg.name = peek().text;
      arg.name_offset = peek().offset;
      const Token& equals = tokens_[pos_ + 1];
      pos_ += 2;
      if (at_end() || next_is(TokenKind::Comma) || next_is(TokenKind::RParen))
        fail_at(at_end() ? equals.offset + 1 : peek().offset,
                "missing value after '" + std::string(arg.name) + "='");
    }
    arg.value = item();
    return arg;
  }

  Item item() {
    const Token& token = peek();
    switch (token.kind) {
      case TokenKind::Number: {
        ++pos_;
        Item item;
        item.kind = ItemKind::Number;
        item.begin = token.offset;
        item.end = token.offset + token.text.size();
        item.number = token.number;
        return item;
      }
      case TokenKind::LParen: return vector();
      case TokenKind::Word: return word_or_call();
      default: fail_at(token.offset, "unexpected '" + std::string(token.text) + "'");
    }
  }

  Item vector() {
    Item item;
    item.kind = ItemKind::Vector;
    item.begin = peek().offset;
    ++pos_;
    int count = 0;
    while (!next_is(TokenKind::RParen)) {
      if (at_end()) fail_at(item.begin, "'(' is not closed");
      const Token& token = peek();
      if (token.kind != TokenKind::Number)
        fail_at(token.offset, "a vector (x, y, z) holds numbers only, got " + quoted(token.text));
      if (count == 3) fail_at(token.offset, "a vector has 3 numbers; this is a 4th");
      item.vector[count++] = token.number;
      ++pos_;
      skip_separator();
    }
    if (count != 3) fail_at(item.begin, "a vector needs 3 numbers, got " + std::to_string(count));
    item.end = peek().offset + 1;
    ++pos_;
    return item;
  }

  Item word_or_call() {
    Item item;
    item.kind = ItemKind::Word;
    item.begin = peek().offset;
    item.word = peek().text;
    item.end = item.begin + item.word.size();
    ++pos_;
    if (!next_is(TokenKind::LParen)) return item;
    item.kind = ItemKind::Call;
    if (++depth_ > kMaxNesting)
      fail_at(item.begin, "domains nested more than " + std::to_string(kMaxNesting) + " deep");
    std::size_t open = peek().offset;
    ++pos_;
    while (!next_is(TokenKind::RParen)) {
      if (at_end()) fail_at(open, "'(' of " + quoted(item.word) + " is not closed");
      if (next_is(TokenKind::Comma)) fail_at(peek().offset, "unexpected ','");
      item.args.push_back(argument());
      skip_separator();
    }
    item.end = peek().offset + 1;
    ++pos_;
    --depth_;
    return item;
  }

  const std::vector<Token>& tokens_;
  std::size_t pos_;
  int depth_ = 0;
};

}  // namespace

std::vector<Arg> parse_arguments(const std::vector<Token>& tokens, std::size_t first) {
  return ArgParser(tokens, first).top_level();
}

}  // namespace shardkit::sim::detail
