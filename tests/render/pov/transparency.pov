// Differential scene: filter and transmit, refraction with ior, transparent shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-3, 8, -5> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb <0.2, 0.4, 0.8> } }
sphere { <-1.6, 0.2, 0>, 1 pigment { rgbf <0.9, 1, 0.9, 0.9> } interior { ior 1.5 } }
sphere { <1.2, 0.2, 0>, 1 pigment { rgbt <1, 0.3, 0.3, 0.6> } }
box { <-0.4, -1, 1.5>, <0.4, 2, 2> pigment { rgb <1, 0.8, 0> } }
