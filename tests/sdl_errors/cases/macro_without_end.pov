#declare A = 1;
#macro M(A) #local B = A;
