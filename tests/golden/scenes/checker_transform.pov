// checker pattern scaled and rotated; rgbf/rgbt colours; ambient_light.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 ambient_light rgb <0.8, 0.9, 1> }
camera { location <0, 3, -5> look_at <0, 0, 0> }
light_source { <2, 10, -3> White }
plane { y, 0 pigment { checker rgb <0.9, 0.2, 0.1>, rgb <0.1, 0.2, 0.9> scale 0.7 rotate y*25 } }
box { <-1, 0, -1>, <1, 1, 1> pigment { checker color rgbf <1, 1, 0, 0>, color rgbt <0, 1, 1, 0> scale 0.25 } rotate y*15 }
