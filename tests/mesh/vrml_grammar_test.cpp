// The VRML we write checked against the VRML 97 grammar (ISO/IEC 14772-1: 4.x lexical
// rules, 5.x field types, 6.x node definitions) for the nodes it uses, independently of our
// reader: every node type and field must exist in the standard, with a value of the field's
// type, and SFNode fields may only hold the node types the standard allows there.
#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <set>
#include <string>

#include "geometry/mesh/limit.h"
#include "geometry/mesh/operations.h"
#include "geometry/mesh/primitives.h"
#include "geometry/meshio/meshio.h"

namespace strale::meshio {
namespace {

enum class FieldType { SFBool, SFFloat, SFColor, MFInt32, MFVec3f, SFNode };

struct NodeSpec {
  std::map<std::string, FieldType> fields;
  std::map<std::string, std::set<std::string>> allowed;  // SFNode field -> node types
};

// The standard's definitions of the nodes an exported IndexedFaceSet uses (6.41, 6.3, 6.29,
// 6.23, 6.12, 6.30).
const std::map<std::string, NodeSpec>& specs() {
  using F = FieldType;
  static const std::map<std::string, NodeSpec> s = {
      {"Shape",
       {{{"appearance", F::SFNode}, {"geometry", F::SFNode}},
        {{"appearance", {"Appearance"}},
         {"geometry",
          {"Box", "Cone", "Cylinder", "ElevationGrid", "Extrusion", "IndexedFaceSet",
           "IndexedLineSet", "PointSet", "Sphere", "Text"}}}}},
      {"Appearance",
       {{{"material", F::SFNode}, {"texture", F::SFNode}, {"textureTransform", F::SFNode}},
        {{"material", {"Material"}},
         {"texture", {"ImageTexture", "MovieTexture", "PixelTexture"}},
         {"textureTransform", {"TextureTransform"}}}}},
      {"Material",
       {{{"ambientIntensity", F::SFFloat},
         {"diffuseColor", F::SFColor},
         {"emissiveColor", F::SFColor},
         {"shininess", F::SFFloat},
         {"specularColor", F::SFColor},
         {"transparency", F::SFFloat}},
        {}}},
      {"IndexedFaceSet",
       {{{"color", F::SFNode},
         {"coord", F::SFNode},
         {"normal", F::SFNode},
         {"texCoord", F::SFNode},
         {"ccw", F::SFBool},
         {"colorIndex", F::MFInt32},
         {"colorPerVertex", F::SFBool},
         {"convex", F::SFBool},
         {"coordIndex", F::MFInt32},
         {"creaseAngle", F::SFFloat},
         {"normalIndex", F::MFInt32},
         {"normalPerVertex", F::SFBool},
         {"solid", F::SFBool},
         {"texCoordIndex", F::MFInt32}},
        {{"color", {"Color"}},
         {"coord", {"Coordinate"}},
         {"normal", {"Normal"}},
         {"texCoord", {"TextureCoordinate"}}}}},
      {"Coordinate", {{{"point", F::MFVec3f}}, {}}},
      {"Normal", {{{"vector", F::MFVec3f}}, {}}},
  };
  return s;
}

// Lexical analysis (4.4): '#' comments to end of line, commas and blanks separate tokens.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> t;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '#') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (std::isspace((unsigned char)c) || c == ',') {
      ++i;
    } else if (c == '{' || c == '}' || c == '[' || c == ']') {
      t.emplace_back(1, c);
      ++i;
    } else {
      const std::size_t b = i;
      while (i < s.size() && !std::isspace((unsigned char)s[i]) && s[i] != ',' && s[i] != '#' &&
             std::string("{}[]").find(s[i]) == std::string::npos)
        ++i;
      t.push_back(s.substr(b, i - b));
    }
  }
  return t;
}

bool is_float(const std::string& w) {
  char* end = nullptr;
  std::strtod(w.c_str(), &end);
  return !w.empty() && *end == '\0' && w.find_first_of("xXnN") == std::string::npos;
}
bool is_int32(const std::string& w) {
  char* end = nullptr;
  const long long v = std::strtoll(w.c_str(), &end, 10);
  return !w.empty() && *end == '\0' && v >= INT32_MIN && v <= INT32_MAX;
}
// 4.4.4 Id: no leading digit, none of the forbidden characters.
bool is_id(const std::string& w) {
  if (w.empty() || std::isdigit((unsigned char)w[0]) || w[0] == '+' || w[0] == '-') return false;
  for (char c : w)
    if ((unsigned char)c <= 0x20 || std::string("\"#',.[\\]{}").find(c) != std::string::npos)
      return false;
  return true;
}

struct Checker {
  std::vector<std::string> t;
  std::size_t i = 0;
  std::string error;
  std::vector<std::size_t> points_in_coordinates;  // per Coordinate node, points
  std::vector<std::vector<long long>> coord_indices;

