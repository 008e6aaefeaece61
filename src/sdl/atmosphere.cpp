// fog { }, rainbow { } and sky_sphere { } with POV-Ray 3.7's items, kept whole in the scene.
#include "sdl/interpreter.h"
#include "sdl/pattern_grammar.h"

namespace strale::sdl {

namespace {

// A colour item inside a block: a colour keyword or a colour identifier.
bool starts_color(Interpreter& in, const Token& t) {
  if (t.kind == Tok::Ident) {
    Value* v = in.lookup(t.index);
    return v && v->type == ValueType::Color;
  }
  return t.kind == Tok::Keyword && is_color_keyword(t.kw());
}

int parse_int(Interpreter& in) {
  return static_cast<int>(in.parse_float());
}

}  // namespace

std::shared_ptr<const scene::Fog> Interpreter::parse_fog(const Token& kw) {
  expect_lbrace("fog");
  NestGuard guard(*this, kw);
  auto f = std::make_shared<scene::Fog>();
  take_value(*this, ValueType::Fog, *f);  // BLOCK { Ident ...: a copy, then changed
  f->where = where(kw);
  for (;;) {
    Token t = next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) fail_unclosed(kw);
    scene::Transform tr;
    if (try_transform(t, tr)) {  // turns the up vector written so far, and the turbulence
      f->up = tr.vector(f->up);
      f->transform = f->transform.then(tr);
      continue;
    }
    if (starts_color(*this, t)) {
      unget();
      f->color = parse_color();
      continue;
    }
    if (starts_float(t)) {  // the old form: the distance without its keyword
      unget();
      f->distance = parse_float();
      warn(t, "should use the distance keyword in fog { }");
      continue;
    }
    if (t.kind != Tok::Keyword) fail(t, "expected a fog item, found " + describe(t));
    switch (t.kw()) {
      case Kw::k_fog_type: {
        Token at = peek();
        f->fog_type = parse_int(*this);
        if (f->fog_type < 1 || f->fog_type > 2)
          warn(at, "unknown fog type " + std::to_string(f->fog_type) + " (drawn as 1)");
        break;
      }
      case Kw::k_distance:
        f->distance = parse_float();
        break;
      case Kw::k_turbulence:
        f->turbulence = parse_vector();
        break;
      case Kw::k_turb_depth:
        f->turb_depth = parse_float();
        break;
      case Kw::k_octaves:
        f->octaves = parse_int(*this);
        break;
      case Kw::k_omega:
        f->omega = parse_float();
        break;
      case Kw::k_lambda:
        f->lambda = parse_float();
        break;
      case Kw::k_fog_offset:
        f->fog_offset = parse_float();
        break;
      case Kw::k_fog_alt:
        f->fog_alt = parse_float();
        break;
      case Kw::k_up: {
        Token at = peek();
        f->up = parse_vector();
        if (math::length(f->up) == 0) fail(at, "the fog's up vector is a zero vector");
        break;
      }
      default:
        fail(t, "expected a fog item, found " + describe(t));
    }
  }
  return f;
}

std::shared_ptr<const scene::Rainbow> Interpreter::parse_rainbow(const Token& kw) {
  expect_lbrace("rainbow");
  NestGuard guard(*this, kw);
  auto r = std::make_shared<scene::Rainbow>();
  take_value(*this, ValueType::Rainbow, *r);  // BLOCK { Ident ...: a copy, then changed
  r->where = where(kw);
  Token angles = kw;  // the last arc_angle or falloff_angle: their mismatch is shown there
  for (;;) {
    Token t = next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) fail_unclosed(kw);
    if (t.kind != Tok::Keyword) fail(t, "expected a rainbow item, found " + describe(t));
    switch (t.kw()) {
      case Kw::k_direction:
        r->direction = parse_vector();
        break;
      case Kw::k_angle:
        r->angle = parse_float();
        break;
      case Kw::k_width:
        r->width = parse_float();
        break;
      case Kw::k_distance:
        r->distance = parse_float();
        break;
      case Kw::k_jitter:
        r->jitter = parse_float();
        break;
      case Kw::k_up:
        r->up = parse_vector();
        break;
      case Kw::k_arc_angle:
        angles = t;
        r->arc_angle = parse_float();
        break;
      case Kw::k_falloff_angle:
        angles = t;
        r->falloff_angle = parse_float();
        break;
      case Kw::k_color_map:
      case Kw::k_colour_map: {
        Value m = parse_color_map(t);
        r->color_map.clear();
        for (const auto& [value, color] : m.get<ColorMap>()->entries)
          r->color_map.push_back({value, color});
        break;
      }
      default:
        fail(t, "expected a rainbow item, found " + describe(t));
    }
  }
  if (r->arc_angle < r->falloff_angle)
    fail(angles, "the rainbow's arc_angle is smaller than its falloff_angle");
  return r;
}

std::shared_ptr<const scene::SkySphere> Interpreter::parse_sky_sphere(const Token& kw) {
  expect_lbrace("sky_sphere");
  NestGuard guard(*this, kw);
  auto s = std::make_shared<scene::SkySphere>();
  take_value(*this, ValueType::SkySphere, *s);  // BLOCK { Ident ...: a copy, then changed
  s->where = where(kw);
  for (;;) {
    Token t = next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) fail_unclosed(kw);
    scene::Transform tr;
    if (try_transform(t, tr)) {
      s->transform = s->transform.then(tr);
      continue;
    }
    if (t.is(Kw::k_pigment)) {
      s->pigments.push_back(parse_pigment(t));
      continue;
    }
    if (t.is(Kw::k_emission)) {
      s->emission = parse_color();
      continue;
    }
    fail(t, "expected a sky_sphere item (pigment, emission or a transform), found " + describe(t));
  }
  if (s->pigments.empty()) fail(kw, "a sky_sphere needs at least one pigment");
  return s;
}

}  // namespace strale::sdl
