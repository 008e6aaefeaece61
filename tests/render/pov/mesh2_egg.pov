// mesh2 written by strale-mesh (the notes' walk-through: cube, triangulate, select up,
// extrude 0.5 twice, Loop subdivision twice, limit), and a mesh { } of flat and smooth
// triangles with per-triangle textures: the same picture in POV-Ray 3.7 and Strale.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.6, 2.2, -3.2> look_at <0, 0.35, 0> angle 45 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, -2> color rgb 0.4 }
plane { y, -0.34 pigment { checker rgb <0.8, 0.7, 0.5> rgb <0.5, 0.4, 0.3> } }
#include "egg_mesh2.inc"
object { strale_mesh pigment { rgb 1 } finish { phong 0.6 diffuse 0.7 } }
#declare Blue = texture { pigment { rgb <0.2, 0.4, 1> } }
mesh {
  triangle { <1, -0.34, 0>, <1.6, -0.34, 0.2>, <1.3, 0.4, 0.1> }
  smooth_triangle { <1, -0.34, 0>, <-0.5, 0.2, -0.8>, <1.3, -0.34, -0.5>, <0.3, 0.2, -0.9>,
                    <1.3, 0.4, 0.1>, <0, 1, -0.3> texture { Blue } }
  smooth_triangle { <1.3, -0.34, -0.5>, <0.3, 0.2, -0.9>, <1.6, -0.34, 0.2>, <0.9, 0.2, 0.1>,
                    <1.3, 0.4, 0.1>, <0, 1, -0.3> }
  inside_vector y
  pigment { rgb <1, 0.3, 0.2> }
}
