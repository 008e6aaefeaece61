#declare S = vstr(3, <1, 2, 3>, ",", 0);
