// Tokens: each file is tokenised once into a flat vector; loops and macros replay it by index.
#pragma once

#include <cstdint>

#include "sdl/keywords.h"

namespace strale::sdl {

enum class Tok : uint8_t { End, Number, String, Ident, Keyword, Symbol };

enum class Sym : uint16_t {
  LBrace,
  RBrace,
  LParen,
  RParen,
  LBracket,
  RBracket,
  Less,
  Greater,
  LessEq,
  GreaterEq,
  Equal,
  NotEq,
  Plus,
  Minus,
  Star,
  Slash,
  Comma,
  Semicolon,
  Dot,
  Question,
  Colon,
  Bang,
  Amp,
  Bar,
  Hash
};

struct Token {
  Tok kind = Tok::End;
  uint16_t code = 0;  // Kw for keywords, Sym for symbols
  int32_t file = 0;   // index in the interpreter's file table
  int32_t line = 0, column = 0;
  int32_t index = 0;  // identifier id, or string index in the file's string table
  double number = 0;

  bool is(Sym s) const { return kind == Tok::Symbol && code == static_cast<uint16_t>(s); }
  bool is(Kw k) const { return kind == Tok::Keyword && code == static_cast<uint16_t>(k); }
  Kw kw() const { return static_cast<Kw>(code); }
  Sym sym() const { return static_cast<Sym>(code); }
};

}  // namespace strale::sdl
