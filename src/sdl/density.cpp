// density { } inside media: a colour, or a pattern whose value picks a colour (color_map), a
// density (density_map) or one of a list of density { } blocks (checker D1, D2), with the
// pattern modifiers, into scene::Density (POV-Ray 3.7). The pattern itself is the shared
// grammar's (pattern_grammar.cpp).
#include "sdl/pattern_grammar.h"

namespace strale::sdl {

namespace {

using scene::PatternKind;

class DensityParser : public PatternEntries {
 public:
  explicit DensityParser(Interpreter& in) : in_(in), grammar_(in, include_finder(in)) {}

  void body(const Token& open, scene::Density& d, Sym close);
  void density_map(const Token& open, scene::Density& d);

  void clear() override { current_->entries.clear(); }
  void list(PatternKind, int count) override;

 private:
  Interpreter& in_;
  PatternGrammar grammar_;
  scene::Density* current_ = nullptr;
};

void DensityParser::body(const Token& open, scene::Density& d, Sym close) {
  scene::Density* outer = current_;
  current_ = &d;
  take_value(in_, ValueType::Density, d);
  d.where = in_.where(open);
  for (;;) {
    Token t = in_.next();
    if (t.is(close)) break;
    if (t.kind == Tok::End) in_.fail_unclosed(open);
    if (in_.try_transform(t, d.transform)) continue;
    if (t.is(Kw::k_color_map) || t.is(Kw::k_colour_map)) {
      Value v = in_.parse_color_map(t);
      d.color_map.clear();
      for (const auto& [at, c] : v.get<ColorMap>()->entries) d.color_map.push_back({at, c});
      continue;
    }
    if (t.is(Kw::k_density_map)) {
      density_map(t, d);
      continue;
    }
    if (grammar_.pattern(t, d, *this) || grammar_.modifier(t, d)) continue;
    if (is_color_start(in_, t)) {
      in_.unget();
      d.pattern = PatternKind::Solid;
      d.entries.clear();
      d.color = in_.parse_color();
      continue;
    }
    in_.fail(t, "expected a colour, pattern or density modifier, found " + in_.describe(t));
  }
  current_ = outer;
}

// Up to `count` density { } blocks (POV-Ray takes no bare colours here), commas optional.
void DensityParser::list(PatternKind, int count) {
  parse_entry_blocks(in_, Kw::k_density, count, current_->entries,
                     [&](const Token& e) { return in_.parse_density(e); });
}

// density_map { [value density body] ... }. POV-Ray 3.7 refuses a density_map identifier here
// ("Must have at least one entry"), so an identifier is an error as any non-entry is.
void DensityParser::density_map(const Token& open, scene::Density& d) {
  NestGuard guard(in_, open);  // maps nest through their entries' bodies
  parse_map_block(in_, open, "density_map", ValueType::None, d, &scene::Density::density_map, true,
                  [&](const Token& t, scene::DensityMapEntry& e) {
                    auto entry = std::make_shared<scene::Density>();
                    body(t, *entry, Sym::RBracket);
                    e.density = entry;
                  });
}

}  // namespace

scene::DensityPtr Interpreter::parse_density(const Token& kw) {
  expect_lbrace("density");
  NestGuard guard(*this, kw);
  auto d = std::make_shared<scene::Density>();
  DensityParser parser(*this);
  parser.body(kw, *d, Sym::RBrace);
  return d;
}

scene::DensityPtr parse_density_map_value(Interpreter& in, const Token& kw) {
  auto d = std::make_shared<scene::Density>();
  d->where = in.where(kw);
  DensityParser parser(in);
  parser.density_map(kw, *d);
  return d;
}

}  // namespace strale::sdl
