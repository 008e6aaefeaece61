// Parse benchmark: a 300x300 array filled, smoothed and summed, then 2,500 boxes from it.
camera { location <0, 60, -60> look_at 0 }
light_source { <50, 100, -50> rgb 1 }
#declare N = 300;
#declare H = array[N][N];
#declare S = seed(7);
#for (I, 0, N - 1) #for (J, 0, N - 1) #declare H[I][J] = rand(S); #end #end
#declare G = array[N][N];
#for (I, 1, N - 2)
  #for (J, 1, N - 2)
    #declare G[I][J] = (H[I - 1][J] + H[I + 1][J] + H[I][J - 1] + H[I][J + 1] + 4 * H[I][J]) / 8;
  #end
#end
#declare Total = 0;
#for (I, 1, N - 2) #for (J, 1, N - 2) #declare Total = Total + G[I][J]; #end #end
#for (I, 0, 49)
  #for (J, 0, 49)
    box { <I - 25, 0, J - 25>, <I - 24, G[I * 5 + 1][J * 5 + 1] * 5, J - 24> }
  #end
#end
#debug concat("Total = ", str(Total, 0, 6), "\n")
