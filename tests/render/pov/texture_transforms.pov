// Differential scene: transforms before and after textures, inherited CSG textures.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at 0 }
light_source { <-3, 8, -5> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb 0 } scale 0.5 }
sphere { <-1.5, 0, 0>, 1 scale 1 pigment { checker rgb <1,0,0>, rgb <0,0,1> scale 0.3 } translate y*0.2 }
sphere { <1.5, 0, 0>, 1 scale 0.8 pigment { checker rgb <1,1,0>, rgb <0,1,1> } scale 1.2 rotate y*20 }
union { box { <-0.4,-1,-0.4>, <0.4, 0.5, 0.4> } sphere { <0,1,0>, 0.4 pigment { rgb <1,0,1> } } pigment { checker rgb 1, rgb <0,0.5,0> scale 0.2 } translate <0,0,-2> }
