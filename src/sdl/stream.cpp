// The token stream: replays the lexed files, runs directives where they appear, expands macro
// calls, and keeps the symbol scopes.
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "sdl/interpreter.h"

namespace strale::sdl {

void NestGuard::too_deep(const Token& t) {
  --in.nesting_;
  in.fail(t, "nesting too deep (more than " + std::to_string(kMaxNesting) +
                 " nested blocks or expressions)");
}

bool Interpreter::accept_raw(Sym s) {
  if (ungot_) return accept(s);
  const Token t = files_[pos_.file].lexed[pos_.index];
  if (t.is(s)) {
    ++pos_.index;
    return true;
  }
  return false;
}

static const char* sym_text(Sym s) {
  static const char* names[] = {"{", "}", "(", ")", "[", "]", "<", ">", "<=", ">=", "=", "!=", "+",
                                "-", "*", "/", ",", ";", ".", "?", ":", "!",  "&",  "|", "#"};
  return names[static_cast<int>(s)];
}

std::string Interpreter::describe(const Token& t) const {
  switch (t.kind) {
    case Tok::End:
      return "end of file";
    case Tok::Number: {
      std::ostringstream o;
      o << "number " << t.number;
      return o.str();
    }
    case Tok::String:
      return "string \"" + string_of(t) + "\"";
    case Tok::Ident:
      return "identifier '" + ident_name(t) + "'";
    case Tok::Keyword:
      return "keyword '" + std::string(keyword_name(t.kw())) + "'";
    case Tok::Symbol:
      return std::string("'") + sym_text(t.sym()) + "'";
  }
  return "?";
}

void Interpreter::expect(Sym s, const char* what) {
  Token t = next();
  if (!t.is(s))
    fail(t, std::string("expected '") + sym_text(s) + "'" +
                (what && *what ? std::string(" ") + what : "") + ", found " + describe(t));
}

void Interpreter::expect_lbrace(std::string what) {
  Token t = next();
  if (!t.is(Sym::LBrace))
    fail(t, std::string("expected '{' after ") + what + ", found " + describe(t));
}

void Interpreter::expect_rbrace(const Token& open) {
  Token t = next();
  if (t.is(Sym::RBrace)) return;
  if (t.kind == Tok::End) fail_unclosed(open);
  fail(t, "expected '}' to close the block opened at line " + std::to_string(open.line) +
              ", found " + describe(t));
}

scene::SourceLocation Interpreter::where(const Token& t) const {
  scene::SourceLocation w;
  if (t.file >= 0 && t.file < static_cast<int>(files_.size())) w.file = files_[t.file].name;
  w.line = t.line;
  w.column = t.column;
  return w;
}

// The include and macro calls that led to the current place, innermost first; a long chain
// (deep recursion) shows its two ends.
std::string Interpreter::chain_text() const {
  std::vector<std::string> lines;
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
    if (it->kind == FrameKind::Macro)
      lines.push_back("\n  in macro '" + interner_.name(it->name) + "' called at " +
                      where(it->at).str());
    else if (it->kind == FrameKind::Include)
      lines.push_back("\n  in file included from " + where(it->at).str());
  }
  std::string out;
  const size_t keep = 8;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines.size() > 2 * keep && i == keep)
      out += "\n  ... " + std::to_string(lines.size() - 2 * keep) + " more calls ...";
    if (lines.size() > 2 * keep && i >= keep && i < lines.size() - keep) continue;
    out += lines[i];
  }
  return out;
}

void Interpreter::fail_unclosed(const Token& open) const {
  Token brace = open;
  if (!open.is(Sym::LBrace)) {  // the keyword's own '{', when it follows it in the file
    const LexedFile& tokens = files_[open.file].lexed;
    for (size_t i = 0; i + 1 < tokens.size(); ++i) {
      if (tokens[i].line != open.line || tokens[i].column != open.column) continue;
      if (tokens[i + 1].is(Sym::LBrace)) brace = tokens[i + 1];
      break;
    }
  }
  fail(brace, "unclosed '{' (end of file reached before its '}')");
}

