// Solutions written out: meshes with per-vertex (Gouraud) colours as PLY, OBJ, VRML 97 and
// POV-Ray mesh2 include files, and the per-surface report. Every file is written to a temporary
// name and renamed, so a failure leaves no partial file.
//
// The two sides of a surface lie on each other; in the mesh files each side is moved off the
// surface by `offset` along its own normal, so a viewer (or POV-Ray) sees the side that faces it.
#pragma once

#include <string>
#include <vector>

#include "gi/display.h"
#include "gi/model.h"

namespace strale::gi {

enum class MeshFormat { Ply, Obj, Vrml, PovInclude };
// By extension: .ply, .obj, .wrl, .inc; false for another.
bool format_from_path(const std::string& path, MeshFormat& out);

// Throws std::runtime_error when the file cannot be written.
void write_mesh(const std::string& path, MeshFormat format, const Model& model,
                const std::vector<Rgb>& vertex_colours, double offset);

// The residual of each iteration: header `iteration	residual`, then one row per iteration.
void write_residuals(const std::string& path, const std::vector<double>& residuals);

// Every element with corners of its own, so mesh output shows one colour per element.
Model unwelded(const Model& model);

// The report: header `object	source	side	area	r	g	b`, one row per surface in
// order.
void write_report(const std::string& path, const Model& model,
                  const std::vector<SurfaceMean>& means);

}  // namespace strale::gi