  bool fail(const std::string& e) {
    if (error.empty()) error = e + " (token " + std::to_string(i) + ")";
    return false;
  }
  bool node(const std::string& expected_in, const std::set<std::string>* allowed) {
    if (i < t.size() && t[i] == "DEF") {
      if (++i >= t.size() || !is_id(t[i])) return fail("DEF needs a name");
      ++i;
    }
    if (i >= t.size()) return fail("missing node");
    const std::string type = t[i++];
    auto spec = specs().find(type);
    if (spec == specs().end()) return fail("node type " + type + " not expected here");
    if (allowed && !allowed->count(type)) return fail(type + " not allowed in " + expected_in);
    if (i >= t.size() || t[i++] != "{") return fail("expected {");
    while (i < t.size() && t[i] != "}") {
      const std::string f = t[i++];
      auto fs = spec->second.fields.find(f);
      if (fs == spec->second.fields.end()) return fail(type + " has no field " + f);
      if (!value(type, f, fs->second, spec->second)) return false;
    }
    if (i >= t.size()) return fail("unterminated " + type);
    ++i;
    return true;
  }
  bool value(const std::string& type, const std::string& f, FieldType ft, const NodeSpec& spec) {
    auto need = [&](int n, bool (*ok)(const std::string&)) {
      for (int k = 0; k < n; ++k)
        if (i >= t.size() || !ok(t[i++])) return fail(type + "." + f + ": bad value");
      return true;
    };
    switch (ft) {
      case FieldType::SFBool:
        if (i >= t.size() || (t[i] != "TRUE" && t[i] != "FALSE")) return fail("SFBool");
        ++i;
        return true;
      case FieldType::SFFloat:
        return need(1, is_float);
      case FieldType::SFColor:
        return need(3, is_float);
      case FieldType::SFNode: {
        if (i < t.size() && t[i] == "NULL") return ++i, true;
        auto a = spec.allowed.find(f);
        return node(type + "." + f, a == spec.allowed.end() ? nullptr : &a->second);
      }
      case FieldType::MFInt32:
      case FieldType::MFVec3f: {
        std::vector<std::string> items;
        if (i < t.size() && t[i] == "[") {
          ++i;
          while (i < t.size() && t[i] != "]") items.push_back(t[i++]);
          if (i >= t.size()) return fail("unterminated [");
          ++i;
        } else if (i < t.size()) {
          items.push_back(t[i++]);
        }
        if (ft == FieldType::MFVec3f) {
          if (items.size() % 3) return fail(type + "." + f + ": not a multiple of 3 floats");
          for (auto& w : items)
            if (!is_float(w)) return fail("MFVec3f value " + w);
          if (type == "Coordinate") points_in_coordinates.push_back(items.size() / 3);
        } else {
          std::vector<long long> v;
          for (auto& w : items) {
            if (!is_int32(w)) return fail("MFInt32 value " + w);
            v.push_back(std::stoll(w));
          }
          if (f == "coordIndex") coord_indices.push_back(v);
        }
        return true;
      }
    }
    return false;
  }
};

std::string check_vrml97(const std::string& text) {
  if (text.rfind("#VRML V2.0 utf8", 0) != 0) return "header";
  Checker c;
  c.t = tokens(text);
  while (c.i < c.t.size() && c.error.empty()) c.node("scene", nullptr);
  if (!c.error.empty()) return c.error;
  // 6.23: indices refer to the coordinates, faces end with -1 and have 3 or more vertices.
  if (c.coord_indices.size() != c.points_in_coordinates.size()) return "coordIndex without coord";
  for (std::size_t k = 0; k < c.coord_indices.size(); ++k) {
    int run = 0;
    for (long long v : c.coord_indices[k]) {
      if (v == -1) {
        if (run < 3) return "face with fewer than 3 vertices";
        run = 0;
      } else if (v < 0 || v >= (long long)c.points_in_coordinates[k]) {
        return "index out of range";
      } else {
        ++run;
      }
    }
    if (run != 0 && run < 3) return "last face with fewer than 3 vertices";
  }
  return "";
}

TEST(VrmlGrammar, WalkThroughExportIsValidVrml97) {
  Mesh m = mesh::make_cube();
  m = mesh::triangulate(m, mesh::TriangulateMode::Centre);
  mesh::Selection sel = mesh::select_by_normal(m, {0, 1, 0});
  for (int k = 0; k < 2; ++k) {
    m = mesh::extrude(m, sel, {0.5});
    sel.resize(m.num_faces(), 0);
  }
  m = mesh::subdivide(m, {mesh::Scheme::Loop}, 2);
  EXPECT_EQ(check_vrml97(mesh_to_string(m, Format::Vrml)), "");
  const auto normals = mesh::limit_surface(m, {mesh::Scheme::Loop}).normals;
  WriteOptions o;
  o.normals = &normals;
  o.name = "egg 2";  // not an Id: must be made one
  EXPECT_EQ(check_vrml97(mesh_to_string(m, Format::Vrml, o)), "");
}

TEST(VrmlGrammar, CheckerRejectsInvalidVrml) {
  // The checker itself must catch what the standard forbids.
  const std::string head = "#VRML V2.0 utf8\n";
  EXPECT_NE(check_vrml97(head + "Shape { geometry Coordinate { point [ 0 0 0 ] } }"), "");
  EXPECT_NE(check_vrml97(head + "Shape { geometry IndexedFaceSet { solid 1 } }"), "");
  EXPECT_NE(check_vrml97(head + "Shape { geometry IndexedFaceSet { coord Coordinate { point "
                                "[ 0 0 0, 1 0 0, 0 1 ] } coordIndex [ 0 1 2 -1 ] } }"),
            "");
  EXPECT_NE(check_vrml97(head + "Shape { geometry IndexedFaceSet { coord Coordinate { point "
                                "[ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 3 -1 ] } }"),
            "");
  EXPECT_NE(check_vrml97(head + "Shape { geometry IndexedFaceSet { coord Coordinate { point "
                                "[ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 -1 ] } }"),
            "");
  EXPECT_NE(check_vrml97(head + "DEF 2x Shape { }"), "");
  EXPECT_NE(check_vrml97(head + "Shape { colour 1 }"), "");
  EXPECT_NE(check_vrml97("#VRML V1.0 ascii\n"), "");
  EXPECT_EQ(check_vrml97(head + "Shape { geometry IndexedFaceSet { coord Coordinate { point "
                                "[ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 ] } }"),
            "");
}

}  // namespace
}  // namespace strale::meshio
