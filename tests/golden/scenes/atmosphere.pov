// Golden scene: sky_sphere (two layers), a rainbow, a ground fog and a filtering constant fog,
// seen directly, in a mirror and through a hollow glass sphere.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> }
light_source { <-20, 30, -25> rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.8, 0.6>] [0.5 rgb <0.3, 0.5, 0.9>] } }
  pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 0.6>]
                                   [1 rgbt <1, 1, 1, 1>] } scale 0.5 }
}
rainbow { direction <0.2, -0.2, 1> angle 25 width 6 arc_angle 150 falloff_angle 90
  color_map { [0 rgbt <1, 0, 0, 0.5>] [0.5 rgbt <0, 1, 0, 0.5>] [1 rgbt <0, 0, 1, 0.5>] } }
fog { fog_type 2 fog_offset 0.2 fog_alt 0.4 distance 6 rgb <0.7, 0.7, 0.75> }
fog { distance 60 rgbft <0.8, 0.85, 1, 0.4, 0.5> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } finish { ambient 0.2 diffuse 0.7 } }
sphere { <-1.6, 1, 1>, 1 pigment { rgb 0.2 } finish { ambient 0 diffuse 0.1 reflection 0.9 } }
sphere { <1.2, 1, 0>, 1 hollow pigment { rgbf <0.95, 0.95, 1, 0.9> } interior { ior 1.3 } }
box { <2.5, 0, 6>, <4, 3, 7> pigment { rgb <1, 0.4, 0.3> } }
