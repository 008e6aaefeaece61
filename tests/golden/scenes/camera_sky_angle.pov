// Perspective camera with sky, angle and an explicit right/up for a 4:3 image.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> sky <0.3, 1, 0> up y right x*image_width/image_height angle 50 look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> White }
plane { y, 0 pigment { checker Gray60, Gray20 } }
sphere { <0, 1, 0>, 1 pigment { Coral } finish { phong 0.8 phong_size 60 } }
sphere { <2, 0.5, 1>, 0.5 pigment { ForestGreen } }
