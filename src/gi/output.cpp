#include "gi/output.h"

#include "gi/write_file.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace strale::gi {

bool format_from_path(const std::string& path, MeshFormat& out) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ply")
    out = MeshFormat::Ply;
  else if (ext == ".obj")
    out = MeshFormat::Obj;
  else if (ext == ".wrl")
    out = MeshFormat::Vrml;
  else if (ext == ".inc")
    out = MeshFormat::PovInclude;
  else
    return false;
  return true;
}

namespace {

// Vertices moved by `offset` along the mean normal of the elements using them.
std::vector<Vec3> offset_vertices(const Model& model, double offset) {
  std::vector<Vec3> n(model.vertices.size());
  for (const Element& e : model.elements)
    for (Index k = 0; k < e.count; ++k) n[model.corners[e.first + k]] += e.normal * e.area;
  std::vector<Vec3> out = model.vertices;
  for (std::size_t v = 0; v < out.size(); ++v) out[v] += normalize(n[v]) * offset;
  return out;
}

// Fan triangles of every element, as vertex index triples.
std::vector<std::array<Index, 3>> triangles(const Model& model) {
  std::vector<std::array<Index, 3>> t;
  for (const Element& e : model.elements)
    for (Index k = 1; k + 1 < e.count; ++k)
      t.push_back(
          {model.corners[e.first], model.corners[e.first + k], model.corners[e.first + k + 1]});
  return t;
}

double clamp01(double x) {
  return std::clamp(x, 0.0, 1.0);
}

}  // namespace

void write_mesh(const std::string& path, MeshFormat format, const Model& model,
                const std::vector<Rgb>& c, double offset) {
  const std::vector<Vec3> p = offset_vertices(model, offset);
  const auto tris = triangles(model);
  write_file(path, [&](std::ofstream& f) {
    switch (format) {
      case MeshFormat::Ply:
        f << "ply\nformat ascii 1.0\ncomment Strale radiosity: linear radiosity per vertex\n"
          << "element vertex " << p.size()
          << "\nproperty float x\nproperty float y\nproperty float z\n"
          << "property float red\nproperty float green\nproperty float blue\n"
          << "element face " << tris.size() << "\nproperty list uchar int vertex_indices\n"
          << "end_header\n";
        for (std::size_t v = 0; v < p.size(); ++v)
          f << p[v].x << ' ' << p[v].y << ' ' << p[v].z << ' ' << c[v].x << ' ' << c[v].y << ' '
            << c[v].z << '\n';
        for (const auto& t : tris) f << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
        break;
      case MeshFormat::Obj:
        // Vertex colours after the position: the common extension (MeshLab, Blender).
        f << "# Strale radiosity: linear radiosity per vertex as v x y z r g b\n";
        for (std::size_t v = 0; v < p.size(); ++v)
          f << "v " << p[v].x << ' ' << p[v].y << ' ' << p[v].z << ' ' << c[v].x << ' ' << c[v].y
            << ' ' << c[v].z << '\n';
        for (const auto& t : tris)
          f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
        break;
      case MeshFormat::Vrml:
        f << "#VRML V2.0 utf8\n# Strale radiosity (colours clamped to 0..1)\n"
          << "Shape {\n  appearance Appearance { material NULL }\n"
          << "  geometry IndexedFaceSet {\n    solid FALSE\n    colorPerVertex TRUE\n"
          << "    coord Coordinate { point [\n";
        for (const Vec3& q : p) f << "      " << q.x << ' ' << q.y << ' ' << q.z << ",\n";
        f << "    ] }\n    color Color { color [\n";
        for (const Rgb& q : c)
          f << "      " << clamp01(q.x) << ' ' << clamp01(q.y) << ' ' << clamp01(q.z) << ",\n";
        f << "    ] }\n    coordIndex [\n";
        for (const auto& t : tris)
          f << "      " << t[0] << ", " << t[1] << ", " << t[2] << ", -1,\n";
        f << "    ]\n  }\n}\n";
        break;
      case MeshFormat::PovInclude:
        // One mesh2 whose vertices each carry a texture showing the vertex's radiosity as
        // ambient 1 (with the default ambient_light 1); POV-Ray interpolates the three textures
        // of a face (Gouraud). Ambient rather than emission: Strale's renderer shows both the
        // same way only for ambient today.
        f << "// Strale radiosity solution: #include it; the colours are linear radiosities, so\n"
          << "// render with assumed_gamma 1.0 and ambient_light 1. Declares StraleRadiosity.\n"
          << "#declare StraleRadiosity = mesh2 {\n  vertex_vectors { " << p.size() << ",\n";
        for (const Vec3& q : p) f << "    <" << q.x << ", " << q.y << ", " << q.z << ">,\n";
        f << "  }\n  texture_list { " << c.size() << ",\n";
        for (const Rgb& q : c)
          f << "    texture { pigment { rgb <" << q.x << ", " << q.y << ", " << q.z
            << "> } finish { ambient 1 diffuse 0 } }\n";
        f << "  }\n  face_indices { " << tris.size() << ",\n";
        for (const auto& t : tris)
          f << "    <" << t[0] << ", " << t[1] << ", " << t[2] << ">, " << t[0] << ", " << t[1]
            << ", " << t[2] << ",\n";
        f << "  }\n}\n";
        break;
    }
  });
}

void write_residuals(const std::string& path, const std::vector<double>& residuals) {
  write_file(path, [&](std::ofstream& f) {
    f << "iteration\tresidual\n";
    for (std::size_t k = 0; k < residuals.size(); ++k) f << k + 1 << '\t' << residuals[k] << '\n';
  });
}

Model unwelded(const Model& model) {
  Model out;
  out.surfaces = model.surfaces;
  for (const Element& e : model.elements) {
    Element copy = e;
    copy.first = Index(out.corners.size());
    for (Index k = 0; k < e.count; ++k) {
      out.corners.push_back(Index(out.vertices.size()));
      out.vertices.push_back(model.vertices[model.corners[e.first + k]]);
    }
    out.elements.push_back(copy);
  }
  return out;
}

void write_report(const std::string& path, const Model& model,
                  const std::vector<SurfaceMean>& means) {
  write_file(path, [&](std::ofstream& f) {
    f << "object\tsource\tside\tarea\tr\tg\tb\n";
    for (std::size_t s = 0; s < model.surfaces.size(); ++s) {
      const Surface& sf = model.surfaces[s];
      const SurfaceMean& m = means[s];
      f << sf.object << '\t' << sf.source << '\t' << side_name(sf.side) << '\t' << m.area << '\t'
        << m.radiosity.x << '\t' << m.radiosity.y << '\t' << m.radiosity.z << '\n';
    }
  });
}

}  // namespace strale::gi
