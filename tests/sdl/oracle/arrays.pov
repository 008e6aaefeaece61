// Arrays: declarations, initialisers, indexing, assignment, dimension_size.
#version 3.7;
#declare A = array[5];
#declare I = 0;
#while (I < 5) #declare A[I] = I * I; #declare I = I + 1; #end
#debug concat("A[3] = ", str(A[3], 0, 0), " A[4]+1 = ", str(A[4] + 1, 0, 0), "\n")
#declare B = array[2][3] { {1, 2, 3}, {4, 5, 6} };
#debug concat("B[1][2] = ", str(B[1][2], 0, 0), " dims = ", str(dimensions(B), 0, 0),
              " size2 = ", str(dimension_size(B, 2), 0, 0), "\n")
#declare V = array[2] { <1, 2, 3>, <4, 5, 6> };
#debug concat("V[1].y = ", str(V[1].y, 0, 0), "\n")
#declare S = array[3] { "a", "b", "c" };
#debug concat(S[0], S[2], S[1], "\n")
#declare C = A;
#declare C[0] = 100;
#debug concat("copy is separate: ", str(A[0], 0, 0), " ", str(C[0], 0, 0), "\n")
#declare Sum = 0;
#for (K, 0, dimension_size(A, 1) - 1) #declare Sum = Sum + A[K]; #end
#debug concat("sum = ", str(Sum, 0, 0), "\n")
#declare Obj = array[2] { sphere { 0, 1 }, box { 0, 1 } }
object { Obj[1] }
#declare A[1.7] = 9;
#debug concat("fractional index = ", str(A[1], 0, 0), "\n")
