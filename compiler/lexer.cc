// The tokenizer. One pass over the bytes; every iteration consumes at least one byte.
#include "lexer.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

namespace tltl {

namespace {

struct Keyword {
  std::string_view word;
  Tok kind;
};

constexpr std::array<Keyword, 41> kKeywords = {{
    {"spec", Tok::kSpec},
    {"state", Tok::kState},
    {"const", Tok::kConst},
    {"let", Tok::kLet},
    {"pred", Tok::kPred},
    {"formula", Tok::kFormula},
    {"option", Tok::kOption},
    {"in", Tok::kIn},
    {"scale", Tok::kScale},
    {"true", Tok::kTrue},
    {"false", Tok::kFalse},
    {"not", Tok::kNot},
    {"and", Tok::kAnd},
    {"or", Tok::kOr},
    {"implies", Tok::kImplies},
    {"iff", Tok::kIff},
    {"xor", Tok::kXor},
    {"F", Tok::kEventually},
    {"eventually", Tok::kEventually},
    {"G", Tok::kAlways},
    {"always", Tok::kAlways},
    {"X", Tok::kNext},
    {"next", Tok::kNext},
    {"WX", Tok::kWeakNext},
    {"wnext", Tok::kWeakNext},
    {"U", Tok::kUntil},
    {"until", Tok::kUntil},
    {"T", Tok::kThen},
    {"then", Tok::kThen},
    {"Y", Tok::kPrevious},
    {"previous", Tok::kPrevious},
    {"Z", Tok::kWeakPrevious},
    {"wprevious", Tok::kWeakPrevious},
    {"O", Tok::kOnce},
    {"once", Tok::kOnce},
    {"H", Tok::kHistorically},
    {"historically", Tok::kHistorically},
    {"S", Tok::kSince},
    {"since", Tok::kSince},
    {"rise", Tok::kRise},
    {"fall", Tok::kFall},
}};

Tok KeywordKind(std::string_view word) {
  for (const Keyword& k : kKeywords) {
    if (k.word == word) return k.kind;
  }
  return Tok::kIdent;
}

bool IsIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
 public:
  Lexer(const SourceFile& file, Diagnostics& diags) : text_(file.text()), diags_(diags) {}

  std::vector<Token> Run() {
    std::vector<Token> tokens;
    while (true) {
      SkipSpaceAndComments();
      if (pos_ >= text_.size()) break;
      Token tok;
      if (Lex(tok)) tokens.push_back(tok);
    }
    Token eof;
    eof.kind = Tok::kEof;
    eof.range = {static_cast<std::uint32_t>(text_.size()),
                 static_cast<std::uint32_t>(text_.size())};
    tokens.push_back(eof);
    return tokens;
  }

 private:
  void SkipSpaceAndComments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        ++pos_;
      } else {
        break;
      }
    }
  }

  SourceRange Range(std::size_t begin, std::size_t end) const {
    return {static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)};
  }

  // Lexes one token starting at pos_; returns false (after a diagnostic) for a bad byte.
  bool Lex(Token& tok) {
    std::size_t begin = pos_;
    char c = text_[pos_];
    if (IsIdentStart(c)) {
      while (pos_ < text_.size() && IsIdentChar(text_[pos_])) ++pos_;
      tok.text = text_.substr(begin, pos_ - begin);
      tok.kind = KeywordKind(tok.text);
      tok.range = Range(begin, pos_);
      return true;
    }
    if (IsDigit(c) || (c == '.' && pos_ + 1 < text_.size() && IsDigit(text_[pos_ + 1]))) {
      return LexNumber(tok);
    }
    auto two = [&](char next) { return pos_ + 1 < text_.size() && text_[pos_ + 1] == next; };
    Tok kind;
    std::size_t length = 1;
    switch (c) {
      case '(':
        kind = Tok::kLParen;
        break;
      case ')':
        kind = Tok::kRParen;
        break;
      case '[':
        kind = Tok::kLBracket;
        break;
      case ']':
        kind = Tok::kRBracket;
        break;
      case ',':
        kind = Tok::kComma;
        break;
      case ':':
        kind = Tok::kColon;
        break;
      case ';':
        kind = Tok::kSemicolon;
        break;
      case '=':
        kind = Tok::kAssign;
        break;
      case '+':
        kind = Tok::kPlus;
        break;
      case '*':
        kind = Tok::kStar;
        break;
      case '/':
        kind = Tok::kSlash;
        break;
      case '!':
        kind = Tok::kNot;
        break;
      case '-':
        kind = two('>') ? Tok::kImplies : Tok::kMinus;
        length = two('>') ? 2 : 1;
        break;
      case '<':
        if (two('-') && pos_ + 2 < text_.size() && text_[pos_ + 2] == '>') {
          kind = Tok::kIff;  // `<->`; `x <-1` stays `x < -1`
          length = 3;
          break;
        }
        kind = two('=') ? Tok::kLessEq : Tok::kLess;
        length = two('=') ? 2 : 1;
        break;
      case '>':
        kind = two('=') ? Tok::kGreaterEq : Tok::kGreater;
        length = two('=') ? 2 : 1;
        break;
      case '&':
        kind = Tok::kAnd;
        length = two('&') ? 2 : 1;
        if (length == 1)
          diags_.Error(Range(begin, begin + 1), "`&` is not an operator; write `&&`");
        break;
      case '|':
        kind = Tok::kOr;
        length = two('|') ? 2 : 1;
        if (length == 1)
          diags_.Error(Range(begin, begin + 1), "`|` is not an operator; write `||`");
        break;
      default: {
        unsigned char byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
          return Bad(begin, fmt::format("unexpected character `{}`", c));
        }
        return Bad(begin, fmt::format("unexpected byte 0x{:02X}", byte));
      }
    }
    pos_ += length;
    tok.kind = kind;
    tok.text = text_.substr(begin, length);
    tok.range = Range(begin, pos_);
    return true;
  }

  bool Bad(std::size_t begin, std::string message) {
    pos_ = begin + 1;
    diags_.Error(Range(begin, pos_), std::move(message));
    return false;
  }

  // number = digits [ "." digits ] [ ("e" | "E") ["+" | "-"] digits ] [ "s" ] | "." digits ...
  bool LexNumber(Token& tok) {
    std::size_t begin = pos_;
    bool integer = true;
    while (pos_ < text_.size() && IsDigit(text_[pos_])) ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '.') {
      integer = false;
      ++pos_;
      while (pos_ < text_.size() && IsDigit(text_[pos_])) ++pos_;
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t save = pos_;
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (pos_ < text_.size() && IsDigit(text_[pos_])) {
        integer = false;
        while (pos_ < text_.size() && IsDigit(text_[pos_])) ++pos_;
      } else {
        pos_ = save;
      }
    }
    // The unit of a time bound in seconds: `2.5s` (only `s`, directly after the digits).
    bool seconds = pos_ < text_.size() && text_[pos_] == 's' &&
                   (pos_ + 1 >= text_.size() || !IsIdentChar(text_[pos_ + 1]));
    std::size_t digits_end = pos_;
    if (seconds) ++pos_;
    if (!seconds && pos_ < text_.size() && IsIdentChar(text_[pos_])) {
      while (pos_ < text_.size() && IsIdentChar(text_[pos_])) ++pos_;
      diags_.Error(Range(begin, pos_),
                   fmt::format("malformed number `{}`", text_.substr(begin, pos_ - begin)));
      // Go on with a number token so that the parser reports nothing more.
      tok.kind = Tok::kNumber;
      tok.text = text_.substr(begin, pos_ - begin);
      tok.range = Range(begin, pos_);
      tok.number = 0;
      return true;
    }
    tok.kind = Tok::kNumber;
    tok.text = text_.substr(begin, pos_ - begin);
    tok.range = Range(begin, pos_);
    tok.is_integer = integer && !seconds;
    tok.seconds = seconds;
    std::string copy(text_.substr(begin, digits_end - begin));
    double value = 0;
    auto result = std::from_chars(copy.data(), copy.data() + copy.size(), value);
    if (result.ec == std::errc::result_out_of_range) {
      value = std::strtod(copy.c_str(), nullptr);  // underflow gives 0 or a subnormal
    }
    if ((result.ec != std::errc() && result.ec != std::errc::result_out_of_range) ||
        !std::isfinite(value)) {
      diags_.Error(tok.range, fmt::format("number `{}` is out of range", tok.text));
      value = 0;
    }
    tok.number = value;
    return true;
  }

  std::string_view text_;
  Diagnostics& diags_;
  std::size_t pos_ = 0;
};

}  // namespace

