// media { }: every POV-Ray 3.7 media item (sampling method and its parameters, absorption,
// emission, scattering { }, densities, collect, transforms) into scene::Media. Used in
// interior { } and at the top level (atmospheric media).
#include "sdl/pattern_grammar.h"

namespace strale::sdl {

namespace {

int positive_int(Interpreter& in, const char* what) {
  Token at = in.peek();
  double v = in.parse_float();
  if (!(v >= 1)) in.fail(at, std::string("media: ") + what + " must be at least 1");
  return int(v);
}

// scattering { type, colour [eccentricity e] [extinction x] }
void parse_scattering(Interpreter& in, const Token& kw, scene::Media& m) {
  in.expect_lbrace("scattering");
  Token type_at = in.peek();
  int type = int(in.parse_float());
  if (type < 1 || type > 5)
    in.fail(type_at,
            "scattering type must be 1 (isotropic), 2 (mie haze), 3 (mie murky), "
            "4 (rayleigh) or 5 (henyey-greenstein), not " +
                std::to_string(type));
  m.scattering = static_cast<scene::ScatteringType>(type);
  in.accept(Sym::Comma);
  scene::Color c = in.parse_color();
  m.scattering_color = {c.r, c.g, c.b};
  for (;;) {
    Token t = in.next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) in.fail_unclosed(kw);
    if (t.is(Kw::k_eccentricity)) {
      // POV-Ray refuses it for the types that have no eccentricity.
      if (m.scattering != scene::ScatteringType::Henyey_Greenstein)
        in.fail(t, "eccentricity is only for scattering type 5 (henyey-greenstein)");
      m.eccentricity = in.parse_float();
    } else if (t.is(Kw::k_extinction)) {
      m.extinction = in.parse_float();
    } else {
      in.fail(
          t, "expected eccentricity, extinction or '}' in scattering { }, found " + in.describe(t));
    }
  }
}

}  // namespace

scene::MediaPtr Interpreter::parse_media(const Token& kw) {
  expect_lbrace("media");
  NestGuard guard(*this, kw);
  auto m = std::make_shared<scene::Media>();
  take_value(*this, ValueType::Media, *m);
  m->where = where(kw);
  for (;;) {
    Token t = next();
    if (t.is(Sym::RBrace)) break;
    if (t.kind == Tok::End) fail_unclosed(kw);
    scene::Transform tr;
    if (try_transform(t, tr)) {
      m->transform = m->transform.then(tr);
      for (auto& d : m->density) {
        auto moved = std::make_shared<scene::Density>(*d);
        moved->transform = moved->transform.then(tr);
        d = moved;
      }
      continue;
    }
    if (t.kind != Tok::Keyword) fail(t, "expected a media item, found " + describe(t));
    switch (t.kw()) {
      case Kw::k_method: {
        Token at = peek();
        m->method = int(parse_float());
        if (m->method < 1 || m->method > 3) fail(at, "media: method must be 1, 2 or 3");
        break;
      }
      case Kw::k_intervals:
        m->intervals = positive_int(*this, "intervals");
        break;
      case Kw::k_samples:
        m->samples_min = positive_int(*this, "samples");
        m->samples_max = m->samples_min;
        if (accept(Sym::Comma)) {
          Token at = peek();
          m->samples_max = positive_int(*this, "samples");
          if (m->samples_max < m->samples_min)
            fail(at, "media: the most samples must not be below the fewest");
        }
        break;
      case Kw::k_confidence:
        m->confidence = parse_float();
        break;
      case Kw::k_variance:
        m->variance = parse_float();
        break;
      case Kw::k_ratio:
        m->ratio = parse_float();
        break;
      case Kw::k_jitter:
        m->jitter = parse_float();
        break;
      case Kw::k_aa_level:
        m->aa_level = int(parse_float());
        break;
      case Kw::k_aa_threshold:
        m->aa_threshold = parse_float();
        break;
      case Kw::k_absorption:
        m->absorption = parse_rgb();
        break;
      case Kw::k_emission:
        m->emission = parse_rgb();
        break;
      case Kw::k_scattering:
        parse_scattering(*this, t, *m);
        break;
      case Kw::k_density:
        m->density.push_back(parse_density(t));
        break;
      case Kw::k_collect:
        m->collect = parse_bool_optional();
        break;
      default:
        fail(t, "expected a media item, found " + describe(t));
    }
  }
  return m;
}

}  // namespace strale::sdl
