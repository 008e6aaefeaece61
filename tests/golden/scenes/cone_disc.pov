// Cones (closed and open), discs with a hole.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.8, 0> }
light_source { <4, 10, -8> White }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
cone { <-1.5, 0, 0>, 1, <-1.5, 2, 0>, 0 pigment { Firebrick } }
cone { <1.2, 0, 0>, 0.8, <1.2, 1.6, 0>, 0.3 open pigment { Aquamarine } }
disc { <0, 0.01, -1.5>, y, 0.8, 0.3 pigment { NavyBlue } }
disc { <0, 1.2, 1.5>, <0, 0.5, -1>, 0.7 pigment { Gold } }
