// Turns one file's text into tokens with exact line:column (columns count bytes from 1).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sdl/token.h"

namespace strale::sdl {

// Identifier names are interned once so the interpreter compares and looks up integers.
class Interner {
 public:
  int intern(std::string_view name);
  const std::string& name(int id) const { return names_[id]; }
  size_t size() const { return names_.size(); }

 private:
  std::unordered_map<std::string, int> ids_;
  std::vector<std::string> names_;
};

struct LexError : std::runtime_error {
  int line, column;
  LexError(const std::string& msg, int l, int c) : std::runtime_error(msg), line(l), column(c) {}
};

struct LexedFile {
  std::vector<Token> tokens;  // always ends with one Tok::End
  std::vector<std::string> strings;
};

// Throws LexError for an unterminated comment or string and for bytes that cannot start a token.
LexedFile lex(std::string_view text, int file_index, Interner& interner);

}  // namespace strale::sdl
