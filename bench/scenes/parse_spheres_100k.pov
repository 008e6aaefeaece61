// Parse benchmark: a #while loop creating 100,000 spheres on a spiral.
camera { location <0, 0, -300> look_at 0 }
light_source { <100, 100, -100> rgb 1 }
#declare N = 100000;
#declare I = 0;
#while (I < N)
  #declare A = I * 0.01;
  sphere { <cos(A) * (10 + I / 1000), sin(A) * (10 + I / 1000), I / 2000>, 0.2
    pigment { rgb <mod(I, 7) / 7, mod(I, 11) / 11, 0.5> } }
  #declare I = I + 1;
#end
