// photons { } in global_settings, objects and light sources, with POV-Ray 3.7's items. Kept in
// the scene for a photon pass to come; the place of each use is recorded as not drawn.
#include "sdl/photons.h"

#include "sdl/interpreter.h"

namespace strale::sdl {

namespace {

int parse_int(Interpreter& in) {
  return static_cast<int>(in.parse_float());
}

// A boolean POV-Ray requires here (`refraction on`), so a missing one is an error.
bool parse_bool(Interpreter& in) {
  return in.parse_float() != 0;
}

[[noreturn]] void bad_item(Interpreter& in, const Token& t, const char* where) {
  in.fail(t, std::string("expected a photons item of ") + where + ", found " + in.describe(t));
}

// The braces of a photons block after its keyword kw: item(k) reads the item keyword k starts and
// returns whether it is one of `where`'s.
template <class Item>
void parse_items(Interpreter& in, const Token& kw, const char* where, Item item) {
  in.expect_lbrace("photons");
  for (;;) {
    Token t = in.next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) in.fail_unclosed(kw);
    if (t.kind != Tok::Keyword || !item(t.kw())) bad_item(in, t, where);
  }
}

}  // namespace

std::shared_ptr<const scene::PhotonSettings> parse_global_photons(Interpreter& in,
                                                                  const Token& kw) {
  auto p = std::make_shared<scene::PhotonSettings>();
  p->where = in.where(kw);
  parse_items(in, kw, "global_settings", [&](Kw k) {
    switch (k) {
      case Kw::k_spacing:  // spacing and count: the last one written decides
        p->spacing = in.parse_float();
        p->count = 0;
        break;
      case Kw::k_count:
        p->count = parse_int(in);
        p->spacing = 0;
        break;
      case Kw::k_gather:
        p->gather_min = parse_int(in);
        p->gather_max = static_cast<int>(in.parse_float_after_comma());
        break;
      case Kw::k_media:
        p->media_max_steps = parse_int(in);
        if (in.accept(Sym::Comma)) p->media_factor = in.parse_float();
        break;
      case Kw::k_jitter:
        p->jitter = in.parse_float();
        break;
      case Kw::k_max_trace_level:
        p->max_trace_level = parse_int(in);
        break;
      case Kw::k_adc_bailout:
        p->adc_bailout = in.parse_float();
        break;
      case Kw::k_autostop:
        p->autostop = in.parse_float();
        break;
      case Kw::k_expand_thresholds:
        p->expand_increase = in.parse_float();
        p->expand_min = static_cast<int>(in.parse_float_after_comma());
        break;
      case Kw::k_radius:  // up to four numbers, each after a comma
        p->radius = in.parse_float();
        if (in.accept(Sym::Comma)) p->radius_multiplier = in.parse_float();
        if (in.accept(Sym::Comma)) p->media_radius = in.parse_float();
        if (in.accept(Sym::Comma)) p->media_radius_multiplier = in.parse_float();
        break;
      case Kw::k_load_file:
        p->load_file = in.parse_string();
        break;
      case Kw::k_save_file:
        p->save_file = in.parse_string();
        break;
      default:
        return false;
    }
    return true;
  });
  return p;
}

std::shared_ptr<const scene::ObjectPhotons> parse_object_photons(Interpreter& in, const Token& kw,
                                                                 const scene::ObjectPhotons* base) {
  auto p = base ? std::make_shared<scene::ObjectPhotons>(*base)
                : std::make_shared<scene::ObjectPhotons>();
  p->where = in.where(kw);
  parse_items(in, kw, "an object", [&](Kw k) {
    switch (k) {
      case Kw::k_target:
        p->target = true;
        p->spacing_multiplier = in.parse_float_optional(1.0);
        break;
      case Kw::k_refraction:
        p->refraction = parse_bool(in);
        break;
      case Kw::k_reflection:
        p->reflection = parse_bool(in);
        break;
      case Kw::k_collect:
        p->collect = parse_bool(in);
        break;
      case Kw::k_pass_through:
        p->pass_through = in.parse_bool_optional();
        break;
      default:
        return false;
    }
    return true;
  });
  return p;
}

std::shared_ptr<const scene::LightPhotons> parse_light_photons(Interpreter& in, const Token& kw,
                                                               const scene::LightPhotons* base) {
  auto p =
      base ? std::make_shared<scene::LightPhotons>(*base) : std::make_shared<scene::LightPhotons>();
  p->where = in.where(kw);
  parse_items(in, kw, "a light source", [&](Kw k) {
    switch (k) {
      case Kw::k_refraction:
        p->refraction = parse_bool(in);
        break;
      case Kw::k_reflection:
        p->reflection = parse_bool(in);
        break;
      case Kw::k_area_light:
        p->area_light = in.parse_bool_optional();
        break;
      default:
        return false;
    }
    return true;
  });
  return p;
}

}  // namespace strale::sdl