void Interpreter::fail(const Token& t, const std::string& msg) const {
  ParseError e(where(t).str() + ": error: " + msg + chain_text());
  e.where = where(t);
  throw e;
}

void Interpreter::not_supported(const Token& t, const std::string& what) const {
  fail(t, what + " is not supported yet");
}

void Interpreter::warn(const Token& t, const std::string& msg) const {
  if (options_.warning_stream) options_.warning_stream(where(t).str() + ": warning: " + msg);
}

void Interpreter::note_unsupported(const Token& t, const std::string& what) {
  scene_.unsupported.push_back(what + " at " + where(t).str());
}

// ---------------------------------------------------------------- symbols

Value* Interpreter::lookup_and_cache(int id) {
  Value* found = nullptr;
  for (auto it = scopes_.rbegin(); it != scopes_.rend() && !found; ++it) {
    if (!it->aliases.empty()) {
      auto a = it->aliases.find(id);
      if (a != it->aliases.end()) {
        found = a->second;
        break;
      }
    }
    auto f = it->values.find(id);
    if (f != it->values.end()) found = &f->second;
  }
  if (id >= 0) {
    if (static_cast<size_t>(id) >= lookup_cache_.size())
      lookup_cache_.resize(std::max(interner_.size(), static_cast<size_t>(id) + 1));
    lookup_cache_[id] = {found, bindings_generation_};
  }
  return found;
}

// #local writes the innermost scope; #declare changes the innermost existing definition (a
// macro's local included, as POV-Ray does) or else creates a global one. A by-reference macro
// parameter writes through to the caller's variable either way.
const Value* Interpreter::in_current_scope(int id, size_t scope) const {
  const Scope& s = scope < scopes_.size() ? scopes_[scope] : scopes_.back();
  if (auto a = s.aliases.find(id); a != s.aliases.end()) return a->second;
  auto f = s.values.find(id);
  return f == s.values.end() ? nullptr : &f->second;
}

void Interpreter::declare(int id, Value v, bool local, size_t scope) {
  if (local) {
    Scope& s = scope < scopes_.size() ? scopes_[scope] : scopes_.back();
    if (auto a = s.aliases.find(id); a != s.aliases.end()) {
      *a->second = std::move(v);
      return;
    }
    if (s.values.insert_or_assign(id, std::move(v)).second) ++bindings_generation_;
    return;
  }
  if (Value* old = lookup(id)) {
    *old = std::move(v);
    return;
  }
  scopes_.front().values[id] = std::move(v);
  ++bindings_generation_;
}

bool Interpreter::undef(int id) {
  ++bindings_generation_;
  for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
    if (it->aliases.erase(id)) return true;
    auto f = it->values.find(id);
    if (f == it->values.end()) continue;
    const Value* gone = &f->second;
    for (auto& s : scopes_)  // no alias may outlive the variable it names
      std::erase_if(s.aliases, [&](const auto& a) { return a.second == gone; });
    it->values.erase(f);
    return true;
  }
  return false;
}

// ---------------------------------------------------------------- the stream

Token Interpreter::raw_next() {
  if (ungot_) {
    ungot_ = false;
    return last_;
  }
  Token t = files_[pos_.file].lexed[pos_.index];
  if (t.kind != Tok::End) ++pos_.index;
  last_ = t;
  return t;
}

Token Interpreter::fetch() {
  for (;;) {
    Token t = files_[pos_.file].lexed[pos_.index];
    if (t.kind == Tok::End) {
      if (end_of_file(t)) continue;
      return t;
    }
    ++pos_.index;
    if (t.kind == Tok::Symbol && t.sym() == Sym::Hash) {
      directive(t);
      if (ungot_) {  // the directive looked one token ahead: that token comes next
        ungot_ = false;
        return last_;
      }
      continue;
    }
    if (t.kind == Tok::Ident) {
      Value* v = lookup(t.index);
      if (v && v->type == ValueType::Macro) {
        auto m = v->get<Macro>();
        invoke_macro(t, m);
        continue;
      }
    }
    return t;
  }
}

