#declare A = sin(1, 2);
