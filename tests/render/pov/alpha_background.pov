// Differential scene: +UA with a transmitting background and a transparent sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgbt <0.2, 0.4, 0.6, 1> }
camera { location <0, 0, -4> look_at 0 }
light_source { <3, 5, -4> rgb 1 }
sphere { 0, 1 pigment { rgbt <1, 0.5, 0.2, 0.5> } }
