// specular + roughness, phong + phong_size, brilliance, metallic, ambient, diffuse.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -7> look_at <0, 0.5, 0> }
light_source { <-3, 5, -8> White }
background { rgb <0.05, 0.05, 0.1> }
sphere { <-2.4, 0.5, 0>, 0.9 pigment { Red } finish { specular 0.8 roughness 0.01 } }
sphere { <-0.8, 0.5, 0>, 0.7 pigment { Green } finish { phong 1 phong_size 20 } }
sphere { < 0.8, 0.5, 0>, 0.7 pigment { Blue } finish { diffuse 0.9 brilliance 4 ambient 0.05 } }
sphere { < 2.4, 0.5, 0>, 0.9 pigment { Copper } finish { specular 0.9 roughness 0.02 metallic diffuse 0.4 } }
