// Strale's stdcam.inc: the same identifiers and values as POV-Ray 3.7's stdcam.inc.
// A camera, a light and a floor plane for quick tests.
camera { location <-2, 1.75, -5> right x * 1.3333 angle 70 look_at <-0.75, -0.5, 0> }
light_source { <20, 20, -25> rgb 1 }
plane { y, 0 pigment { Plum } }
