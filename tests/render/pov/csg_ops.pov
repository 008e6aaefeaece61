// Differential scene for render_test: CSG difference/intersection/merge, inverse, no_shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8> look_at <0, 0.5, 0> }
light_source { <-5, 10, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb 0.3 } }
difference {
  sphere { <-2.5, 0.5, 0>, 1.2 pigment { rgb <1, 0.3, 0.2> } }
  box { <-2.5, 0.5, -2>, <-1, 2, 0> pigment { rgb <0.2, 0.8, 0.3> } }
}
intersection {
  sphere { <0, 0.5, 0>, 1 }
  box { <-0.7, -0.5, -0.7>, <0.7, 1.5, 0.7> }
  pigment { rgb <0.3, 0.4, 1> } finish { phong 0.8 phong_size 30 }
}
merge {
  cylinder { <2.5, -1, 0>, <2.5, 1.5, 0>, 0.5 }
  sphere { <2.5, 1.5, 0>, 0.8 }
  pigment { rgb <1, 1, 0.3> } finish { specular 0.6 roughness 0.02 }
}
sphere { <0, 0.5, -2.5>, 0.4 inverse pigment { rgb 1 } no_shadow }
