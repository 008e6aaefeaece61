// Area lights without jitter, so both renderers place the same samples: a rectangular 5 x 5
// light tested at every sample, a circular 9 x 9 light with adaptive 1, and an oriented one.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -8> look_at <0, 0.5, 0> }
light_source { <-4, 7, -2> color rgb 0.5 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 }
light_source { <4, 6, -2> color rgb 0.4 area_light <2, 0, 0>, <0, 0, 2>, 9, 9 adaptive 1 circular }
light_source { <0, 8, 4> color rgb 0.3 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 0 circular orient }
plane { y, 0 pigment { rgb 0.9 } finish { ambient 0.05 diffuse 0.8 } }
sphere { <-1.5, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.4 } }
box { <0.6, 0, -0.6>, <1.8, 1.6, 0.6> rotate 20 * y pigment { rgb <0.3, 0.5, 0.9> } }
cylinder { <0, 0, 1.5>, <0, 2.2, 1.5>, 0.25 pigment { rgb 0.8 } }
