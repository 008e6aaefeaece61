#declare A = 1;
#declare N = dimension_size(A, 1);
