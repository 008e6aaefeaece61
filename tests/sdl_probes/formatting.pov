// Number formatting of #debug through str() and vstr(): many values, widths and precisions.
#declare Vals = array[12] {0, 1, -1, 0.5, -0.125, 3.14159265358979, 1234.5678, -98765.4321,
                           1e-5, 2.5e8, 0.999999, 1/7};
#declare Fmts = array[6][2] { {0, 0}, {0, 3}, {8, 2}, {-8, 4}, {0, -1}, {12, 9} };
#for (I, 0, 11)
  #declare Line = concat("v", str(I, 0, 0), ":");
  #for (F, 0, 2)
    #declare Line = concat(Line, " [", str(Vals[I], Fmts[F][0], Fmts[F][1]), "]");
  #end
  #debug concat(Line, "\n")
  #declare Line = concat("v", str(I, 0, 0), "'");
  #for (F, 3, 5)
    #declare Line = concat(Line, " [", str(Vals[I], Fmts[F][0], Fmts[F][1]), "]");
  #end
  #debug concat(Line, "\n")
#end
#for (P, 0, 10) #debug concat("pi to ", str(P, 0, 0), ": ", str(pi, 0, P), "\n") #end
#for (W, 1, 8) #debug concat("width ", str(W, 0, 0), ": [", str(-2.5, W, 1), "]\n") #end
#for (E, -8, 8, 2) #debug concat("1e", str(E, 0, 0), " -1: ", str(pow(10, E), 0, -1), "\n") #end
#debug concat(vstr(3, <1/3, 2/3, 1>, ", ", 0, 3), "\n")
#debug concat(vstr(2, <0.5, -0.5>, "", 4, 1), "\n")
#debug concat(vstr(4, <1, 2, 3, 4>, " : ", 0, 0), "\n")
#debug concat(vstr(3, <1e6, 1e-6, -1e3>, ",", 0, -1), "\n")
