// Bench scene: soft shadows from a rectangular and a circular area light (adaptive, jittered)
// over a floor with spheres and boxes: bench/render-scenes.sh bench/scenes/area_lights.pov
global_settings { assumed_gamma 1 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> }
light_source { <-4, 8, -3> color rgb 0.7 area_light <3, 0, 0>, <0, 0, 3>, 9, 9 adaptive 1 jitter }
light_source { <5, 6, -2> color rgb 0.5 area_light <2, 0, 0>, <0, 0, 2>, 9, 9 adaptive 2 circular
               orient }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.6 } finish { ambient 0.1 diffuse 0.8 } }
#declare I = 0;
#while (I < 5)
  sphere { <-3 + 1.5 * I, 0.6, 0.5 * mod(I, 2)>, 0.6
           pigment { rgb <0.9, 0.4 + 0.1 * I, 0.3> } finish { phong 0.6 } }
  box { <-3.3 + 1.5 * I, 0, 2>, <-2.7 + 1.5 * I, 1.2 + 0.3 * I, 2.6> pigment { rgb 0.8 } }
  #declare I = I + 1;
#end
