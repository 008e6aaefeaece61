#declare A = (1 + 2;
