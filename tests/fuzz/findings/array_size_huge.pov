#declare A = array[1e111];
