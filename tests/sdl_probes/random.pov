// rand/seed sequences must be POV-Ray's exact ones.
#declare S1 = seed(0);
#declare S2 = seed(12345);
#declare S3 = seed(-7);
#for (I, 1, 12) #debug concat("seed(0) ", str(rand(S1), 0, 10), "\n") #end
#for (I, 1, 12) #debug concat("seed(12345) ", str(rand(S2), 0, 10), "\n") #end
#for (I, 1, 6) #debug concat("seed(-7) ", str(rand(S3), 0, 10), "\n") #end
#declare S4 = seed(2.9);
#for (I, 1, 4) #debug concat("seed(2.9) ", str(rand(S4), 0, 10), "\n") #end
#declare S5 = seed(1e6);
#for (I, 1, 4) #debug concat("seed(1e6) ", str(rand(S5), 0, 10), "\n") #end
#declare SA = seed(77); #declare SB = seed(77);
#declare Same = 1;
#for (I, 1, 100) #if (rand(SA) != rand(SB)) #declare Same = 0; #end #end
#debug concat("equal seeds equal sequences ", str(Same, 0, 0), "\n")
#declare SC = seed(3);
#declare Sum = 0;
#for (I, 1, 1000) #declare Sum = Sum + rand(SC); #end
#debug concat("sum of 1000 from seed(3) ", str(Sum, 0, 6), "\n")
#declare SD = seed(99);
#declare Lo = 1; #declare Hi = 0;
#for (I, 1, 1000) #local R = rand(SD); #declare Lo = min(Lo, R); #declare Hi = max(Hi, R); #end
#debug concat("min max of 1000 from seed(99) ", str(Lo, 0, 8), " ", str(Hi, 0, 8), "\n")
#declare SE = seed(5);
#debug concat("vector of rands ", vstr(3, <rand(SE), rand(SE), rand(SE)>, ",", 0, 8), "\n")
