// Probe: interior fade measured with povray. Four slabs of thickness 0.5, 1, 1.5, 2 (ior 1, so
// no refraction) in front of a white background; read the linear colour at x = 5, 15, 25, 35 of
// a 40 x 10 render:  povray +Ifade.pov +W40 +H10 -A -D  with FP (below) 1, 2 or 1001. Strale
// renders each pixel for pixel the same.
// POV-Ray 3.7 gave (linear r, g, b):
//   FP 1:    (0.730 0.799 0.863) (0.597 0.701 0.799) (0.521 0.638 0.761) (0.468 0.597 0.730)
//   FP 2:    (0.839 0.880 0.922) (0.597 0.701 0.799) (0.445 0.584 0.723) (0.361 0.521 0.680)
//   FP 1001: (0.672 0.738 0.815) (0.451 0.546 0.672) (0.301 0.407 0.546) (0.202 0.301 0.451)
#ifndef (FP) #declare FP = 1; #end
global_settings { assumed_gamma 1 }
camera { orthographic location <0,0,-10> look_at 0 right 4*x up 1*y }
background { rgb 1 }
#declare T = 0;
#while (T < 4)
  box { <-2+T, -0.5, 0>, <-1+T, 0.5, 0.5+T*0.5> pigment { rgbt <1,1,1,1> }
        finish { ambient 0 diffuse 0 }
        interior { ior 1 fade_distance 1 fade_power FP fade_color <0.2,0.4,0.6> } }
  #declare T = T + 1;
#end
