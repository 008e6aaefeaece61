// Coloured point lights, one shadowless; no_shadow on an object.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> }
light_source { <-4, 6, -2> color rgb <1, 0.6, 0.6> }
light_source { <4, 6, -2> color rgb <0.5, 0.6, 1> }
light_source { <0, 3, -6> color rgb 0.3 shadowless }
plane { y, 0 pigment { White } }
sphere { <-1, 1, 0>, 0.8 pigment { White } }
sphere { <1.2, 0.7, 0>, 0.6 pigment { Yellow } no_shadow }
