#declare A = mod(1);
