// Parse benchmark: heavy float and vector expressions in nested loops, no objects but one.
camera { location <0, 0, -5> look_at 0 }
light_source { <10, 10, -10> rgb 1 }
#declare Acc = 0;
#declare V = <0, 0, 0>;
#for (I, 1, 200)
  #for (J, 1, 500)
    #declare T = I * 0.013 + J * 0.007;
    #declare Acc = Acc + sin(T) * cos(T * 0.5) + sqrt(abs(T - 3)) / (1 + T * T) + pow(0.5, mod(J, 5));
    #declare V = V + <T, -T, 1> * 0.001 + vcross(<T, 1, 0>, z) * 0.0001;
  #end
#end
sphere { 0, 1 + abs(Acc) * 1e-9 + vlength(V) * 1e-9 }
#debug concat("Acc = ", str(Acc, 0, 6), "\n")
