// Flat and smooth triangles.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <3, 6, -5> White }
plane { y, -0.5 pigment { checker Wheat, Tan } }
triangle { <-2, 0, 0>, <-0.2, 0, 0>, <-1.1, 1.8, 0.3> pigment { Magenta } }
smooth_triangle { <0.2, 0, 0>, <-1, 0, -1>, <2, 0, 0>, <1, 0, -1>, <1.1, 1.8, 0.3>, <0, 1, -1>
  pigment { Cyan } finish { specular 0.6 } }
