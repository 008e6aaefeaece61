// reflection { min max falloff metallic } and plain reflection; max_trace_level.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 4 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <5, 8, -5> White }
background { rgb <0.6, 0.7, 0.9> }
plane { y, 0 pigment { checker Black, White } finish { reflection 0.3 } }
sphere { <-1.2, 1, 0>, 1 pigment { Gray20 } finish { reflection { 0.1, 0.9 falloff 2 } specular 0.5 } }
sphere { <1.2, 1, 0>, 1 pigment { Gold } finish { reflection { 0.6 metallic } diffuse 0.2 } }
