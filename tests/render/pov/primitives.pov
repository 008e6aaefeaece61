// Differential scene: cone, open cylinder, disc with hole, triangles, two-loop polygon, rotated box, ellipsoid.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.5, 0> angle 60 }
light_source { <5, 10, -8> rgb 1 }
light_source { <-6, 4, -3> rgb <0.3, 0.3, 0.5> shadowless }
plane { y, -1 pigment { rgb 0.8 } }
cone { <-3, -1, 0>, 1, <-3, 1.5, 0>, 0.2 pigment { rgb <1, 0.5, 0> } }
cylinder { <-1, -1, 0>, <-0.5, 1.5, 1>, 0.5 open pigment { rgb <0, 0.6, 1> } }
disc { <1, 0.5, 0>, <0, 0.3, -1>, 1, 0.4 pigment { rgb <1, 0, 1> } }
triangle { <2, -1, 0>, <4, -1, 1>, <3, 1.5, 0> pigment { rgb <0.2, 1, 0.2> } }
smooth_triangle { <-2, 2, 1>, <-1, 0, 0>, <0, 2.5, 0>, <-1, 0, -1>, <0, 1, -1>, <1, 0, -1> pigment { rgb 1 } finish { phong 1 } }
polygon { 10, <1, 2, 0>, <3, 2, 0>, <3, 3.5, 0>, <1, 3.5, 0>, <1, 2, 0>, <1.5, 2.3, 0>, <2.5, 2.3, 0>, <2.5, 3, 0>, <1.5, 3, 0>, <1.5, 2.3, 0> pigment { rgb <1, 0.2, 0.2> } }
box { <-1, -1, -3>, <0, 0, -2> rotate <20, 30, 10> pigment { checker rgb 0, rgb 1 scale 0.3 } }
sphere { 0, 1 scale <1.5, 0.5, 0.5> rotate z*30 translate <2.5, 0, -2.5> pigment { rgb <0.5, 0.2, 0.8> } }