std::vector<Token> Tokenize(const SourceFile& file, Diagnostics& diags) {
  return Lexer(file, diags).Run();
}

bool IsKeyword(std::string_view word) { return KeywordKind(word) != Tok::kIdent; }

std::string_view TokName(Tok kind) {
  switch (kind) {
    case Tok::kEof:
      return "end of file";
    case Tok::kIdent:
      return "a name";
    case Tok::kNumber:
      return "a number";
    case Tok::kSpec:
      return "`spec`";
    case Tok::kState:
      return "`state`";
    case Tok::kConst:
      return "`const`";
    case Tok::kLet:
      return "`let`";
    case Tok::kPred:
      return "`pred`";
    case Tok::kFormula:
      return "`formula`";
    case Tok::kOption:
      return "`option`";
    case Tok::kIn:
      return "`in`";
    case Tok::kScale:
      return "`scale`";
    case Tok::kTrue:
      return "`true`";
    case Tok::kFalse:
      return "`false`";
    case Tok::kNot:
      return "`!`";
    case Tok::kAnd:
      return "`&&`";
    case Tok::kOr:
      return "`||`";
    case Tok::kImplies:
      return "`->`";
    case Tok::kIff:
      return "`<->`";
    case Tok::kXor:
      return "`xor`";
    case Tok::kEventually:
      return "`F`";
    case Tok::kAlways:
      return "`G`";
    case Tok::kNext:
      return "`X`";
    case Tok::kWeakNext:
      return "`WX`";
    case Tok::kUntil:
      return "`U`";
    case Tok::kThen:
      return "`T`";
    case Tok::kPrevious:
      return "`Y`";
    case Tok::kWeakPrevious:
      return "`Z`";
    case Tok::kOnce:
      return "`O`";
    case Tok::kHistorically:
      return "`H`";
    case Tok::kSince:
      return "`S`";
    case Tok::kRise:
      return "`rise`";
    case Tok::kFall:
      return "`fall`";
    case Tok::kLParen:
      return "`(`";
    case Tok::kRParen:
      return "`)`";
    case Tok::kLBracket:
      return "`[`";
    case Tok::kRBracket:
      return "`]`";
    case Tok::kComma:
      return "`,`";
    case Tok::kColon:
      return "`:`";
    case Tok::kSemicolon:
      return "`;`";
    case Tok::kAssign:
      return "`=`";
    case Tok::kPlus:
      return "`+`";
    case Tok::kMinus:
      return "`-`";
    case Tok::kStar:
      return "`*`";
    case Tok::kSlash:
      return "`/`";
    case Tok::kLess:
      return "`<`";
    case Tok::kLessEq:
      return "`<=`";
    case Tok::kGreater:
      return "`>`";
    case Tok::kGreaterEq:
      return "`>=`";
  }
  return "a token";
}

}  // namespace tltl
