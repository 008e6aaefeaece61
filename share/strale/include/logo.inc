// Strale's logo.inc: the same identifiers and values as POV-Ray 3.7's logo.inc.
// The POV-Ray logo as objects.
#ifndef (Logo_Inc_Temp)
  #declare Logo_Inc_Temp = version;
  #version 3.5;
  #include "shapes.inc"
  #declare Povray_Logo = merge {
    sphere { 2 * y, 1 }
    difference {
      cone { 2 * y, 1, -4 * y, 0 }
      sphere { 2 * y, 1.4 scale <1, 1, 2> }
    }
    difference {
      sphere { 0, 1 scale <2.6, 2.2, 1> }
      sphere { 0, 1 scale <2.3, 1.8, 2> translate <-0.35, 0, 0> }
      rotate z * 30
      translate 2 * y
    }
    rotate <0, 0, -25>
    translate <-0.5, -0.35, 0>
    scale 1 / 4
  }
  #declare Povray_Logo_Prism = merge {
    cylinder { -z, z, 1 translate 2 * y }
    difference {
      prism { -0.9999, 0.9999, 4, <-1, 2>, <1, 2>, <0, -4>, <-1, 2> rotate -90 * x }
      cylinder { -z, z, 1.4 scale <1, 0.9, 1.1> translate 1.9 * y }
    }
    difference {
      cylinder { -z, z, 1 scale <2.6, 2.2, 1> }
      cylinder { -z, z, 1 scale <2.22, 1.72, 1.1> translate <-0.43, 0, 0> }
      rotate z * 30
      translate 2 * y
    }
    rotate <0, 0, -25>
    translate <-0.5, -0.35, 0>
    scale <1 / 4, 1 / 4, 1 / 8>
  }
  #declare Povray_Logo_Bevel = merge {
    cone { 0, 1, z, 0 translate 2 * y }
    difference {
      box { <-0.8, -4, 0>, <0.8, 0.9, 0.7> }
      object { Supercone(-0.0001 * z, 1.4, 1.26, 1.0001 * z, 2.4, 2.26) translate 1.9 * y }
      plane { vrotate(x - z, degrees(atan2(1 / 6, 1)) * z), 0 translate -4 * y }
      plane { vrotate(-x - z, -degrees(atan2(1 / 6, 1)) * z), 0 translate -4 * y }
    }
    difference {
      object { Supercone(0, 2.6, 2.2, z, 1.6, 1.2) }
      object { Supercone(-0.0001 * z, 2.22, 1.72, 1.0001 * z, 3.22, 2.72) translate -0.43 * x }
      clipped_by {
        difference {
          cylinder { 0 * z, 0.5 * z, 1 scale <2.6, 2.2, 1> }
          cylinder { -0.1 * z, 0.6 * z, 1 scale <2.22, 1.72, 1.1> translate -0.43 * x }
        }
      }
      rotate z * 30
      translate 2 * y
    }
    rotate <0, 0, -25>
    translate <-0.5, -0.35, 0>
    scale <1, 1, -1> / 4
  }
  #version Logo_Inc_Temp;
#end
