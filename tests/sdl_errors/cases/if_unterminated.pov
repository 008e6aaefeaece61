#declare A = 1;
#if (A) #declare B = 2;
