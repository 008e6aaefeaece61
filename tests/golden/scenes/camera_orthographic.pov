// Orthographic camera, box and cylinder; default right/up aspect.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { orthographic location <3, 4, -5> look_at <0, 0.5, 0> right x*4*4/3 up y*4 }
light_source { <5, 10, -10> White }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { checker White, rgb 0.3 scale 0.5 } }
box { <-1.5, 0, -0.5>, <-0.5, 1, 0.5> pigment { Orange } }
cylinder { <1, 0, 0>, <1, 1.5, 0>, 0.5 pigment { SkyBlue } }
