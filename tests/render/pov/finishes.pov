// Differential scene: brilliance, phong, metallic, specular, reflection falloff/metallic/fresnel, fade, no_reflection.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 4 }
background { rgb <0.1, 0.2, 0.4> }
camera { location <0, 2, -7> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> rgb 1 }
light_source { <4, 3, -5> rgb <1, 0.8, 0.6> fade_distance 5 fade_power 2 }
plane { y, -1 pigment { checker rgb <0.9, 0.9, 0.8>, rgb <0.2, 0.3, 0.2> } finish { reflection { 0.05, 0.6 falloff 3 } } }
sphere { <-2.4, 0, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { brilliance 4 diffuse 0.8 phong 0.5 phong_size 10 metallic 0.5 } }
sphere { <0, 0, 0>, 1 pigment { rgb <0.8, 0.7, 0.2> } finish { ambient 0.05 diffuse 0.3 specular 0.8 roughness 0.01 reflection { 0.2, 0.9 metallic } } }
sphere { <2.4, 0, 0>, 1 pigment { rgb <0.3, 0.5, 0.9> } finish { reflection { 0.1, 1 fresnel } } interior { ior 1.5 } }
sphere { <0, 2.3, 1>, 0.6 pigment { rgb <0.2, 0.9, 0.3> } finish { reflection 0.5 } no_reflection }
