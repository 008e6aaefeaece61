#else
#declare A = 1;
