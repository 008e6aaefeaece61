// Arrays: one to four dimensions, initialisers, dimension_size, element assignment.
#declare A = array[5] {10, 20, 30, 40, 50};
#debug concat("A[0] A[4] = ", str(A[0], 0, 0), " ", str(A[4], 0, 0), " size ", str(dimension_size(A, 1), 0, 0), "\n")
#declare A[2] = A[2] + 0.5;
#debug concat("A[2] = ", str(A[2], 0, 1), "\n")
#debug concat("A[1.9] = ", str(A[1.9], 0, 0), "\n")
#declare M = array[2][3] { {1, 2, 3}, {4, 5, 6} };
#debug concat("dims ", str(dimensions(M), 0, 0), " sizes ", str(dimension_size(M, 1), 0, 0), "x", str(dimension_size(M, 2), 0, 0), "\n")
#for (I, 0, 1) #for (J, 0, 2) #debug concat(str(M[I][J], 0, 0), " ") #end #end
#debug "\n"
#declare C = array[2][2][2];
#for (I, 0, 1) #for (J, 0, 1) #for (K, 0, 1) #declare C[I][J][K] = I * 4 + J * 2 + K; #end #end #end
#debug concat("C[1][0][1] = ", str(C[1][0][1], 0, 0), " dims ", str(dimensions(C), 0, 0), "\n")
#declare Q = array[2][2][2][2];
#debug concat("Q sizes ", str(dimension_size(Q, 4), 0, 0), " dims ", str(dimensions(Q), 0, 0), "\n")
#declare Vs = array[3] {<1, 2, 3>, x, <5, 5, 5>};
#debug concat("Vs[0] = ", vstr(3, Vs[0], ",", 0, 0), " Vs[1].x = ", str(Vs[1].x, 0, 0), "\n")
#declare Ss = array[3] {"a", "bb", "ccc"};
#declare Total = "";
#for (I, 0, 2) #declare Total = concat(Total, Ss[I]); #end
#debug concat("Ss joined = ", Total, " len ", str(strlen(Total), 0, 0), "\n")
#declare Copy = A;
#declare Copy[0] = -1;
#debug concat("A[0] after copy change = ", str(A[0], 0, 0), " Copy[0] = ", str(Copy[0], 0, 0), "\n")
#macro SumArr(Arr) #local S = 0; #for (I, 0, dimension_size(Arr, 1) - 1) #local S = S + Arr[I]; #end S #end
#debug concat("SumArr(A) = ", str(SumArr(A), 0, 1), "\n")
#declare Obj = array[2] {sphere {0, 1}, box {-1, 2}};
#debug concat("max_extent(Obj[1]).y = ", str(max_extent(Obj[1]).y, 0, 1), "\n")
#declare Big = array[100];
#for (I, 0, 99) #declare Big[I] = mod(I * 37, 101); #end
#declare Mx = 0;
#for (I, 0, 99) #declare Mx = max(Mx, Big[I]); #end
#debug concat("Big max = ", str(Mx, 0, 0), " Big[50] = ", str(Big[50], 0, 0), "\n")
