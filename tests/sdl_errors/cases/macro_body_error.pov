#macro Twice(V)
  (2 * Unknown_V)
#end
#declare A = 1;
#declare B = Twice(A);
