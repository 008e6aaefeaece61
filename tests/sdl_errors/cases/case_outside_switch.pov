#declare A = 1;
#case (1)
