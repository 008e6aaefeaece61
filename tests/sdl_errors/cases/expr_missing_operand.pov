#declare A = 1 + ;
