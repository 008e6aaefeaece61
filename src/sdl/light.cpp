// light_source: point, spot, cylinder and parallel lights, area lights, and their transforms.
#include "sdl/finite_check.h"
#include "sdl/interpreter.h"
#include "sdl/pattern_grammar.h"
#include "sdl/photons.h"

namespace strale::sdl {

Value Interpreter::parse_light(const Token& kw) {
  expect_lbrace("light_source");
  NestGuard guard(*this, kw);
  scene::Light l;
  Token t = peek();
  if (t.kind == Tok::Ident) {
    Value* v = lookup(t.index);
    if (v && v->type == ValueType::Light) {
      next();
      return parse_light_mods(kw, *v->get<scene::Light>());
    }
  }
  l.where = where(kw);
  l.location = parse_vector();
  accept(Sym::Comma);
  l.color = parse_color();
  return parse_light_mods(kw, l);
}

Value Interpreter::parse_light_mods(const Token& kw, scene::Light l) {
  for (;;) {
    Token t = next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) fail_unclosed(kw);
    scene::Transform tr;
    if (try_transform(t, tr)) {
      l.location = tr.point(l.location);
      l.point_at = tr.point(l.point_at);
      l.axis1 = tr.vector(l.axis1);
      l.axis2 = tr.vector(l.axis2);
      continue;
    }
    if (t.kind != Tok::Keyword) fail(t, "expected a light source item, found " + describe(t));
    if (is_color_keyword(t.kw())) {  // a new colour, any colour form
      unget();
      l.color = parse_color();
      continue;
    }
    switch (t.kw()) {
      case Kw::k_spotlight:
        l.kind = scene::LightKind::Spot;
        break;
      case Kw::k_cylinder:
        l.kind = scene::LightKind::Cylinder;
        break;
      case Kw::k_parallel:
        l.kind = scene::LightKind::Parallel;
        break;
      case Kw::k_point_at:
        l.point_at = parse_vector();
        break;
      case Kw::k_radius:
        l.radius = parse_float();
        break;
      case Kw::k_falloff:
        l.falloff = parse_float();
        break;
      case Kw::k_tightness:
        l.tightness = parse_float();
        break;
      case Kw::k_area_light:
        l.area = true;
        l.axis1 = parse_vector();
        accept(Sym::Comma);
        l.axis2 = parse_vector();
        l.size1 = static_cast<int>(parse_float_after_comma());
        l.size2 = static_cast<int>(parse_float_after_comma());
        break;
      case Kw::k_adaptive:
        l.adaptive = static_cast<int>(parse_float());
        break;
      case Kw::k_jitter:
        l.jitter = parse_bool_optional();
        break;
      case Kw::k_circular:
        l.circular = parse_bool_optional();
        break;
      case Kw::k_orient:
        l.orient = parse_bool_optional();
        break;
      case Kw::k_fade_distance:
        l.fade_distance = parse_float();
        break;
      case Kw::k_fade_power:
        l.fade_power = parse_float();
        break;
      case Kw::k_media_interaction:
        l.media_interaction = parse_bool_optional();
        break;
      case Kw::k_media_attenuation:
        l.media_attenuation = parse_bool_optional();
        break;
      case Kw::k_area_illumination:
        l.area_illumination = parse_bool_optional();
        break;
      case Kw::k_shadowless:
        l.shadowless = true;
        break;
      case Kw::k_looks_like: {
        expect_lbrace("looks_like");
        Token o = next();
        Value* id = o.kind == Tok::Ident ? lookup(o.index) : nullptr;
        if (id && id->type == ValueType::Object) {
          l.looks_like = id->get<scene::Object>();
        } else if (is_object_start(o)) {
          Value v = parse_object(o);
          if (v.type != ValueType::Object) fail(o, "looks_like needs an object, not a light");
          l.looks_like = v.get<scene::Object>();
        } else {
          fail(o, "expected an object in looks_like { }, found " + describe(o));
        }
        expect_rbrace(t);
        break;
      }
      case Kw::k_photons:
        l.photons = parse_light_photons(*this, t, l.photons.get());
        note_unsupported(t, "light_source photons");
        break;
      case Kw::k_projected_through: {  // projected_through { object }, or an identifier
        expect_lbrace("projected_through");
        Token o = next();
        Value* id = o.kind == Tok::Ident ? lookup(o.index) : nullptr;
        if (id && id->type == ValueType::Object) {
          l.projected_through = id->get<scene::Object>();
        } else if (is_object_start(o) && !o.is(Kw::k_light_source)) {
          Value v = parse_object(o);
          if (v.type != ValueType::Object)
            fail(o, "projected_through needs an object, not a light");
          l.projected_through = v.get<scene::Object>();
        } else {
          fail(o, "expected an object in projected_through { }, found " + describe(o));
        }
        expect_rbrace(t);
        note_unsupported(t, "light_source projected_through");
        break;
      }
      default:
        fail(t, "expected a light source item, found " + describe(t));
    }
  }
  if (auto part = non_finite_part(l)) {
    // Left in place but dark, so that it lights nothing rather than every pixel with nan.
    warn(kw, "this light_source has a " + *part +
                 " that is not a finite number (nan or inf); it is left out of the scene");
    scene::Light dark;
    dark.color = {0, 0, 0};
    dark.where = l.where;
    l = dark;
  }
  return Value::of(ValueType::Light, std::make_shared<const scene::Light>(l));
}

}  // namespace strale::sdl
