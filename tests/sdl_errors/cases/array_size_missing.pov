#declare A = array;
