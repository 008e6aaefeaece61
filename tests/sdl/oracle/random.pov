// rand() and seed() must give POV-Ray 3.7's exact sequences.
#version 3.7;
#declare S = seed(0);
#declare T = seed(12345);
#declare U = seed(-7.6);
#declare I = 0;
#while (I < 40)
  #debug concat(str(rand(S), 0, 10), " ", str(rand(T), 0, 10), " ", str(rand(U), 0, 10), "\n")
  #declare I = I + 1;
#end
#declare V = seed(1e9);
#debug concat(str(rand(V), 0, 10), "\n")
