#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} };
#declare S = dimension_size(A, 2);
#declare A[1][2] = <1, 2, 3>.y;
#declare V = <1, 2, 3, 4, 5>;
