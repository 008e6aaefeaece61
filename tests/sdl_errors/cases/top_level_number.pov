#declare A = 1;
1
