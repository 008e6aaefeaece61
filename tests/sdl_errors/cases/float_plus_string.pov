#declare A = 1 + "a";