bool Interpreter::end_of_file(const Token& eof) {
  if (!frames_.empty()) {
    Frame& f = frames_.back();
    switch (f.kind) {
      case FrameKind::Include:
        if (f.scope) pop_scope();
        pos_ = f.pos;
        frames_.pop_back();
        --include_depth_;
        return true;
      case FrameKind::Macro:
        fail(f.at, "macro body has no #end");
      default: {
        const char* what = f.kind == FrameKind::While    ? "#while"
                           : f.kind == FrameKind::Switch ? "#switch"
                           : f.kind == FrameKind::For    ? "#for"
                                                         : "#if";
        fail(f.at, std::string(what) + " has no matching #end before the end of the file");
      }
    }
  }
  return false;
}

std::string Interpreter::find_include(const std::string& name, int from_file,
                                      bool guess_extension) const {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  if (fs::path(name).is_absolute()) dirs.push_back("");
  dirs.push_back(files_[from_file].dir);
  dirs.push_back(scene_dir_);
  for (const auto& d : options_.library_paths) dirs.push_back(d);
  std::string fallback = default_include_dir();
  if (!fallback.empty()) dirs.push_back(fallback);
  bool has_ext = !guess_extension || fs::path(name).has_extension();
  for (const auto& d : dirs) {
    fs::path base = d.empty() ? fs::path(name) : fs::path(d) / name;
    std::error_code ec;
    if (fs::is_regular_file(base, ec)) return note_read(base.lexically_normal().string());
    if (!has_ext) {
      for (const char* ext : {".inc", ".pov"}) {
        fs::path p = base;
        p += ext;
        if (fs::is_regular_file(p, ec)) return note_read(p.lexically_normal().string());
      }
    }
  }
  return {};
}

namespace {

// POV-Ray's material and design libraries, of which Strale ships designs of its own under the
// same names (docs/includes.md): their pictures differ from POV-Ray's by design, which a scene
// using them is told once per file.
bool is_own_design(const std::string& path) {
  static const char* const kDesigns[] = {
      "textures.inc", "woods.inc",  "woodmaps.inc", "stones1.inc", "stones2.inc",
      "stoneold.inc", "skies.inc",  "stars.inc",    "glass.inc",   "glass_old.inc",
      "golds.inc",    "metals.inc", "chars.inc",    "logo.inc",    "stage1.inc"};
  namespace fs = std::filesystem;
  const std::string own = default_include_dir();
  if (own.empty()) return false;
  std::error_code ec;
  const fs::path dir = fs::path(path).parent_path();
  if (!fs::equivalent(dir, fs::path(own), ec)) return false;
  const std::string file = fs::path(path).filename().string();
  // Every file there but the include files of facts is Strale's own: colour-map files, the
  // images and voxel files scenes read (test.png, plasma2.png, spiral.df3, ...).
  if (fs::path(file).extension() != ".inc") return true;
  for (const char* d : kDesigns)
    if (file == d) return true;
  return false;
}

}  // namespace

void Interpreter::note_own_design(const Token& at, const std::string& path) {
  if (!is_own_design(path) || !designs_noted_.insert(path).second) return;
  const std::string file = std::filesystem::path(path).filename().string();
  const bool include = std::filesystem::path(path).extension() == ".inc";
  warn(at, file +
               (include ? " is Strale's own design of POV-Ray's library (the same names, other "
                          "materials)"
                        : " is Strale's own file under POV-Ray's name (the same size, other "
                          "content)") +
               ", so the picture differs from POV-Ray's there; "
               "+L/usr/share/povray-3.7/include (POV-Ray's include folder) uses POV-Ray's");
}

