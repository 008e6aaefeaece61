#declare S = str(1, 2);
