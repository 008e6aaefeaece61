#declare B = 2; /* open comment
#declare C = 3;
