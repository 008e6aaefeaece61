#declare A = 1;
A
