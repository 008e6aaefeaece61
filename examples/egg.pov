// The notes' Art of Illusion walk-through as a Strale subdivision surface: a cube, converted to
// triangles (a centre vertex per side, as Art of Illusion does), the four top triangles extruded
// by 0.5 twice, then Loop's approximating smoothing twice. The control mesh below is what
//   strale-mesh cube --triangulate --select-faces up --extrude 0.5 --extrude 0.5 -o egg.obj
// writes; `mesh_file "egg.obj"` in place of vertex_vectors/faces reads the same mesh.
// A white egg on a table, as in the notes' Ex4.pov. Strale only: subdivision_surface is a
// Strale extension (docs/scene-objects.md).
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.6, 2.1, -6.2> look_at <0, 0.4, 0> angle 36 }
light_source { <-3, 6, -4> color rgb 1 }
light_source { <4, 3, -3> color rgb 0.35 shadowless }
// The wall behind and the table top.
plane { z, 3 pigment { rgb <0.75, 0.72, 0.65> } }
box { <-2.2, -0.62, -1.6>, <2.2, -0.5, 1.6>
      pigment { checker rgb <0.55, 0.33, 0.18> rgb <0.45, 0.26, 0.14> scale 0.4 }
      finish { phong 0.3 reflection 0.08 } }
box { <-2.0, -2, -1.4>, <-1.85, -0.62, -1.25> pigment { rgb <0.4, 0.24, 0.12> } }
box { < 1.85, -2, -1.4>, < 2.0, -0.62, -1.25> pigment { rgb <0.4, 0.24, 0.12> } }
subdivision_surface {
  vertex_vectors { 22,
    <-0.5, -0.5, -0.5>,
    <0.5, -0.5, -0.5>,
    <-0.5, 0.5, -0.5>,
    <0.5, 0.5, -0.5>,
    <-0.5, -0.5, 0.5>,
    <0.5, -0.5, 0.5>,
    <-0.5, 0.5, 0.5>,
    <0.5, 0.5, 0.5>,
    <0, 0, -0.5>,
    <0, 0, 0.5>,
    <0, -0.5, 0>,
    <-0.5, 0, 0>,
    <0.5, 0, 0>,
    <-0.5, 1, -0.5>,
    <-0.5, 1, 0.5>,
    <0.5, 1, 0.5>,
    <0.5, 1, -0.5>,
    <-0.5, 1.5, -0.5>,
    <-0.5, 1.5, 0.5>,
    <0, 1.5, 0>,
    <0.5, 1.5, 0.5>,
    <0.5, 1.5, -0.5>
  }
  faces { 40,
    3, 0, 2, 8,
    3, 2, 3, 8,
    3, 3, 1, 8,
    3, 1, 0, 8,
    3, 4, 5, 9,
    3, 5, 7, 9,
    3, 7, 6, 9,
    3, 6, 4, 9,
    3, 0, 1, 10,
    3, 1, 5, 10,
    3, 5, 4, 10,
    3, 4, 0, 10,
    3, 17, 18, 19,
    3, 18, 20, 19,
    3, 20, 21, 19,
    3, 21, 17, 19,
    3, 0, 4, 11,
    3, 4, 6, 11,
    3, 6, 2, 11,
    3, 2, 0, 11,
    3, 1, 3, 12,
    3, 3, 7, 12,
    3, 7, 5, 12,
    3, 5, 1, 12,
    3, 2, 6, 14,
    3, 2, 14, 13,
    3, 6, 7, 15,
    3, 6, 15, 14,
    3, 7, 3, 16,
    3, 7, 16, 15,
    3, 3, 2, 13,
    3, 3, 13, 16,
    3, 13, 14, 18,
    3, 13, 18, 17,
    3, 14, 15, 20,
    3, 14, 20, 18,
    3, 15, 16, 21,
    3, 15, 21, 20,
    3, 16, 13, 17,
    3, 16, 17, 21
  }
  scheme loop
  levels 2
  limit on
  pigment { White }
  finish { phong 0.4 phong_size 30 diffuse 0.75 }
  // The flat bottom stays at y = -0.5 (Loop keeps flat regions flat): on the table top.
}
