// No assumed_gamma: POV-Ray 3.7's default gamma handling; expressions and #while.
#version 3.7;
#include "colors.inc"
camera { location <0, 2, -8> look_at <0, 0.5, 0> }
light_source { <0, 10, -10> White }
plane { y, 0 pigment { rgb 0.5 } }
#declare I = 0;
#while (I < 5)
  sphere { <(I - 2) * 1.5, 0.6, 0>, 0.6 pigment { rgb <I / 4, 0.5, 1 - I / 4> } }
  #declare I = I + 1;
#end
