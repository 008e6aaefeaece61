// Differential scene: spotlight, parallel light, orthographic camera, ambient_light, no_image.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.5, 0.5, 1> }
camera { orthographic location <0, 6, -6> look_at 0 right x*8 up y*6 }
light_source { <0, 6, 0> rgb <1, 0.9, 0.7> spotlight point_at <1, 0, 0> radius 15 falloff 25 tightness 5 }
light_source { <0, 0, 0> rgb <0.3, 0.3, 0.6> parallel point_at <1, -1, 1> }
plane { y, 0 pigment { rgb 1 } }
sphere { <1, 0.7, 0>, 0.7 pigment { rgb <1, 0.2, 0.2> } }
sphere { <-2, 0.5, 1>, 0.5 pigment { rgb <0.2, 1, 0.2> } no_image }
