// translate, rotate, scale, matrix and transform { } as they appear in every block.
#include "sdl/interpreter.h"

namespace strale::sdl {

bool Interpreter::try_transform(const Token& t, scene::Transform& out) {
  if (t.kind == Tok::Keyword) {
    switch (t.kw()) {
      case Kw::k_translate:
      case Kw::k_rotate:
      case Kw::k_scale:
      case Kw::k_matrix:
      case Kw::k_transform:
        parse_transform_item(t, out);
        return true;
      default:
        break;
    }
  }
  return false;
}

// Parses the item after its keyword t and composes it after out ("out, then item").
void Interpreter::parse_transform_item(const Token& t, scene::Transform& out) {
  scene::Transform item;
  switch (t.kw()) {
    case Kw::k_translate:
      item = scene::Transform::translate(parse_vector());
      break;
    case Kw::k_rotate:
      item = scene::Transform::rotate(parse_vector());
      break;
    case Kw::k_scale: {
      scene::Vec3 s = parse_vector();
      // POV-Ray replaces a zero scale factor by 1 with a warning rather than fail.
      for (int i = 0; i < 3; ++i)
        if (s[i] == 0) {
          warn(t, "scale by 0 changed to 1");
          s[i] = 1;
        }
      item = scene::Transform::scale(s);
      break;
    }
    case Kw::k_matrix: {
      Token open = next();
      if (!open.is(Sym::Less))
        fail(open, "expected '<' and 12 numbers after 'matrix', found " + describe(open));
      double m[12];
      for (int i = 0; i < 12; ++i) {
        if (i) expect(Sym::Comma, "between the 12 numbers of matrix");
        m[i] = parse_vector_component();
      }
      expect(Sym::Greater, "after the 12 numbers of matrix");
      math::Matrix4 mm = math::Matrix4::identity();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 3; ++c) mm.m[r][c] = m[r * 3 + c];
      if (!scene::Transform::from_matrix(mm, item)) fail(open, "the matrix is singular");
      break;
    }
    case Kw::k_transform: {
      Token n = peek();
      if (n.is(Sym::LBrace)) {
        item = parse_transform_block();
      } else if (n.kind == Tok::Ident) {
        next();
        Value* v = lookup(n.index);
        if (!v) fail(n, "undeclared identifier '" + ident_name(n) + "'");
        if (v->type != ValueType::Transform)
          fail(n, "'" + ident_name(n) + "' is a " + value_type_name(v->type) + ", not a transform");
        item = *v->get<scene::Transform>();
      } else {
        fail(n, "expected a transform identifier or '{' after 'transform', found " + describe(n));
      }
      break;
    }
    default:
      fail(t, "not a transformation");
  }
  out = out.then(item);
}

scene::Transform Interpreter::parse_transform_block() {
  Token open = next();
  if (!open.is(Sym::LBrace)) fail(open, "expected '{' after 'transform', found " + describe(open));
  NestGuard guard(*this, open);
  scene::Transform out;
  for (;;) {
    Token t = next();
    if (t.is(Sym::RBrace)) return out;
    if (t.kind == Tok::Ident) {
      Value* v = lookup(t.index);
      if (v && v->type == ValueType::Transform) {
        out = out.then(*v->get<scene::Transform>());
        continue;
      }
    }
    if (t.is(Kw::k_inverse)) {
      out = out.inverse();
      continue;
    }
    if (try_transform(t, out)) continue;
    if (t.kind == Tok::End) fail_unclosed(open);
    fail(t, "expected a transformation in transform { }, found " + describe(t));
  }
}

}  // namespace strale::sdl
