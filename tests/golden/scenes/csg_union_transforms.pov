// union, object { Id }, translate/rotate/scale/matrix/transform.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 1, 0> }
light_source { <-5, 8, -5> White }
plane { y, 0 pigment { checker White, Gray50 } }
#declare Pillar = union {
  box { <-0.3, 0, -0.3>, <0.3, 1.5, 0.3> }
  sphere { <0, 1.8, 0>, 0.35 }
  pigment { Maroon }
}
#declare Turn = transform { rotate y*30 translate <2, 0, 0> }
object { Pillar translate x*-2 }
object { Pillar scale <1, 0.6, 1> rotate z*15 }
object { Pillar transform Turn pigment { DarkGreen } }
box { <-0.5, 0, -0.5>, <0.5, 0.5, 0.5>
  matrix < 1, 0, 0,  0.5, 1, 0,  0, 0, 1,  0, 0, -2 > pigment { SteelBlue } }
