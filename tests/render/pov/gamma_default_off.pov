// Differential scene: no assumed_gamma and no #version, so gamma correction is off.
camera { location <0, 1, -4> look_at 0 }
light_source { <3, 5, -4> rgb 1 }
plane { y, -1 pigment { rgb <0.6, 0.6, 0.5> } }
sphere { 0, 1 pigment { rgb <0.3, 0.6, 0.9> } finish { phong 0.7 } }
