// The pattern grammar shared by pigment, normal, texture and density blocks: a pattern keyword
// with its parameters, the modifiers (turbulence, frequency, wave types, warps, the parameters
// POV-Ray accepts anywhere) and image files, into scene::Pattern. What a pattern's value selects
// (colours, normals, textures, densities) is the element's own business: it is asked through
// PatternEntries.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sdl/interpreter.h"

namespace strale::sdl {

// Finds a file named in the scene (image maps, df3 files): the resolved path or "".
using FindFile = std::function<std::string(const std::string&, int)>;

// The element-specific half of a pattern: its list entries (checker A, B).
class PatternEntries {
 public:
  virtual ~PatternEntries() = default;
  // A new pattern keyword was read: earlier list entries no longer apply.
  virtual void clear() = 0;
  // A list pattern (checker, hexagon, brick, object, ...): up to `count` entries follow.
  virtual void list(scene::PatternKind kind, int count) = 0;
};

class PatternGrammar {
 public:
  PatternGrammar(Interpreter& in, FindFile find) : in_(in), find_(std::move(find)) {}

  // A pattern keyword (t, already read) with its parameters; false: t is not a pattern.
  bool pattern(const Token& t, scene::Pattern& p, PatternEntries& entries);
  // A shared pattern modifier (t, already read); false: not one.
  bool modifier(const Token& t, scene::Pattern& p);
  // image_map, image_pattern, bump_map and material_map { [type] "file" modifiers }; `extra`
  // is offered every item the image grammar does not know (bump_size, texture, ...) and returns
  // whether it took it. `what` names the expected items in the error.
  std::shared_ptr<const scene::ImageMap> image(
      const Token& open, const std::function<bool(const Token&)>& extra = {},
      const char* what = "map_type, interpolate, once, filter, transmit, gamma");

  Interpreter& in() { return in_; }

 private:
  void warp(const Token& open, scene::Pattern& p);
  void fractal_options(scene::PatternParams& q);

  Interpreter& in_;
  FindFile find_;
};

// Whether k starts a colour expression by itself: color, colour and the rgb/srgb family.
bool is_color_keyword(Kw k);
// Whether t begins a colour (a colour keyword, a number, a vector, a numeric identifier).
bool is_color_start(Interpreter& in, const Token& t);
// The pattern a keyword starts, if any.
std::optional<scene::PatternKind> pattern_of(Kw k);
// A file finder on the interpreter's include search.
FindFile include_finder(Interpreter& in);
// pigment.cpp: the body of a pigment (after its '{', up to `close`), for pigment_pattern.
void parse_pigment_body(Interpreter& in, const Token& open, scene::Pigment& p, Sym close);

// A map identifier (pigment_map { PM }): the value's map if the next token names one of
// `type`, read; else null.
const Value* take_map_identifier(Interpreter& in, ValueType type);

// A list pattern's entries (checker A, B): up to `count` blocks of keyword kw, each read by
// parse(kw_token), the commas between them optional; missing ones stay null.
template <class Ptr, class Parse>
void parse_entry_blocks(Interpreter& in, Kw kw, int count, std::vector<Ptr>& entries, Parse parse) {
  entries.assign(count, nullptr);
  for (int i = 0; i < count; ++i) {
    if (i > 0) in.accept(Sym::Comma);
    Token e = in.peek();
    if (!e.is(kw)) break;
    in.next();
    entries[i] = parse(e);
  }
}

// A map block after its keyword `open` (pigment_map, normal_map, slope_map, texture_map,
// density_map) into target.*member: `{ MapIdentifier }` when identifier is a map type and the
// next token names one (POV-Ray takes no entries after it), else `{ [value ...] ... }`. A
// weight may be left out (average's entries, POV-Ray's 1) when weight_optional; read_rest(t, e)
// reads the rest of an entry after the value and its optional comma, up to and with the ']'
// (t: the entry's '[').
template <class Element, class Entry, class ReadRest>
void parse_map_block(Interpreter& in, const Token& open, const char* keyword, ValueType identifier,
                     Element& target, std::vector<Entry> Element::*member, bool weight_optional,
                     ReadRest read_rest) {
  in.expect_lbrace(keyword);
  std::vector<Entry>& map = target.*member;
  map.clear();
  if (identifier != ValueType::None) {
    if (const Value* m = take_map_identifier(in, identifier)) {
      map = m->get<Element>().get()->*member;
      in.expect_rbrace(open);
      return;
    }
  }
  std::string entry_name = keyword;  // "pigment_map" -> "pigment map" in the errors
  std::replace(entry_name.begin(), entry_name.end(), '_', ' ');
  for (;;) {
    Token t = in.next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) in.fail_unclosed(open);
    if (!t.is(Sym::LBracket))
      in.fail(t, "expected '[' to start a " + entry_name + " entry, found " + in.describe(t));
    Entry e;
    e.value = weight_optional && !in.starts_float(in.peek()) ? 1.0 : in.parse_float();
    in.accept(Sym::Comma);
    read_rest(t, e);
    map.push_back(e);
  }
}

// The map values of #declare (each a Pigment, Normal, Texture or Density holding only that map).
scene::PigmentPtr parse_pigment_map_value(Interpreter& in, const Token& kw);  // pigment.cpp
scene::NormalPtr parse_normal_map_value(Interpreter& in, const Token& kw);    // normal.cpp
scene::TexturePtr parse_texture_map_value(Interpreter& in, const Token& kw);  // texture.cpp
scene::DensityPtr parse_density_map_value(Interpreter& in, const Token& kw);  // density.cpp
// texture { } texture { } ...: one texture, layered when more than one follow (texture.cpp).
// `first` is the first texture keyword, already read.
scene::TexturePtr parse_texture_layers(Interpreter& in, const Token& first);
// base with top layered over it (base null: top); a patterned texture takes no layers, as in
// POV-Ray. Notes the layering as not drawn yet at `at`.
scene::TexturePtr layer_textures(Interpreter& in, const Token& at, const scene::TexturePtr& base,
                                 const scene::TexturePtr& top);
// Whether a texture has a pattern (texture { checker ... }, texture_map, material_map, tiles).
inline bool is_patterned(const scene::Texture& t) {
  return t.pattern != nullptr;
}

// An identifier of `type` (or an array element of it) next: copies its value into target and
// returns true; an array element of another type is an error.
template <class T>
bool take_value(Interpreter& in, ValueType type, T& target) {
  Token t = in.peek();
  if (t.kind != Tok::Ident) return false;
  Value* v = in.lookup(t.index);
  if (!v) return false;
  if (v->type == ValueType::Array) {
    const auto& elements = v->get<ArrayValue>()->elements;
    auto first = std::find_if(elements.begin(), elements.end(),
                              [](const Value& e) { return e.type != ValueType::None; });
    if (first != elements.end() && first->type != type) return false;
    in.next();
    Value* e = in.index_array(v, t, false);
    if (e->type != type)
      in.fail(t, "element of '" + in.ident_name(t) + "' is a " + value_type_name(e->type) +
                     ", not a " + value_type_name(type));
    target = *e->get<T>();
    return true;
  }
  if (v->type != type) return false;
  in.next();
  target = *v->get<T>();
  return true;
}

}  // namespace strale::sdl
