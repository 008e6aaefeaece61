#include "sdl/lexer.h"

#include <cstdlib>

namespace strale::sdl {

int Interner::intern(std::string_view name) {
  auto it = ids_.find(std::string(name));
  if (it != ids_.end()) return it->second;
  int id = static_cast<int>(names_.size());
  names_.emplace_back(name);
  ids_.emplace(names_.back(), id);
  return id;
}

namespace {

bool is_ident_start(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_ident_char(unsigned char c) {
  return is_ident_start(c) || (c >= '0' && c <= '9');
}
bool is_digit(unsigned char c) {
  return c >= '0' && c <= '9';
}

class Lexer {
 public:
  Lexer(std::string_view text, int file, Interner& interner)
      : s_(text), file_(file), interner_(interner) {}

  LexedFile run() {
    LexedFile out;
    out.tokens.reserve(s_.size() / 4 + 16);
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") advance(3);  // UTF-8 byte order mark
    for (;;) {
      skip_space_and_comments();
      Token t;
      t.file = file_;
      t.line = line_;
      t.column = col();
      if (p_ >= s_.size()) {
        out.tokens.push_back(t);
        return out;
      }
      unsigned char c = s_[p_];
      if (is_ident_start(c)) {
        size_t b = p_;
        while (p_ < s_.size() && is_ident_char(s_[p_])) ++p_;
        std::string_view word = s_.substr(b, p_ - b);
        if (auto k = find_keyword(word)) {
          t.kind = Tok::Keyword;
          t.code = static_cast<uint16_t>(*k);
        } else {
          t.kind = Tok::Ident;
          t.index = interner_.intern(word);
        }
      } else if (is_digit(c) || (c == '.' && p_ + 1 < s_.size() && is_digit(s_[p_ + 1]))) {
        t.kind = Tok::Number;
        t.number = number();
      } else if (c == '"') {
        t.kind = Tok::String;
        t.index = static_cast<int32_t>(out.strings.size());
        out.strings.push_back(string_literal());
      } else {
        t.kind = Tok::Symbol;
        t.code = static_cast<uint16_t>(symbol(c));
      }
      out.tokens.push_back(t);
    }
  }

 private:
  int col() const { return static_cast<int>(p_ - line_start_) + 1; }
  void advance(size_t n) { p_ += n; }
  void newline() {
    ++line_;
    line_start_ = p_;
  }

  void skip_space_and_comments() {
    while (p_ < s_.size()) {
      char c = s_[p_];
      if (c == '\n') {
        ++p_;
        newline();
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++p_;
      } else if (c == '/' && p_ + 1 < s_.size() && s_[p_ + 1] == '/') {
        while (p_ < s_.size() && s_[p_] != '\n') ++p_;
      } else if (c == '/' && p_ + 1 < s_.size() && s_[p_ + 1] == '*') {
        block_comment();
      } else {
        return;
      }
    }
  }

  // POV-Ray's block comments nest.
  void block_comment() {
    int start_line = line_, start_col = col();
    int depth = 0;
    while (p_ < s_.size()) {
      if (s_[p_] == '/' && p_ + 1 < s_.size() && s_[p_ + 1] == '*') {
        ++depth;
        p_ += 2;
      } else if (s_[p_] == '*' && p_ + 1 < s_.size() && s_[p_ + 1] == '/') {
        p_ += 2;
        if (--depth == 0) return;
      } else if (s_[p_] == '\n') {
        ++p_;
        newline();
      } else {
        ++p_;
      }
    }
    throw LexError("unterminated comment (the /* here has no matching */)", start_line, start_col);
  }

  double number() {
    size_t b = p_;
    while (p_ < s_.size() && is_digit(s_[p_])) ++p_;
    if (p_ < s_.size() && s_[p_] == '.') {
      ++p_;
      while (p_ < s_.size() && is_digit(s_[p_])) ++p_;
    }
    if (p_ < s_.size() && (s_[p_] == 'e' || s_[p_] == 'E')) {
      size_t q = p_ + 1;
      if (q < s_.size() && (s_[q] == '+' || s_[q] == '-')) ++q;
      if (q < s_.size() && is_digit(s_[q])) {
        p_ = q;
        while (p_ < s_.size() && is_digit(s_[p_])) ++p_;
      }
    }
    std::string text(s_.substr(b, p_ - b));
    return std::strtod(text.c_str(), nullptr);
  }

  std::string string_literal() {
    int start_line = line_, start_col = col();
    ++p_;
    std::string out;
    while (p_ < s_.size()) {
      char c = s_[p_];
      if (c == '"') {
        ++p_;
        return out;
      }
      if (c == '\n') {
        ++p_;
        newline();
        out += c;
        continue;
      }
      if (c == '\\' && p_ + 1 < s_.size()) {
        char e = s_[p_ + 1];
        p_ += 2;
        switch (e) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'r':
            out += '\r';
            break;
          case 'a':
            out += '\a';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'v':
            out += '\v';
            break;
          case '0':
            out += '\0';
            break;
          case '\\':
            out += '\\';
            break;
          case '"':
            out += '"';
            break;
          case '\'':
            out += '\'';
            break;
          default:  // unknown escapes are kept as written, as POV-Ray does (with a warning there)
            out += '\\';
            out += e;
            if (e == '\n') newline();
        }
        continue;
      }
      out += c;
      ++p_;
    }
    throw LexError("unterminated string (the \" here has no closing \")", start_line, start_col);
  }

  Sym symbol(unsigned char c) {
    auto two = [&](char next) { return p_ + 1 < s_.size() && s_[p_ + 1] == next; };
    Sym s;
    size_t n = 1;
    switch (c) {
      case '{':
        s = Sym::LBrace;
        break;
      case '}':
        s = Sym::RBrace;
        break;
      case '(':
        s = Sym::LParen;
        break;
      case ')':
        s = Sym::RParen;
        break;
      case '[':
        s = Sym::LBracket;
        break;
      case ']':
        s = Sym::RBracket;
        break;
      case '<':
        if (two('=')) {
          s = Sym::LessEq;
          n = 2;
        } else
          s = Sym::Less;
        break;
      case '>':
        if (two('=')) {
          s = Sym::GreaterEq;
          n = 2;
        } else
          s = Sym::Greater;
        break;
      case '!':
        if (two('=')) {
          s = Sym::NotEq;
          n = 2;
        } else
          s = Sym::Bang;
        break;
      case '=':
        s = Sym::Equal;
        break;
      case '+':
        s = Sym::Plus;
        break;
      case '-':
        s = Sym::Minus;
        break;
      case '*':
        s = Sym::Star;
        break;
      case '/':
        s = Sym::Slash;
        break;
      case ',':
        s = Sym::Comma;
        break;
      case ';':
        s = Sym::Semicolon;
        break;
      case '.':
        s = Sym::Dot;
        break;
      case '?':
        s = Sym::Question;
        break;
      case ':':
        s = Sym::Colon;
        break;
      case '&':
        s = Sym::Amp;
        break;
      case '|':
        s = Sym::Bar;
        break;
      case '#':
        s = Sym::Hash;
        break;
      default: {
        char buf[64];
        if (c >= 32 && c < 127)
          std::snprintf(buf, sizeof buf, "unexpected character '%c'", c);
        else
          std::snprintf(buf, sizeof buf, "unexpected byte 0x%02X outside a string or comment", c);
        throw LexError(buf, line_, col());
      }
    }
    p_ += n;
    return s;
  }

  std::string_view s_;
  int file_;
  Interner& interner_;
  size_t p_ = 0;
  size_t line_start_ = 0;
  int line_ = 1;
};

}  // namespace

LexedFile lex(std::string_view text, int file_index, Interner& interner) {
  // Old Mac files end lines with a lone CR: made LF here, so that lines count as the editor
  // shows them (CRLF is left alone; its CR is a blank).
  if (text.find('\r') != std::string_view::npos) {
    std::string unix_lines(text);
    for (size_t i = 0; i < unix_lines.size(); ++i)
      if (unix_lines[i] == '\r' && (i + 1 == unix_lines.size() || unix_lines[i + 1] != '\n'))
        unix_lines[i] = '\n';
    return Lexer(unix_lines, file_index, interner).run();
  }
  return Lexer(text, file_index, interner).run();
}

}  // namespace strale::sdl
