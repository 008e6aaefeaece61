// A glass sphere (ior 1.5) inside a water box (ior 1.33), and a glass sphere beside it in air:
// each surface refracts by the pair of media it separates.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 }
camera { location <0, 3, -7> look_at <0, 0.6, 0> angle 45 }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 scale 0.5 } finish { ambient 0.2 diffuse 0.7 } }
box { <-2.6, 0.01, -1.2>, <0.2, 2.2, 1.2>
      pigment { rgbf <0.9, 0.95, 1, 0.9> } finish { ambient 0 diffuse 0.1 }
      interior { ior 1.33 } }
sphere { <-1.2, 1.1, 0>, 0.8 pigment { rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 phong 0.5 }
         interior { ior 1.5 } }
sphere { <1.6, 0.9, 0>, 0.8 pigment { rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 phong 0.5 }
         interior { ior 1.5 } }
