#declare A = 1;
#declare S = "abc;
