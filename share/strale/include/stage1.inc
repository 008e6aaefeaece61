// Strale's stage1.inc: the same identifiers and values as POV-Ray 3.7's stage1.inc.
// A test stage: the camera Camera1 on -z looking at the origin, a light and a checkered back plane.
#include "colors.inc"
#include "textures.inc"
#include "shapes.inc"
#declare Camera1 = camera { location <0, 0, -60> direction <0, 0, 10> look_at <0, 0, 0> }
camera { Camera1 }
light_source { <1000, 1000, -2000> color White }
plane {
  z, 1.01
  pigment { checker color White color rgb <1, 0.8, 0.8> }
  hollow on
}