void Interpreter::open_include(const Token& at, const std::string& name) {
  if (include_depth_ >= 64) fail(at, "includes nested too deeply (more than 64 levels)");
  std::string path = find_include(name, at.file);
  if (path.empty()) fail(at, "cannot find include file \"" + name + "\"");
  int index;
  auto cached = file_cache_.find(path);
  if (cached != file_cache_.end()) {
    index = cached->second;
  } else {
    auto text = std::make_shared<std::string>();
    if (const std::string why = read_source_file(path, *text); !why.empty())
      fail(at, "cannot read include file \"" + path + "\": " + why);
    note_own_design(at, path);
    index = static_cast<int>(files_.size());
    SourceFile f;
    f.name = std::make_shared<const std::string>(path);
    f.dir = std::filesystem::path(path).parent_path().string();
    files_.push_back(std::move(f));
    try {
      files_[index].lexed = lex(std::move(text), index, interner_);
    } catch (const LexError& e) {
      Token t;
      t.file = index;
      t.line = e.line;
      t.column = e.column;
      Frame fr{FrameKind::Include, pos_, at};
      frames_.push_back(fr);
      fail(t, e.what());
    }
    file_cache_[path] = index;
  }
  Frame fr{FrameKind::Include, pos_, at};
  fr.scope = true;
  frames_.push_back(fr);
  push_scope();
  ++include_depth_;
  pos_ = {index, 0};
}

void Interpreter::invoke_macro(const Token& name, const std::shared_ptr<const Macro>& m) {
  if (macro_depth_ >= 1000)
    fail(name, "macro '" + ident_name(name) +
                   "' nested more than 1000 calls deep (unbounded recursion?)");
  if (Token t = next(); !t.is(Sym::LParen))
    fail(t, "expected '(' after macro name '" + ident_name(name) + "', found " + describe(t));
  std::unordered_map<int, Value> args;
  std::unordered_map<int, Value*> aliases;
  size_t n = m->params.size();
  for (size_t i = 0; i < n; ++i) {
    Token t = peek();
    bool omitted = t.is(Sym::Comma) || t.is(Sym::RParen);
    if (omitted) {
      if (!m->optional[i])
        fail(t, "macro '" + ident_name(name) + "' expects " + std::to_string(n) +
                    " arguments; argument '" + interner_.name(m->params[i]) + "' is missing");
    } else if (Value* var = t.kind == Tok::Ident ? lookup(t.index) : nullptr;
               var && var->type != ValueType::Macro && ungot_ &&
               (files_[pos_.file].lexed[pos_.index].is(Sym::Comma) ||
                files_[pos_.file].lexed[pos_.index].is(Sym::RParen))) {
      next();  // a bare identifier: passed by reference, as POV-Ray does
      aliases[m->params[i]] = var;
    } else {
      args[m->params[i]] = parse_rvalue();
    }
    if (i + 1 < n) {
      // POV-Ray's commas between arguments are optional; a missing argument is caught above.
      if (Token c = next(); !c.is(Sym::Comma)) unget();
    }
  }
  // Finished with the caller's tokens: take ')' literally so no look-ahead runs body-side code.
  if (!accept_raw(Sym::RParen)) {
    // The last argument may have been a macro call whose #end is still ahead of the ')'.
    Token c = next();
    // POV-Ray accepts a comma after the last argument, when ')' follows it.
    if (c.is(Sym::Comma) && n > 0 && peek().is(Sym::RParen)) c = next();
    if (!c.is(Sym::RParen))
      fail(c, "expected ')' to end the arguments of macro '" + ident_name(name) + "', found " +
                  describe(c));
  }
  Frame fr{FrameKind::Macro, pos_, name, name.index};
  fr.scope = true;
  frames_.push_back(fr);
  push_scope();
  scopes_.back().values = std::move(args);
  scopes_.back().aliases = std::move(aliases);
  ++bindings_generation_;
  ++macro_depth_;
  pos_ = {m->file, m->body_index};
}

}  // namespace strale::sdl
