#declare O = sphere { 0, 1 }
#declare A = 1 + O;
