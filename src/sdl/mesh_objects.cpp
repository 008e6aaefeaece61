// POV-Ray 3.7's mesh and mesh2, and Strale's nurbs_surface, subdivision_surface and mesh_file
// objects (docs/scene-objects.md). The words inside Strale's blocks (degree, knots_u, levels, ...)
// and mesh_file are matched by name, not reserved, so scenes that use them as identifiers keep
// working.
#include <cmath>

#include "sdl/interpreter.h"

namespace strale::sdl {

namespace {

int whole(Interpreter& in, const Token& at, double v, const char* what, double lo = 0,
          double hi = 1e9) {
  if (!(v >= lo && v <= hi) || v != std::floor(v))
    in.fail(at, std::string(what) + " must be a whole number from " +
                    std::to_string(static_cast<long long>(lo)) + " to " +
                    std::to_string(static_cast<long long>(hi)) + ", found " + std::to_string(v));
  return static_cast<int>(v);
}

}  // namespace

// The count that opens every mesh2 list, then that many items read by `item`.
template <class F>
static void counted_list(Interpreter& in, const char* what, F&& item) {
  in.expect_lbrace(what);
  Token at = in.peek();
  int n = whole(in, at, in.parse_float(), (std::string(what) + " count").c_str());
  for (int i = 0; i < n; ++i) {
    in.accept(Sym::Comma);
    Token t = in.peek();
    if (t.is(Sym::RBrace))
      in.fail(t, std::string(what) + ": " + std::to_string(n) + " items announced, " +
                     std::to_string(i) + " given");
    item(i);
  }
  in.accept(Sym::Comma);
  Token close = in.next();
  if (!close.is(Sym::RBrace))
    in.fail(close, std::string(what) + ": more items than the count " + std::to_string(n) +
                       " (or a missing '}'), found " + in.describe(close));
}

static std::array<int, 3> index_triple(Interpreter& in, const char* what) {
  Token at = in.peek();
  scene::Vec3 v = in.parse_vector();
  return {whole(in, at, v.x, what, 0), whole(in, at, v.y, what, 0), whole(in, at, v.z, what, 0)};
}

bool Interpreter::parse_mesh_object(const Token& kw, scene::Object& o) {
  auto name_is = [&](const Token& t, const char* w) {
    return t.kind == Tok::Ident && ident_name(t) == w;
  };
  if (kw.is(Kw::k_mesh) || kw.is(Kw::k_mesh2)) {
    // mesh { MeshId modifiers } and mesh2 { MeshId ... }: a copy, as POV-Ray takes it.
    Token first = peek();
    Value* v = first.kind == Tok::Ident ? lookup(first.index) : nullptr;
    if (v && v->type == ValueType::Object &&
        std::holds_alternative<scene::Mesh>(v->get<scene::Object>()->shape)) {
      next();
      scene::SourceLocation here = o.where;
      o = *v->get<scene::Object>();
      o.where = here;
      return true;
    }
  }
  if (kw.is(Kw::k_mesh)) {
    // mesh { triangle { a, b, c [uv_vectors ..] [texture { T }] } smooth_triangle { .. } ... }
    scene::Mesh m;
    for (;;) {
      Token t = next();
      bool smooth = t.is(Kw::k_smooth_triangle);
      if (!smooth && !t.is(Kw::k_triangle)) {
        if (t.is(Kw::k_inside_vector)) {
          m.inside_vector = parse_vector();
          continue;
        }
        if (t.is(Kw::k_hierarchy)) {
          parse_bool_optional();
          continue;
        }
        unget();
        break;
      }
      expect_lbrace(smooth ? "smooth_triangle" : "triangle");
      int base = static_cast<int>(m.vertices.size());
      for (int k = 0; k < 3; ++k) {
        if (k) accept(Sym::Comma);
        m.vertices.push_back(parse_vector());
        if (smooth) {
          accept(Sym::Comma);
          m.normals.push_back(parse_vector());
        }
      }
      m.faces.push_back({base, base + 1, base + 2});
      m.normal_indices.push_back(smooth ? std::array<int, 3>{base, base + 1, base + 2}
                                        : std::array<int, 3>{-1, -1, -1});
      if (!smooth) m.normals.resize(m.vertices.size());  // keeps normal and vertex numbers equal
      std::array<int, 3> uv{-1, -1, -1};
      int tex = -1;
      for (;;) {
        Token u = next();
        if (u.is(Sym::RBrace)) break;
        if (u.is(Kw::k_uv_vectors)) {
          int b = static_cast<int>(m.uvs.size());
          for (int k = 0; k < 3; ++k) {
            if (k) accept(Sym::Comma);
            m.uvs.push_back(parse_vector2());
          }
          uv = {b, b + 1, b + 2};
        } else if (u.is(Kw::k_texture)) {
          m.textures.push_back(parse_texture(u));
          tex = static_cast<int>(m.textures.size()) - 1;
        } else if (u.is(Kw::k_texture_list)) {
          not_supported(u, "texture_list in a mesh triangle (per-vertex textures)");
        } else {
          fail(u, std::string("expected uv_vectors, texture or '}' in a mesh ") +
                      (smooth ? "smooth_triangle" : "triangle") + ", found " + describe(u));
        }
      }
      m.uv_indices.push_back(uv);
      m.texture_indices.push_back({tex, -1, -1});
    }
    if (m.faces.empty()) fail(kw, "a mesh needs at least one triangle");
    bool any_uv = false, any_tex = false;
    for (auto& u : m.uv_indices) any_uv = any_uv || u[0] >= 0;
    for (auto& t : m.texture_indices) any_tex = any_tex || t[0] >= 0;
    if (!any_uv) m.uv_indices.clear();
    if (!any_tex) m.texture_indices.clear();
    o.shape = std::move(m);
    return true;
  }
  if (kw.is(Kw::k_mesh2)) {
    scene::Mesh m;
    bool have_faces = false;
    for (;;) {
      Token t = next();
      if (t.is(Kw::k_vertex_vectors)) {
        counted_list(*this, "vertex_vectors", [&](int) { m.vertices.push_back(parse_vector()); });
      } else if (t.is(Kw::k_normal_vectors)) {
        counted_list(*this, "normal_vectors", [&](int) { m.normals.push_back(parse_vector()); });
      } else if (t.is(Kw::k_uv_vectors)) {
        counted_list(*this, "uv_vectors", [&](int) { m.uvs.push_back(parse_vector2()); });
      } else if (t.is(Kw::k_texture_list)) {
        counted_list(*this, "texture_list", [&](int) {
          Token tt = next();
          if (!tt.is(Kw::k_texture))
            fail(tt, "expected texture { } in texture_list, found " + describe(tt));
          m.textures.push_back(parse_texture(tt));
        });
      } else if (t.is(Kw::k_face_indices)) {
        have_faces = true;
        counted_list(*this, "face_indices", [&](int) {
          m.faces.push_back(index_triple(*this, "face index"));
          if (m.textures.empty()) return;
          // <a, b, c>, t [, t2, t3]: texture_list indices.
          std::array<int, 3> tex{-1, -1, -1};
          for (int k = 0; k < 3; ++k) {
            if (!accept(Sym::Comma)) break;
            Token nt = peek();
            if (nt.is(Sym::Less) || nt.is(Sym::RBrace)) break;  // the next face
            tex[k] = whole(*this, nt, parse_float(), "texture index", 0);
          }
          if (tex[1] >= 0) note_unsupported(t, "per-vertex mesh2 textures (the first is used)");
          m.texture_indices.push_back(tex);
        });
      } else if (t.is(Kw::k_normal_indices)) {
        counted_list(*this, "normal_indices",
                     [&](int) { m.normal_indices.push_back(index_triple(*this, "normal index")); });
      } else if (t.is(Kw::k_uv_indices)) {
        counted_list(*this, "uv_indices",
                     [&](int) { m.uv_indices.push_back(index_triple(*this, "uv index")); });
      } else if (t.is(Kw::k_inside_vector)) {
        m.inside_vector = parse_vector();
      } else {
        unget();
        break;
      }
    }
    if (!have_faces) fail(kw, "mesh2 needs face_indices");
    if (m.vertices.empty()) fail(kw, "mesh2 needs vertex_vectors");
    if (!m.texture_indices.empty() && m.texture_indices.size() != m.faces.size())
      m.texture_indices.resize(m.faces.size(), {-1, -1, -1});
    o.shape = std::move(m);
    return true;
  }
  if (kw.is(Kw::k_nurbs_surface)) {
    scene::NurbsSurface s;
    std::vector<scene::Vec3> pts;
    std::vector<double> weights;
    auto float_list = [&](const Token& open, std::vector<double>& out) {
      expect_lbrace(ident_name(open));
      for (;;) {
        accept(Sym::Comma);
        if (accept(Sym::RBrace)) return;
        out.push_back(parse_float());
      }
    };
    bool have_degree = false;
    for (;;) {
      Token t = next();
      if (name_is(t, "degree")) {
        Token at = peek();
        s.degree_u = whole(*this, at, parse_float(), "degree", 1, 31);
        accept(Sym::Comma);
        at = peek();
        s.degree_v = whole(*this, at, parse_float(), "degree", 1, 31);
        have_degree = true;
      } else if (name_is(t, "knots_u")) {
        float_list(t, s.knots_u);
      } else if (name_is(t, "knots_v")) {
        float_list(t, s.knots_v);
      } else if (name_is(t, "control_points")) {
        expect_lbrace("control_points");
        Token at = peek();
        s.count_u = whole(*this, at, parse_float(), "control_points count_u", 1, 1e6);
        accept(Sym::Comma);
        at = peek();
        s.count_v = whole(*this, at, parse_float(), "control_points count_v", 1, 1e6);
        for (;;) {
          accept(Sym::Comma);
          if (accept(Sym::RBrace)) break;
          pts.push_back(parse_vector());
        }
        if (pts.size() != static_cast<size_t>(s.count_u) * s.count_v)
          fail(t, "control_points: " + std::to_string(s.count_u) + " x " +
                      std::to_string(s.count_v) + " points announced, " +
                      std::to_string(pts.size()) + " given");
      } else if (name_is(t, "weights")) {
        float_list(t, weights);
      } else if (name_is(t, "trim")) {
        // trim { <u, v>, <u, v>, ... }: a closed polyline in the surface's parameters.
        expect_lbrace("trim");
        std::vector<scene::Vec2> loop;
        for (;;) {
          accept(Sym::Comma);
          if (accept(Sym::RBrace)) break;
          loop.push_back(parse_vector2());
        }
        if (loop.size() < 3) fail(t, "a trim loop needs at least 3 points");
        s.trims.push_back(std::move(loop));
      } else if (t.is(Kw::k_tolerance)) {
        Token at = peek();
        s.tolerance = parse_float();
        if (!(s.tolerance > 0)) fail(at, "tolerance must be > 0");
      } else {
        unget();
        break;
      }
    }
    if (!have_degree) fail(kw, "nurbs_surface needs 'degree DU, DV'");
    if (pts.empty()) fail(kw, "nurbs_surface needs control_points { NU, NV, <P>... }");
    if (!weights.empty() && weights.size() != pts.size())
      fail(kw, "nurbs_surface: " + std::to_string(weights.size()) + " weights for " +
                   std::to_string(pts.size()) + " control points");
    for (size_t i = 0; i < pts.size(); ++i) {
      double w = weights.empty() ? 1.0 : weights[i];
      if (!(w > 0)) fail(kw, "nurbs_surface: weight " + std::to_string(i) + " is not > 0");
      s.points.push_back({pts[i].x * w, pts[i].y * w, pts[i].z * w, w});
    }
    o.shape = std::move(s);
    return true;
  }
  if (kw.is(Kw::k_subdivision_surface)) {
    scene::SubdivisionSurface s;
    for (;;) {
      Token t = next();
      if (t.is(Kw::k_vertex_vectors)) {
        counted_list(*this, "vertex_vectors", [&](int) { s.points.push_back(parse_vector()); });
      } else if (name_is(t, "faces")) {
        // faces { M, n, i_1 .. i_n, n, ... }
        counted_list(*this, "faces", [&](int) {
          Token at = peek();
          int n = whole(*this, at, parse_float(), "face size", 3, 1e6);
          std::vector<int> f;
          for (int k = 0; k < n; ++k) {
            accept(Sym::Comma);
            at = peek();
            f.push_back(whole(*this, at, parse_float(), "face vertex index", 0));
          }
          s.faces.push_back(std::move(f));
        });
      } else if (name_is(t, "mesh_file")) {
        std::string name = parse_string();
        std::string path = find_include(name, t.file);
        s.mesh_file = path.empty() ? name : path;
      } else if (name_is(t, "scheme")) {
        Token v = next();
        if (name_is(v, "catmull_clark"))
          s.scheme = scene::SubdivisionScheme::CatmullClark;
        else if (name_is(v, "loop"))
          s.scheme = scene::SubdivisionScheme::Loop;
        else
          fail(v, "expected catmull_clark or loop after scheme, found " + describe(v));
      } else if (name_is(t, "levels")) {
        Token at = peek();
        s.levels = whole(*this, at, parse_float(), "levels", 0, 8);
      } else if (name_is(t, "max_edge")) {
        Token at = peek();
        s.max_edge_length = parse_float();
        if (!(s.max_edge_length > 0)) fail(at, "max_edge must be > 0");
      } else if (name_is(t, "crease")) {
        // crease { a, b, sharpness }: the control edge joining vertices a and b.
        expect_lbrace("crease");
        scene::SubdivisionCrease c;
        Token at = peek();
        c.a = whole(*this, at, parse_float(), "crease vertex", 0);
        accept(Sym::Comma);
        at = peek();
        c.b = whole(*this, at, parse_float(), "crease vertex", 0);
        accept(Sym::Comma);
        at = peek();
        c.sharpness = parse_float();
        if (!(c.sharpness >= 0)) fail(at, "crease sharpness must be >= 0");
        expect_rbrace(t);
        s.creases.push_back(c);
      } else if (name_is(t, "limit")) {
        s.limit = parse_bool_optional();
      } else {
        unget();
        break;
      }
    }
    if (s.mesh_file.empty() && (s.points.empty() || s.faces.empty()))
      fail(kw, "subdivision_surface needs vertex_vectors and faces, or mesh_file");
    o.shape = std::move(s);
    return true;
  }
  return false;
}

// mesh_file { "file" modifiers }: not a reserved word, because POV-Ray scenes use mesh_file as an
// identifier (POV-Ray's own meshcam_stereo_demo.pov does); once declared, the name is theirs.
bool Interpreter::is_mesh_file_start(const Token& t) {
  return t.kind == Tok::Ident && ident_name(t) == "mesh_file" && !lookup(t.index);
}

Value Interpreter::parse_mesh_file_object(const Token& name) {
  expect_lbrace("mesh_file");
  NestGuard guard(*this, name);
  auto o = std::make_shared<scene::Object>();
  o->where = where(name);
  scene::Mesh m;
  std::string file = parse_string();
  std::string path = find_include(file, name.file);
  m.file = path.empty() ? file : path;
  o->shape = std::move(m);
  parse_object_mods(*o, name);
  return Value::of(ValueType::Object, scene::ObjectPtr(o));
}

// Modifiers that only meshes take: inside_vector after other modifiers, uv_mapping.
bool Interpreter::parse_mesh_modifier(const Token& t, scene::Object& o) {
  auto* m = std::get_if<scene::Mesh>(&o.shape);
  if (t.is(Kw::k_inside_vector) && m) {
    m->inside_vector = parse_vector();
    return true;
  }
  if (t.is(Kw::k_uv_mapping) && (m || std::holds_alternative<scene::NurbsSurface>(o.shape) ||
                                  std::holds_alternative<scene::Sweep>(o.shape))) {
    note_unsupported(t,
                     "uv_mapping (uv coordinates are kept; pigments are not mapped by them yet)");
    return true;
  }
  return false;
}

}  // namespace strale::sdl
