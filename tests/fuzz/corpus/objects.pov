#include "colors.inc"
camera { location <0, 2, -5> look_at 0 angle 40 }
light_source { <5, 5, -5> color White }
box { -1, 1 pigment { checker Red, Blue scale 0.3 } finish { phong 0.5 } rotate y*30 }
plane { y, -1 texture { pigment { rgb <0.8, 0.8, 0.7> } } }
union { sphere { 0, 1 } cylinder { 0, y, 0.2 } translate x }
#declare O = difference { sphere { 0, 1 } box { 0, 2 } }
object { O scale 2 }
